//! The conformance suite: the built-in models pass it, and it catches broken models.

use rollout_tire::conformance::{self, Property};
use rollout_tire::{
    ContactInput, Dugoff, MagicFormula, NoseCornering, SlipCombination, Surface, TireForces,
    TireModel, TireModelKind,
};

#[test]
fn built_in_models_pass() {
    assert_eq!(
        conformance::check(&MagicFormula::thesis_main_gear()),
        Ok(())
    );
    assert_eq!(
        conformance::check(&NoseCornering::thesis_nose_gear()),
        Ok(())
    );
    assert_eq!(conformance::check(&Dugoff::thesis_main_gear()), Ok(()));
    // The thesis's independent pure-slip structure passes with its own resultant bound.
    let independent =
        MagicFormula::thesis_main_gear().with_combination(SlipCombination::Independent);
    assert_eq!(conformance::check(&independent), Ok(()));
    // Also through the blanket impls, as the simulator holds them.
    for kind in TireModelKind::ALL {
        let boxed: Box<dyn TireModel> = kind.main_gear_preset();
        assert_eq!(conformance::check(&boxed), Ok(()));
        assert_eq!(conformance::check(&&*kind.nose_gear_preset()), Ok(()));
    }
}

/// A deliberately wrong model: μ·Fz in x always, plus a configurable defect.
struct Broken(Property);

impl TireModel for Broken {
    fn forces(&self, input: &ContactInput) -> TireForces {
        let fz = input.load_n;
        let (l, a) = (input.slip_ratio, input.slip_angle_rad);
        match self.0 {
            Property::Finite => TireForces {
                fx_n: if l >= 1.0 { f64::INFINITY } else { 0.0 },
                ..TireForces::default()
            },
            // 1.5× the peak at large slip.
            Property::FrictionBound => TireForces {
                fx_n: -1.5 * 0.8 * fz * l,
                ..TireForces::default()
            },
            // Even instead of odd in α.
            Property::OddInSlipAngle => TireForces {
                fy_n: -0.3 * fz * a.abs().min(1.0),
                ..TireForces::default()
            },
            // A longitudinal force at zero slip (as if rolling resistance were put in Fx).
            _ => TireForces {
                fx_n: -0.5 * fz * l - 0.01 * fz,
                ..TireForces::default()
            },
        }
    }
    fn peak_friction(&self, _surface: Surface) -> f64 {
        0.8
    }
    fn name(&self) -> &str {
        "broken"
    }
}

#[test]
fn catches_each_broken_promise() {
    for property in [
        Property::Finite,
        Property::FrictionBound,
        Property::OddInSlipAngle,
        Property::ZeroAtZeroSlip,
    ] {
        let failure = conformance::check(&Broken(property)).expect_err("a broken model fails");
        assert_eq!(failure.property, property, "{failure}");
    }
}

#[test]
fn failure_names_the_input() {
    let failure = conformance::check(&Broken(Property::FrictionBound)).expect_err("fails");
    // A violation: 1.2·|λ|·Fz > 0.8·Fz needs |λ| > 2/3 at a positive load.
    assert!(failure.input.slip_ratio.abs() > 2.0 / 3.0 && failure.input.load_n > 0.0);
    assert!(failure.to_string().contains("μ_peak"));
}
