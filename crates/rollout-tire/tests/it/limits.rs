//! Every tire-model parameter's physical range: any value inside is accepted (or refused
//! only by a derived check), any value outside — extremes, NaN and infinities included — is
//! refused naming the field, with a readable message.

use proptest::prelude::*;
use rollout_tire::limits::{self, Limit};
use rollout_tire::{Dugoff, MagicFormula, NoseCornering, Surface, SurfaceCondition, TireError};

/// One parameter: its limit, the path validation reports, and a check of a value set into a
/// preset.
type Probe = fn(f64) -> Result<(), TireError>;

fn fields() -> Vec<(Limit, &'static str, Probe)> {
    use limits::*;
    vec![
        (MF_B, "dry.lateral.b", |v| {
            let mut m = MagicFormula::thesis_main_gear();
            m.dry.lateral.b = v;
            m.validate()
        }),
        (MF_C, "wet.longitudinal.c", |v| {
            let mut m = MagicFormula::thesis_main_gear();
            m.wet.longitudinal.c = v;
            m.validate()
        }),
        (MF_D, "dry.longitudinal.d", |v| {
            let mut m = MagicFormula::thesis_main_gear();
            m.dry.longitudinal.d = v;
            m.validate()
        }),
        (MF_E, "wet.lateral.e", |v| {
            let mut m = MagicFormula::thesis_main_gear();
            m.wet.lateral.e = v;
            m.validate()
        }),
        (ROLLING_RESISTANCE, "rolling_resistance", |v| {
            let mut m = MagicFormula::thesis_main_gear();
            m.rolling_resistance = v;
            m.validate()
        }),
        (ROLLING_RESISTANCE, "rolling_resistance", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.rolling_resistance = v;
            m.validate()
        }),
        (
            DUGOFF_STIFFNESS_PER_LOAD,
            "dry.longitudinal_per_load",
            |v| {
                let mut m = Dugoff::thesis_main_gear();
                m.dry.longitudinal_per_load = v;
                m.validate()
            },
        ),
        (DUGOFF_STIFFNESS_PER_LOAD, "wet.lateral_per_load_rad", |v| {
            let mut m = Dugoff::thesis_main_gear();
            m.wet.lateral_per_load_rad = v;
            m.validate()
        }),
        (
            DUGOFF_FRICTION_REDUCTION_S_M,
            "friction_reduction_s_m",
            |v| {
                let mut m = Dugoff::thesis_main_gear();
                m.friction_reduction_s_m = v;
                m.validate()
            },
        ),
        (NOSE_P1, "stiffness.p1", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.stiffness.p1 = v;
            m.validate()
        }),
        (NOSE_P2, "stiffness.p2", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.stiffness.p2 = v;
            m.validate()
        }),
        (NOSE_P3, "stiffness.p3", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.stiffness.p3 = v;
            m.validate()
        }),
        (NOSE_REFERENCE_LOAD_N, "stiffness.reference_load_n", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.stiffness.reference_load_n = v;
            m.validate()
        }),
        (NOSE_LOAD_LIMIT_N, "stiffness.load_limit_n", |v| {
            let mut m = NoseCornering::thesis_nose_gear();
            m.stiffness.load_limit_n = v;
            m.validate()
        }),
        (RUNWAY_FRICTION, "friction", |v| {
            Surface::custom(SurfaceCondition::Dry, v).validate()
        }),
    ]
}

/// A value inside `[min, max]` at fraction `t` (log-spaced over wide positive ranges).
fn inside(l: &Limit, t: f64) -> f64 {
    if l.min > 0.0 && l.max / l.min > 100.0 {
        (l.min.ln() + t * (l.max / l.min).ln())
            .exp()
            .clamp(l.min, l.max)
    } else {
        l.min + t * (l.max - l.min)
    }
}

/// A value outside `[min, max]`: `pick` chooses among below, above and the extremes.
fn outside(l: &Limit, pick: usize, t: f64) -> f64 {
    match pick % 8 {
        0 => l.min - (1.0 + l.min.abs()) * (t + 1e-3),
        1 => l.max + (1.0 + l.max.abs()) * (t + 1e-3),
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => f64::NEG_INFINITY,
        5 => 1e300,
        6 => -1e300,
        _ if l.min > 0.0 => 1e-300,
        _ if l.min == 0.0 => -1e-300,
        _ => l.min * (1.0 + 1e-9) - 1e-9,
    }
}

/// Messages print numbers readably: no 30-digit decimals.
fn assert_readable(msg: &str) {
    let longest = msg
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(number_width)
        .max()
        .unwrap_or(0);
    assert!(longest <= 20, "unreadable number in: {msg}");
}

/// Characters of a number as printed, not counting the leading "0.", "0.0", "0.00" or "0.000"
/// of a value in [1e-4, 1) (the readable form switches to scientific only below 1e-4).
fn number_width(s: &str) -> usize {
    let lead = ["0.000", "0.00", "0.0", "0."]
        .iter()
        .find(|p| s.starts_with(**p))
        .map_or(0, |p| p.len());
    s.len() - lead
}

fn named(err: &TireError) -> Option<&'static str> {
    match err {
        TireError::OutOfRange { name, .. } | TireError::NotFinite { name, .. } => Some(name),
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn values_in_range_pass_their_own_check(t in 0.0..=1.0f64, i in 0usize..15) {
        let fields = fields();
        let (limit, path, probe) = fields[i % fields.len()];
        let v = inside(&limit, t);
        match probe(v) {
            Ok(()) => {}
            // The nose stiffness's load limit is also bounded by the load where the fit
            // reaches zero stiffness (a derived, tighter bound that p2, p3 and Fz0 move).
            Err(TireError::OutOfRange { name: "stiffness.load_limit_n", value, max, .. }) => {
                prop_assert!(max < limits::NOSE_LOAD_LIMIT_N.max && value > max);
            }
            Err(e) => prop_assert!(false, "{} = {}: {}", path, v, e),
        }
    }

    #[test]
    fn values_out_of_range_are_refused_naming_the_field(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..15,
    ) {
        let fields = fields();
        let (limit, path, probe) = fields[i % fields.len()];
        let v = outside(&limit, pick, t);
        let err = probe(v).unwrap_err();
        prop_assert_eq!(named(&err), Some(path), "{} = {}: {}", path, v, err);
        assert_readable(&err.to_string());
    }
}

#[test]
fn a_vanishing_dugoff_stiffness_is_refused() {
    let mut d = Dugoff::thesis_main_gear();
    d.dry.lateral_per_load_rad = 1e-300;
    assert_eq!(
        d.validate().unwrap_err().to_string(),
        "dry.lateral_per_load_rad = 1e-300 is outside the allowed range [0.5, 100]"
    );
}
