//! Bad parameters are rejected with typed errors that name the field and the range.

use rollout_brakes::rig::RigParams;
use rollout_brakes::{
    Antiskid, AntiskidParams, BrakeError, BrakeParams, NotchParams, ValveModel, WheelParams,
};

#[test]
fn reference_presets_are_valid() {
    assert_eq!(BrakeParams::reference_main().validate(), Ok(()));
    assert_eq!(WheelParams::reference_main().validate(), Ok(()));
    assert_eq!(WheelParams::reference_nose().validate(), Ok(()));
    assert_eq!(AntiskidParams::reference().validate(), Ok(()));
    assert_eq!(RigParams::reference().validate(), Ok(()));
}

#[test]
fn non_positive_brake_parameters_are_rejected() {
    let base = BrakeParams::reference_main();
    let cases: [(BrakeParams, &str); 5] = [
        (
            BrakeParams {
                time_constant_s: 0.0,
                ..base.clone()
            },
            "time_constant_s",
        ),
        (
            BrakeParams {
                time_constant_s: -0.03,
                ..base.clone()
            },
            "time_constant_s",
        ),
        (
            BrakeParams {
                rate_limit_pa_s: f64::NAN,
                ..base.clone()
            },
            "rate_limit_pa_s",
        ),
        (
            BrakeParams {
                max_pressure_pa: -1.0,
                ..base.clone()
            },
            "max_pressure_pa",
        ),
        (
            BrakeParams {
                torque_gain_nm_per_pa: 0.0,
                ..base.clone()
            },
            "torque_gain_nm_per_pa",
        ),
    ];
    for (p, field) in cases {
        assert!(
            matches!(p.validate(), Err(BrakeError::NotPositive { name, .. }) if name == field),
            "{field}: {:?}",
            p.validate()
        );
    }
    let second = BrakeParams {
        valve: ValveModel::SecondOrder {
            natural_frequency_rad_s: 50.0,
            damping_ratio: -0.1,
        },
        ..base.clone()
    };
    assert!(matches!(
        second.validate(),
        Err(BrakeError::NotPositive {
            name: "valve.damping_ratio",
            ..
        })
    ));
}

#[test]
fn return_pressure_must_lie_below_max_pressure() {
    let p = BrakeParams {
        return_pressure_pa: 25.0e6,
        ..BrakeParams::reference_main()
    };
    let err = p.validate().unwrap_err();
    assert!(matches!(
        err,
        BrakeError::OutOfRange { name: "return_pressure_pa", min, max, .. }
            if min == 0.0 && (max - 20.7e6).abs() < 1.0
    ));
    // The message names the parameter, the value and the range.
    let text = err.to_string();
    assert!(
        text.contains("return_pressure_pa") && text.contains("2.5e7"),
        "{text}"
    );
}

#[test]
fn non_positive_wheel_parameters_are_rejected() {
    let w = WheelParams {
        inertia_kg_m2: 0.0,
        rolling_radius_m: 0.25,
    };
    assert!(matches!(
        w.validate(),
        Err(BrakeError::NotPositive {
            name: "inertia_kg_m2",
            ..
        })
    ));
    let w = WheelParams {
        inertia_kg_m2: 1.2,
        rolling_radius_m: -0.25,
    };
    assert!(matches!(
        w.validate(),
        Err(BrakeError::NotPositive { name: "rolling_radius_m", value }) if value < 0.0
    ));
}

#[test]
fn slip_target_must_lie_strictly_inside_zero_one() {
    for bad in [0.0, 1.0, -0.05, 1.5, f64::NAN] {
        let p = AntiskidParams {
            slip_target: bad,
            ..AntiskidParams::reference()
        };
        assert!(
            matches!(
                Antiskid::new(p),
                Err(BrakeError::OutOfOpenRange { name: "slip_target", min, max, .. })
                    if min == 0.0 && max.to_bits() == 1.0_f64.to_bits()
            ),
            "{bad}"
        );
    }
}

