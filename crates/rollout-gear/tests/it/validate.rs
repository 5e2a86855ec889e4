//! Bad parameters are rejected with typed errors that name the parameter and its bound.

use rollout_gear::{GearError, GearLegParams, StrutParams, TrackGeometry};

#[test]
fn presets_are_valid() {
    assert!(GearLegParams::reference_main().validate().is_ok());
    assert!(GearLegParams::reference_nose().validate().is_ok());
}

#[test]
fn collapsing_gas_volume_is_rejected_with_both_volumes() {
    let mut p = StrutParams::reference_main();
    // A_a·s_max = 2.4e-3·0.22 = 5.28e-4 m³; a smaller V0 collapses before full stroke.
    p.gas_volume_m3 = 5.0e-4;
    let err = p.validate().unwrap_err();
    assert!(matches!(
        err,
        GearError::GasVolumeCollapses { gas_volume_m3, swept_volume_m3 }
            if (gas_volume_m3 - 5.0e-4).abs() < 1e-18 && (swept_volume_m3 - 5.28e-4).abs() < 1e-15
    ));
    // Exactly equal volumes (collapse at full stroke) are rejected too.
    p.gas_volume_m3 = p.air_area_m2 * p.max_stroke_m;
    assert!(matches!(
        p.validate(),
        Err(GearError::GasVolumeCollapses { .. })
    ));
    let msg = err.to_string();
    assert!(
        msg.contains("gas_volume_m3") && msg.contains("max_stroke_m"),
        "{msg}"
    );
}

#[test]
fn polytropic_index_outside_1_to_1_4_is_rejected() {
    for n in [0.99, 1.41, f64::NAN] {
        let mut p = StrutParams::reference_nose();
        p.polytropic_index = n;
        let err = p.validate().unwrap_err();
        assert!(
            matches!(err, GearError::OutOfRange { name: "strut.polytropic_index", min, max, .. }
                if (min - 1.0).abs() < 1e-15 && (max - 1.4).abs() < 1e-15),
            "{err:?}"
        );
        assert!(err.to_string().contains("[1, 1.4]"), "{err}");
    }
}

#[test]
fn non_positive_areas_pressures_and_stiffnesses_are_rejected() {
    type Setter = fn(&mut GearLegParams, f64);
    let cases: [(&str, Setter); 8] = [
        ("strut.air_area_m2", |p, v| p.strut.air_area_m2 = v),
        ("strut.hydraulic_area_m2", |p, v| {
            p.strut.hydraulic_area_m2 = v
        }),
        ("strut.orifice_area_m2", |p, v| p.strut.orifice_area_m2 = v),
        ("strut.precharge_pressure_pa", |p, v| {
            p.strut.precharge_pressure_pa = v
        }),
        ("strut.stop_stiffness_n_m", |p, v| {
            p.strut.stop_stiffness_n_m = v
        }),
        ("tire.stiffness_n_m", |p, v| p.tire.stiffness_n_m = v),
        ("tire.unloaded_radius_m", |p, v| {
            p.tire.unloaded_radius_m = v
        }),
        ("unsprung_mass_kg", |p, v| p.unsprung_mass_kg = v),
    ];
    for (field, set) in cases {
        for bad in [0.0, -1.0] {
            let mut p = GearLegParams::reference_main();
            set(&mut p, bad);
            let err = p.validate().unwrap_err();
            assert!(
                matches!(err, GearError::NotPositive { name, value } if name == field && value.to_bits() == bad.to_bits()),
                "{field}: {err:?}"
            );
            assert!(err.to_string().contains(field));
        }
    }
}

#[test]
fn negative_damping_and_bad_track_are_rejected() {
    let mut p = GearLegParams::reference_main();
    p.tire.damping_n_s_m = -1.0;
    assert!(matches!(
        p.validate(),
        Err(GearError::Negative {
            name: "tire.damping_n_s_m",
            ..
        })
    ));
    let mut p = GearLegParams::reference_main();
    p.track = TrackGeometry::Tripod {
        extended_half_track_m: 1.255,
        compressed_half_track_m: -0.1,
    };
    assert!(matches!(
        p.validate(),
        Err(GearError::Negative {
            name: "track.compressed_half_track_m",
            ..
        })
    ));
}

#[test]
fn leg_shorter_than_its_stroke_is_rejected() {
    let mut p = GearLegParams::reference_nose();
    p.extended_length_m = 0.15;
    assert!(matches!(
        p.validate(),
        Err(GearError::LegShorterThanStroke { extended_length_m, max_stroke_m })
            if (extended_length_m - 0.15).abs() < 1e-15 && (max_stroke_m - 0.20).abs() < 1e-15
    ));
}
