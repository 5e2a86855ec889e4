//! Every parameter's physical range: any value inside is accepted (or refused only by a
//! derived check), any value outside — extremes, NaN and infinities included — is refused
//! naming the field, with a readable message.

use proptest::prelude::*;
use rollout_gear::limits::{self, Limit};
use rollout_gear::{DropTestConfig, GearError, GearLegParams, GearWalkParams, TrackGeometry};

type Set = fn(&mut GearLegParams, f64);

/// The leg parameters, each with the path validation must report and a setter.
fn leg_fields() -> Vec<(Limit, &'static str, Set)> {
    use limits::*;
    vec![
        (STRUT_AIR_AREA_M2, STRUT_AIR_AREA_M2.field, |p, v| {
            p.strut.air_area_m2 = v
        }),
        (
            STRUT_HYDRAULIC_AREA_M2,
            STRUT_HYDRAULIC_AREA_M2.field,
            |p, v| p.strut.hydraulic_area_m2 = v,
        ),
        (
            STRUT_PRECHARGE_PRESSURE_PA,
            STRUT_PRECHARGE_PRESSURE_PA.field,
            |p, v| p.strut.precharge_pressure_pa = v,
        ),
        (STRUT_GAS_VOLUME_M3, STRUT_GAS_VOLUME_M3.field, |p, v| {
            p.strut.gas_volume_m3 = v
        }),
        (STRUT_MAX_STROKE_M, STRUT_MAX_STROKE_M.field, |p, v| {
            p.strut.max_stroke_m = v
        }),
        (
            STRUT_POLYTROPIC_INDEX,
            STRUT_POLYTROPIC_INDEX.field,
            |p, v| p.strut.polytropic_index = v,
        ),
        (
            STRUT_OIL_DENSITY_KG_M3,
            STRUT_OIL_DENSITY_KG_M3.field,
            |p, v| p.strut.oil_density_kg_m3 = v,
        ),
        (
            STRUT_DISCHARGE_COEFFICIENT,
            STRUT_DISCHARGE_COEFFICIENT.field,
            |p, v| p.strut.discharge_coefficient = v,
        ),
        (
            STRUT_ORIFICE_AREA_M2,
            STRUT_ORIFICE_AREA_M2.field,
            |p, v| p.strut.orifice_area_m2 = v,
        ),
        (
            STRUT_REBOUND_ORIFICE_AREA_M2,
            STRUT_REBOUND_ORIFICE_AREA_M2.field,
            |p, v| p.strut.rebound_orifice_area_m2 = Some(v),
        ),
        (
            STRUT_SEAL_FRICTION_COEFFICIENT,
            STRUT_SEAL_FRICTION_COEFFICIENT.field,
            |p, v| p.strut.seal_friction_coefficient = v,
        ),
        (
            STRUT_FRICTION_VELOCITY_M_S,
            STRUT_FRICTION_VELOCITY_M_S.field,
            |p, v| p.strut.friction_velocity_m_s = v,
        ),
        (
            STRUT_STOP_STIFFNESS_N_M,
            STRUT_STOP_STIFFNESS_N_M.field,
            |p, v| p.strut.stop_stiffness_n_m = v,
        ),
        (
            STRUT_STOP_DAMPING_N_S_M,
            STRUT_STOP_DAMPING_N_S_M.field,
            |p, v| p.strut.stop_damping_n_s_m = v,
        ),
        (TIRE_STIFFNESS_N_M, TIRE_STIFFNESS_N_M.field, |p, v| {
            p.tire.stiffness_n_m = v
        }),
        (TIRE_DAMPING_N_S_M, TIRE_DAMPING_N_S_M.field, |p, v| {
            p.tire.damping_n_s_m = v
        }),
        (
            TIRE_UNLOADED_RADIUS_M,
            TIRE_UNLOADED_RADIUS_M.field,
            |p, v| p.tire.unloaded_radius_m = v,
        ),
        (TRACK_HALF_TRACK_M, TRACK_HALF_TRACK_M.field, |p, v| {
            p.track = TrackGeometry::Fixed { half_track_m: v }
        }),
        (
            TRACK_EXTENDED_HALF_TRACK_M,
            TRACK_EXTENDED_HALF_TRACK_M.field,
            |p, v| {
                p.track = TrackGeometry::Tripod {
                    extended_half_track_m: v,
                    compressed_half_track_m: 1.0,
                }
            },
        ),
        (
            TRACK_COMPRESSED_HALF_TRACK_M,
            TRACK_COMPRESSED_HALF_TRACK_M.field,
            |p, v| {
                p.track = TrackGeometry::Tripod {
                    extended_half_track_m: 1.0,
                    compressed_half_track_m: v,
                }
            },
        ),
        (
            GEAR_WALK_NATURAL_FREQUENCY_HZ,
            GEAR_WALK_NATURAL_FREQUENCY_HZ.field,
            |p, v| {
                p.gear_walk = Some(GearWalkParams {
                    natural_frequency_hz: v,
                    ..GearWalkParams::reference()
                })
            },
        ),
        (
            GEAR_WALK_DAMPING_RATIO,
            GEAR_WALK_DAMPING_RATIO.field,
            |p, v| {
                p.gear_walk = Some(GearWalkParams {
                    damping_ratio: v,
                    ..GearWalkParams::reference()
                })
            },
        ),
        (UNSPRUNG_MASS_KG, UNSPRUNG_MASS_KG.field, |p, v| {
            p.unsprung_mass_kg = v
        }),
        (ATTACHMENT_BODY_M, "attachment_body_m[0]", |p, v| {
            p.attachment_body_m[0] = v
        }),
        (ATTACHMENT_BODY_M, "attachment_body_m[1]", |p, v| {
            p.attachment_body_m[1] = v
        }),
        (ATTACHMENT_BODY_M, "attachment_body_m[2]", |p, v| {
            p.attachment_body_m[2] = v
        }),
        (EXTENDED_LENGTH_M, EXTENDED_LENGTH_M.field, |p, v| {
            p.extended_length_m = v
        }),
    ]
}

