//! Bad input gives typed errors with data.

use rollout_wear::{ContactSample, TreadModel, TreadParams, WearError};

use crate::common::AMBIENT_K;

#[test]
fn presets_are_valid() {
    assert_eq!(TreadParams::reference_main().validate(), Ok(()));
    assert_eq!(TreadParams::reference_nose().validate(), Ok(()));
}

#[test]
fn non_physical_geometry_is_rejected_with_its_name_and_range() {
    let mut p = TreadParams::reference_main();
    p.outside_diameter_m = -0.5;
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange { name: "outside_diameter_m", value, .. }) if value < 0.0
    ));
    let mut p = TreadParams::reference_main();
    p.groove_depth_m = 0.02; // deeper than the 9 mm of tread rubber
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange { name: "groove_depth_m", max, .. }) if (max - 0.009).abs() < 1e-12
    ));
    let mut p = TreadParams::reference_main();
    p.tread_width_m = 0.2; // wider than the section
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange {
            name: "tread_width_m",
            ..
        })
    ));
}

#[test]
fn non_physical_material_is_rejected() {
    let mut p = TreadParams::reference_main();
    p.rubber_conductivity_w_mk = f64::NAN;
    assert!(matches!(
        p.validate(),
        Err(WearError::NotFinite {
            name: "rubber_conductivity_w_mk",
            ..
        })
    ));
    let mut p = TreadParams::reference_main();
    p.rubber_density_kg_m3 = 0.0;
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange {
            name: "rubber_density_kg_m3",
            ..
        })
    ));
    let mut p = TreadParams::reference_main();
    p.wear_coefficient = -1e-5;
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange {
            name: "wear_coefficient",
            ..
        })
    ));
    let mut p = TreadParams::reference_main();
    p.shore_a_at_23c = 120.0;
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange {
            name: "shore_a_at_23c",
            ..
        })
    ));
    // The stepper refuses invalid parameters too.
    assert!(matches!(
        TreadModel::new(p, AMBIENT_K),
        Err(WearError::OutOfRange {
            name: "shore_a_at_23c",
            ..
        })
    ));
}

#[test]
fn negative_load_and_other_bad_samples_are_rejected() {
    let mut m = TreadModel::new(TreadParams::reference_main(), AMBIENT_K).unwrap();
    let before = *m.state();
    let bad = ContactSample::braking(-100.0, 50.0, 0.05, 0.4, AMBIENT_K);
    assert!(matches!(
        m.advance(&bad, 0.01),
        Err(WearError::OutOfRange { name: "load_n", value, .. }) if (value + 100.0).abs() < 1e-12
    ));
    let mut c = ContactSample::braking(10_000.0, 50.0, 0.05, 0.4, AMBIENT_K);
    c.slip_ratio = 1.5;
    assert!(matches!(
        m.advance(&c, 0.01),
        Err(WearError::OutOfRange {
            name: "slip_ratio",
            ..
        })
    ));
    let mut c = ContactSample::braking(10_000.0, 50.0, 0.05, 0.4, AMBIENT_K);
    c.force_x_n = f64::INFINITY;
    assert!(matches!(
        m.advance(&c, 0.01),
        Err(WearError::NotFinite {
            name: "force_x_n",
            ..
        })
    ));
    let c = ContactSample::braking(10_000.0, 50.0, 0.05, 0.4, AMBIENT_K);
    assert!(matches!(
        m.advance(&c, -0.01),
        Err(WearError::OutOfRange { name: "dt_s", .. })
    ));
    // A rejected sample leaves the state untouched.
    assert_eq!(*m.state(), before);
}

#[test]
fn error_message_names_the_parameter_value_and_range() {
    let mut p = TreadParams::reference_main();
    p.inflation_pressure_pa = 1.0;
    let msg = p.validate().unwrap_err().to_string();
    assert!(
        msg.contains("inflation_pressure_pa") && msg.contains('1') && msg.contains("5e6"),
        "{msg}"
    );
}
