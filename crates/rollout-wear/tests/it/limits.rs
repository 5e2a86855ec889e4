//! Every tread thermal and wear parameter's physical range: any value inside is accepted (or
//! refused only by a derived check), any value outside — extremes, NaN and infinities
//! included — is refused naming the field, with a readable message.

use proptest::prelude::*;
use rollout_wear::limits::{self, Limit};
use rollout_wear::{TreadParams, WearError};

type Set = fn(&mut TreadParams, f64);

fn fields() -> Vec<(Limit, Set)> {
    use limits::*;
    vec![
        (OUTSIDE_DIAMETER_M, |p, v| p.outside_diameter_m = v),
        (SECTION_WIDTH_M, |p, v| p.section_width_m = v),
        (INFLATION_PRESSURE_PA, |p, v| p.inflation_pressure_pa = v),
        (TREAD_WIDTH_M, |p, v| p.tread_width_m = v),
        (TREAD_THICKNESS_M, |p, v| p.tread_thickness_m = v),
        (GROOVE_DEPTH_M, |p, v| p.groove_depth_m = v),
        (RUBBER_CONDUCTIVITY_W_MK, |p, v| {
            p.rubber_conductivity_w_mk = v
        }),
        (RUBBER_DENSITY_KG_M3, |p, v| p.rubber_density_kg_m3 = v),
        (RUBBER_SPECIFIC_HEAT_J_KGK, |p, v| {
            p.rubber_specific_heat_j_kgk = v
        }),
        (RUNWAY_CONDUCTIVITY_W_MK, |p, v| {
            p.runway_conductivity_w_mk = v
        }),
        (RUNWAY_DENSITY_KG_M3, |p, v| p.runway_density_kg_m3 = v),
        (RUNWAY_SPECIFIC_HEAT_J_KGK, |p, v| {
            p.runway_specific_heat_j_kgk = v
        }),
        (LOCKED_CONTACT_TIME_RATIO, |p, v| {
            p.locked_contact_time_ratio = v
        }),
        (HEATED_AREA_EXPONENT, |p, v| p.heated_area_exponent = v),
        (HEATED_DEPTH_FACTOR, |p, v| p.heated_depth_factor = v),
        (CONVECTION_COEFFICIENT_W_M2K, |p, v| {
            p.convection_coefficient_w_m2k = v
        }),
        (SHORE_A_AT_23C, |p, v| p.shore_a_at_23c = v),
        (SHORE_A_SLOPE_PER_K, |p, v| p.shore_a_slope_per_k = v),
        (SHORE_A_MIN, |p, v| p.shore_a_min = v),
        (DECOMPOSITION_TEMP_K, |p, v| p.decomposition_temp_k = v),
        (WEAR_COEFFICIENT, |p, v| p.wear_coefficient = v),
        (LOCK_BLEND_WIDTH, |p, v| p.lock_blend_width = v),
        (LOCK_SLIP_RATIO, |p, v| p.lock_slip_ratio = v),
        (RATED_LOAD_N, |p, v| p.rated_load_n = v),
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

fn named(err: &WearError) -> Option<&'static str> {
    match err {
        WearError::OutOfRange { name, .. } | WearError::NotFinite { name, .. } => Some(name),
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn values_in_range_pass_their_own_check(t in 0.0..=1.0f64, i in 0usize..24) {
        let fields = fields();
        let (limit, set) = fields[i % fields.len()];
        let mut p = TreadParams::reference_main();
        let v = inside(&limit, t);
        set(&mut p, v);
        match p.validate() {
            Ok(()) => {}
            // Derived bounds (widths within the tire, grooves within the tread, the hardness
            // floor below the 23 °C hardness, the footprint on the band, ...) are tighter.
            Err(WearError::OutOfRange { name, value, min, max }) => {
                let own = limits::ALL.iter().find(|l| l.field == name).unwrap();
                prop_assert!(min > own.min || max < own.max, "{name}: {value} in [{min}, {max}]");
            }
            Err(e) => prop_assert!(false, "{} = {}: {}", limit.field, v, e),
        }
    }

    #[test]
    fn values_out_of_range_are_refused_naming_the_field(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..24,
    ) {
        let fields = fields();
        let (limit, set) = fields[i % fields.len()];
        let mut p = TreadParams::reference_main();
        let v = outside(&limit, pick, t);
        set(&mut p, v);
        let err = p.validate().unwrap_err();
        prop_assert_eq!(named(&err), Some(limit.field), "{} = {}: {}", limit.field, v, err);
        assert_readable(&err.to_string());
    }
}