type SetDrop = fn(&mut DropTestConfig, f64);

fn drop_fields() -> Vec<(Limit, SetDrop)> {
    use limits::*;
    vec![
        (DROP_SPRUNG_MASS_KG, |c, v| c.sprung_mass_kg = v),
        (DROP_SINK_RATE_M_S, |c, v| c.sink_rate_m_s = v),
        (DROP_LIFT_RATIO, |c, v| c.lift_ratio = v),
        (DROP_GRAVITY_M_S2, |c, v| c.gravity_m_s2 = v),
        (DROP_DURATION_S, |c, v| c.duration_s = v),
        (DROP_STEP_S, |c, v| c.step_s = v),
        (DROP_RECORD_INTERVAL_S, |c, v| c.record_interval_s = v),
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

/// The path an error names, for the range-type variants.
fn named(err: &GearError) -> Option<&'static str> {
    match err {
        GearError::OutOfRange { name, .. }
        | GearError::NotPositive { name, .. }
        | GearError::Negative { name, .. } => Some(name),
        _ => None,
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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn leg_values_in_range_pass_their_own_check(t in 0.0..=1.0f64, i in 0usize..27) {
        let fields = leg_fields();
        let (limit, path, set) = fields[i % fields.len()];
        let mut p = GearLegParams::reference_main();
        let v = inside(&limit, t);
        set(&mut p, v);
        match p.validate() {
            Ok(()) => {}
            // Derived checks (gas volume against the swept volume, leg against the stroke,
            // orifice against the bore) may still refuse a combination; a range error on the
            // field itself may only come with tighter, derived bounds that the value violates.
            Err(GearError::OutOfRange { name, value, min, max }) if name == path => {
                prop_assert!(min > limit.min || max < limit.max, "{name}: {value} in [{min}, {max}]");
                prop_assert!(!(value >= min && value <= max));
            }
            Err(e) => prop_assert!(named(&e) != Some(path), "{path} = {v}: {e}"),
        }
    }

    #[test]
    fn leg_values_out_of_range_are_refused_naming_the_field(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..27,
    ) {
        let fields = leg_fields();
        let (limit, path, set) = fields[i % fields.len()];
        let mut p = GearLegParams::reference_main();
        let v = outside(&limit, pick, t);
        set(&mut p, v);
        let err = p.validate().unwrap_err();
        prop_assert_eq!(named(&err), Some(path), "{} = {}: {}", path, v, err);
        assert_readable(&err.to_string());
    }

    #[test]
    fn drop_values_are_checked_against_their_range(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..7,
    ) {
        let fields = drop_fields();
        let (limit, set) = fields[i % fields.len()];
        let mut c = DropTestConfig::new(1_000.0, 2.0);
        set(&mut c, outside(&limit, pick, t));
        let err = c.validate().unwrap_err();
        prop_assert_eq!(named(&err), Some(limit.field), "{}", err);
        assert_readable(&err.to_string());
        let mut c = DropTestConfig::new(1_000.0, 2.0);
        set(&mut c, inside(&limit, t));
        if let Err(e) = c.validate() {
            // Only the derived bounds (step within the duration, bounded step and sample
            // counts) may refuse an in-range value.
            prop_assert!(matches!(e, GearError::OutOfRange { name, min, max, .. }
                if (name == limits::DROP_STEP_S.field || name == limits::DROP_RECORD_INTERVAL_S.field)
                    && (min > limit.min || max < limit.max)), "{}", e);
        }
    }
}

#[test]
fn absurd_drop_durations_are_refused_by_their_own_name() {
    let p = GearLegParams::reference_main();
    for duration in [1e300, 1e5, 1e-300] {
        let mut c = DropTestConfig::new(1_000.0, 2.0);
        c.duration_s = duration;
        let err = rollout_gear::drop_test(&p, &c).unwrap_err();
        assert!(
            matches!(
                err,
                GearError::OutOfRange {
                    name: "drop.duration_s",
                    ..
                }
            ),
            "{err}"
        );
    }
    // A record interval so fine that the record would hold more than a million samples.
    let mut c = DropTestConfig::new(1_000.0, 2.0);
    c.duration_s = 10.0;
    c.record_interval_s = 1e-6;
    assert!(matches!(
        c.validate(),
        Err(GearError::OutOfRange { name: "drop.record_interval_s", min, .. }) if (min - 1e-5).abs() < 1e-18
    ));
}

#[test]
fn static_load_is_bounded_by_the_bottomed_air_spring() {
    let p = GearLegParams::reference_main();
    // Air force at full stroke, p0·A·(V0/(V0 − A·s_max))^n, plus the unsprung weight.
    let s = &p.strut;
    let full = s.precharge_pressure_pa
        * s.air_area_m2
        * (s.gas_volume_m3 / (s.gas_volume_m3 - s.air_area_m2 * s.max_stroke_m))
            .powf(s.polytropic_index)
        + p.unsprung_mass_kg * crate::G;
    assert!((p.max_static_load_n() - full).abs() < 1e-6 * full);
    assert_eq!(p.check_static_load(0.99 * full), Ok(()));
    let err = p.check_static_load(1e300).unwrap_err();
    assert!(matches!(err, GearError::OutOfRange { name: "load_n", .. }));
    assert!(err.to_string().contains("1e300"), "{err}");
    assert!(p.check_static_load(f64::NAN).is_err());
}

#[test]
fn messages_print_extremes_in_scientific_notation() {
    let mut p = GearLegParams::reference_main();
    p.tire.stiffness_n_m = 1e300;
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "tire.stiffness_n_m = 1e300 is out of range: allowed [10000, 1e8]"
    );
    p.tire.stiffness_n_m = 1e-300;
    assert_eq!(
        p.validate().unwrap_err().to_string(),
        "tire.stiffness_n_m = 1e-300 is out of range: allowed [10000, 1e8]"
    );
    p.tire.stiffness_n_m = f64::NAN;
    assert!(p.validate().unwrap_err().to_string().contains("= NaN"));
}