#[test]
fn negative_gains_and_non_positive_sample_time_are_rejected() {
    let base = AntiskidParams::reference();
    let cases = [
        (
            AntiskidParams {
                proportional_gain_pa: -1.0,
                ..base.clone()
            },
            "proportional_gain_pa",
        ),
        (
            AntiskidParams {
                integral_gain_pa_s: -1.0,
                ..base.clone()
            },
            "integral_gain_pa_s",
        ),
        (
            AntiskidParams {
                derivative_gain_pa_s2_m: -1.0,
                ..base.clone()
            },
            "derivative_gain_pa_s2_m",
        ),
    ];
    for (p, field) in cases {
        assert!(
            matches!(p.validate(), Err(BrakeError::OutOfRange { name, value, min, .. })
                if name == field && value < 0.0 && min == 0.0),
            "{field}"
        );
    }
    // Zero gains are allowed (e.g. a pure PI with K_d = 0).
    let pi = AntiskidParams {
        derivative_gain_pa_s2_m: 0.0,
        ..base.clone()
    };
    assert_eq!(pi.validate(), Ok(()));
    for dt in [0.0, -1e-3] {
        let p = AntiskidParams {
            sample_time_s: dt,
            ..base.clone()
        };
        assert!(matches!(
            p.validate(),
            Err(BrakeError::NotPositive {
                name: "sample_time_s",
                ..
            })
        ));
    }
    let p = AntiskidParams {
        rolling_radius_m: 0.0,
        ..base.clone()
    };
    assert!(matches!(
        p.validate(),
        Err(BrakeError::NotPositive {
            name: "rolling_radius_m",
            ..
        })
    ));
    let p = AntiskidParams {
        notch: Some(NotchParams {
            frequency_hz: -15.0,
            damping_ratio: 0.2,
        }),
        ..base
    };
    assert!(matches!(
        p.validate(),
        Err(BrakeError::NotPositive {
            name: "notch.frequency_hz",
            ..
        })
    ));
}

#[test]
fn rig_parameters_are_checked_including_the_nested_sets() {
    let base = RigParams::reference();
    let mut p = base.clone();
    p.wheel.inertia_kg_m2 = -1.2;
    assert!(matches!(
        p.validate(),
        Err(BrakeError::NotPositive {
            name: "inertia_kg_m2",
            ..
        })
    ));
    let mut p = base.clone();
    p.brake.time_constant_s = 0.0;
    assert!(matches!(
        p.validate(),
        Err(BrakeError::NotPositive {
            name: "time_constant_s",
            ..
        })
    ));
    let mut p = base.clone();
    p.step_s = 2e-3; // longer than the 1 ms antiskid sample
    assert!(matches!(
        p.validate(),
        Err(BrakeError::OutOfRange { name: "step_s", .. })
    ));
    let mut p = base.clone();
    p.initial_speed_m_s = 0.5; // below the 1 m/s stop speed
    assert!(matches!(
        p.validate(),
        Err(BrakeError::OutOfRange {
            name: "initial_speed_m_s",
            ..
        })
    ));
    let mut p = base;
    p.mass_kg = 0.0;
    assert!(matches!(
        rollout_brakes::rig::run(&p, |_, _| 0.5),
        Err(BrakeError::NotPositive {
            name: "mass_kg",
            ..
        })
    ));
}

#[test]
fn a_non_finite_friction_curve_is_reported_not_propagated() {
    let p = RigParams {
        initial_speed_m_s: 10.0,
        ..RigParams::reference()
    };
    let r = rollout_brakes::rig::run(&p, |s, _| if s > 0.01 { f64::NAN } else { 0.5 });
    assert!(
        matches!(r, Err(BrakeError::NonFiniteState { time_s }) if time_s > 0.0),
        "{:?}",
        r.err()
    );
}
