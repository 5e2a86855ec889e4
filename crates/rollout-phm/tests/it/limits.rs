//! Every PHM estimator, friction-curve and particle-filter parameter's physical range: any
//! value inside is accepted, any value outside — extremes, NaN and infinities included — is
//! refused naming the field, with a readable message.

use proptest::prelude::*;
use rollout_phm::limits::{self, Limit};
use rollout_phm::{FilterParams, PhmError, PhmParams, TreadGauge};

const CM3: f64 = 1e-6;

fn filter_params() -> FilterParams {
    FilterParams {
        particles: 100,
        critical_volume_m3: TreadGauge::reference_main().critical_volume_m3(),
        initial_worn_mean_m3: 30.0 * CM3,
        initial_worn_std_dev_m3: 5.0 * CM3,
        rate_mean_m3: 4.0 * CM3,
        rate_std_dev_m3: 1.0 * CM3,
        landing_std_dev_m3: 1.0 * CM3,
        rate_drift_std_dev_m3: 0.01 * CM3,
        resample_threshold: 0.5,
        rul_horizon_landings: 100_000,
        kernel_bandwidth: 0.1,
        gauge: TreadGauge::reference_main(),
    }
}

type Probe = fn(f64) -> Result<(), PhmError>;

fn est(set: fn(&mut PhmParams, f64), v: f64) -> Result<(), PhmError> {
    let mut p = PhmParams::reference();
    set(&mut p, v);
    p.validate()
}

fn filt(set: fn(&mut FilterParams, f64), v: f64) -> Result<(), PhmError> {
    let mut p = filter_params();
    set(&mut p, v);
    p.validate()
}

fn fields() -> Vec<(Limit, Probe)> {
    use limits::*;
    vec![
        (WEAR_COEFFICIENT, |v| est(|p, v| p.wear_coefficient = v, v)),
        (REFERENCE_HARDNESS_PA, |v| {
            est(|p, v| p.reference_hardness_pa = v, v)
        }),
        (MIN_GROUND_SPEED_M_S, |v| {
            est(|p, v| p.min_ground_speed_m_s = v, v)
        }),
        (SPIN_UP_END_SLIP, |v| est(|p, v| p.spin_up_end_slip = v, v)),
        (BRAKE_ON_PRESSURE_PA, |v| {
            est(|p, v| p.brake_on_pressure_pa = v, v)
        }),
        (MF_B, |v| est(|p, v| p.dry_curve.b = v, v)),
        (MF_C, |v| est(|p, v| p.wet_curve.c = v, v)),
        (MF_D, |v| est(|p, v| p.dry_curve.d = v, v)),
        (MF_E, |v| est(|p, v| p.wet_curve.e = v, v)),
        (CRITICAL_VOLUME_M3, |v| {
            filt(|p, v| p.critical_volume_m3 = v, v)
        }),
        (INITIAL_WORN_MEAN_M3, |v| {
            filt(|p, v| p.initial_worn_mean_m3 = v, v)
        }),
        (INITIAL_WORN_STD_DEV_M3, |v| {
            filt(|p, v| p.initial_worn_std_dev_m3 = v, v)
        }),
        (RATE_MEAN_M3, |v| filt(|p, v| p.rate_mean_m3 = v, v)),
        (RATE_STD_DEV_M3, |v| filt(|p, v| p.rate_std_dev_m3 = v, v)),
        (LANDING_STD_DEV_M3, |v| {
            filt(|p, v| p.landing_std_dev_m3 = v, v)
        }),
        (RATE_DRIFT_STD_DEV_M3, |v| {
            filt(|p, v| p.rate_drift_std_dev_m3 = v, v)
        }),
        (RESAMPLE_THRESHOLD, |v| {
            filt(|p, v| p.resample_threshold = v, v)
        }),
        (KERNEL_BANDWIDTH, |v| filt(|p, v| p.kernel_bandwidth = v, v)),
        (GAUGE_NEW_DEPTH_M, |v| {
            filt(|p, v| p.gauge.new_depth_m = v, v)
        }),
        (GAUGE_BAND_AREA_M2, |v| {
            filt(|p, v| p.gauge.band_area_m2 = v, v)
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

fn named(err: &PhmError) -> Option<&'static str> {
    match err {
        PhmError::OutOfRange { name, .. } | PhmError::NotPositive { name, .. } => Some(name),
        PhmError::NonPositiveCriticalVolume { .. } => Some("critical_volume_m3"),
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn values_in_range_are_accepted(t in 0.0..=1.0f64, i in 0usize..20) {
        let fields = fields();
        let (limit, probe) = fields[i % fields.len()];
        let v = inside(&limit, t);
        prop_assert_eq!(probe(v), Ok(()), "{} = {}", limit.field, v);
    }

    #[test]
    fn values_out_of_range_are_refused_naming_the_field(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..20,
    ) {
        let fields = fields();
        let (limit, probe) = fields[i % fields.len()];
        let v = outside(&limit, pick, t);
        let err = probe(v).unwrap_err();
        prop_assert_eq!(named(&err), Some(limit.field), "{} = {}: {}", limit.field, v, err);
        assert_readable(&err.to_string());
    }

    #[test]
    fn particle_counts_and_horizons_are_bounded(n in 0usize..4_000_000, h in 0u64..40_000_000) {
        let mut p = filter_params();
        p.particles = n;
        let ok = (2..=1_000_000).contains(&n);
        prop_assert_eq!(p.validate().is_ok(), ok, "particles {}", n);
        let mut p = filter_params();
        p.rul_horizon_landings = h;
        let ok = (1..=10_000_000).contains(&h);
        prop_assert_eq!(p.validate().is_ok(), ok, "horizon {}", h);
    }
}
