//! Typed errors for bad inputs and parameters.

use crate::*;
use rollout_tire::{
    CorneringStiffness, Dugoff, MagicFormula, NoseCornering, Surface, SurfaceCondition, TireError,
};

#[test]
fn presets_are_valid() {
    assert_eq!(MagicFormula::thesis_main_gear().validate(), Ok(()));
    assert_eq!(NoseCornering::thesis_nose_gear().validate(), Ok(()));
    assert_eq!(Dugoff::thesis_main_gear().validate(), Ok(()));
    assert_eq!(Surface::dry().validate(), Ok(()));
    assert_eq!(Surface::wet().validate(), Ok(()));
}

#[test]
fn bad_contact_inputs_are_rejected_with_data() {
    let dry = Surface::dry();
    let err = contact(-5.0, 0.0, 0.0, dry).validate().unwrap_err();
    assert!(
        matches!(err, TireError::OutOfRange { name: "load_n", min, .. } if min.to_bits() == 0.0_f64.to_bits())
    );
    assert!(
        err.to_string().contains("-5") && err.to_string().contains("[0, inf]"),
        "{err}"
    );

    let err = contact(f64::NAN, 0.0, 0.0, dry).validate().unwrap_err();
    assert!(matches!(err, TireError::NotFinite { name: "load_n", .. }));
    let err = contact(f64::INFINITY, 0.0, 0.0, dry)
        .validate()
        .unwrap_err();
    assert!(matches!(err, TireError::NotFinite { name: "load_n", .. }));

    let err = contact(1e4, 1.5, 0.0, dry).validate().unwrap_err();
    assert!(matches!(
        err,
        TireError::OutOfRange { name: "slip_ratio", value, min, max }
            if value.to_bits() == 1.5_f64.to_bits()
                && min.to_bits() == (-1.0_f64).to_bits()
                && max.to_bits() == 1.0_f64.to_bits()
    ));
    assert!(err.to_string().contains("[-1, 1]"), "{err}");
    assert!(matches!(
        contact(1e4, -1.01, 0.0, dry).validate(),
        Err(TireError::OutOfRange {
            name: "slip_ratio",
            ..
        })
    ));

    let err = contact(1e4, 0.0, f64::NEG_INFINITY, dry)
        .validate()
        .unwrap_err();
    assert!(matches!(
        err,
        TireError::NotFinite {
            name: "slip_angle_rad",
            ..
        }
    ));

    let slippery = Surface::custom(SurfaceCondition::Wet, 3.0);
    assert!(matches!(
        contact(1e4, 0.0, 0.0, slippery).validate(),
        Err(TireError::OutOfRange {
            name: "friction",
            ..
        })
    ));
    // The edges of the ranges are accepted.
    assert_eq!(contact(0.0, -1.0, 3.0, dry).validate(), Ok(()));
    assert_eq!(contact(1e9, 1.0, -3.0, dry).validate(), Ok(()));
}

#[test]
fn bad_parameters_are_rejected_with_their_path() {
    let mut mf = MagicFormula::thesis_main_gear();
    mf.wet.lateral.c = 2.5;
    assert!(matches!(
        mf.validate(),
        Err(TireError::OutOfRange { name: "wet.lateral.c", value, .. }) if value.to_bits() == 2.5_f64.to_bits()
    ));
    let mut mf = MagicFormula::thesis_main_gear();
    mf.rolling_resistance = -0.01;
    assert!(matches!(
        mf.validate(),
        Err(TireError::OutOfRange {
            name: "rolling_resistance",
            ..
        })
    ));

    let mut nose = NoseCornering::thesis_nose_gear();
    nose.stiffness.load_limit_n = 30_000.0; // above the zero-stiffness load, 23.1 kN
    assert!(matches!(
        nose.validate(),
        Err(TireError::OutOfRange { name: "stiffness.load_limit_n", max, .. }) if (max - 23_083.1).abs() < 0.1
    ));
    let k = CorneringStiffness {
        p2: f64::NAN,
        ..CorneringStiffness::thesis_nose_gear()
    };
    assert!(matches!(
        k.validate(),
        Err(TireError::NotFinite {
            name: "stiffness.p2",
            ..
        })
    ));

    let mut d = Dugoff::thesis_main_gear();
    d.dry.longitudinal_per_load = 0.0;
    assert!(matches!(
        d.validate(),
        Err(TireError::OutOfRange {
            name: "dry.longitudinal_per_load",
            ..
        })
    ));
    d = Dugoff::thesis_main_gear();
    d.friction_reduction_s_m = 0.5;
    assert!(matches!(
        d.validate(),
        Err(TireError::OutOfRange {
            name: "friction_reduction_s_m",
            ..
        })
    ));
}
