//! Bad parameters are rejected with typed errors that name the field and the range.

use rollout_brakes::{BrakeError, BrakeParams, ValveModel, WheelParams};

#[test]
fn reference_presets_are_valid() {
    assert_eq!(BrakeParams::reference_main().validate(), Ok(()));
    assert_eq!(WheelParams::reference_main().validate(), Ok(()));
    assert_eq!(WheelParams::reference_nose().validate(), Ok(()));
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
        text.contains("return_pressure_pa") && text.contains("25000000"),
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
