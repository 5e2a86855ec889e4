//! Gear-walk notch: unit DC gain, a null at the notch frequency, the analytic gain elsewhere.

use rollout_brakes::notch::{NotchFilter, NotchParams};
use std::f64::consts::PI;

/// Steady-state amplitude ratio of the filter for a sinusoid of `f_hz` sampled at `dt`.
fn gain(f_hz: f64, dt: f64) -> f64 {
    let mut filt = NotchFilter::new(NotchParams::reference()).unwrap();
    let n = (3.0 / dt) as usize; // 3 s: the slowest pole decays as exp(−ζω0 t) = e^{-56}
    let mut peak = 0.0_f64;
    for k in 0..n {
        let t = k as f64 * dt;
        let y = filt.filter(1.0 + (2.0 * PI * f_hz * t).sin(), dt) - 1.0;
        if t > 2.0 {
            peak = peak.max(y.abs());
        }
    }
    peak
}

#[test]
fn notch_rejects_the_gear_walk_frequency() {
    // At exactly f0 = 15 Hz the pre-warped bilinear notch has a zero on the unit circle.
    assert!(gain(15.0, 1e-3) < 1e-3, "{}", gain(15.0, 1e-3));
    assert!(gain(15.0, 2e-4) < 1e-3);
}

#[test]
fn notch_passes_other_frequencies_with_the_analytic_gain() {
    // |H(jω)| = |ω0² − ω²| / sqrt((ω0² − ω²)² + (2ζω0ω)²); at ω = 2ω0, ζ = 0.2:
    // 3/sqrt(9 + 0.64) = 0.966; at ω = ω0/4: (15/16)/sqrt((15/16)² + 0.01) = 0.9943.
    // The bilinear map warps frequencies away from f0 slightly: 1 % tolerance at 1 kHz.
    let g2 = gain(30.0, 1e-3);
    assert!((g2 - 3.0 / (9.64_f64).sqrt()).abs() < 0.01, "{g2}");
    let g4 = gain(3.75, 1e-3);
    let expected = (15.0 / 16.0) / ((15.0_f64 / 16.0).powi(2) + 0.01).sqrt();
    assert!((g4 - expected).abs() < 0.01, "{g4} vs {expected}");
}

#[test]
fn notch_has_unit_dc_gain_and_no_start_transient() {
    let mut f = NotchFilter::new(NotchParams::reference()).unwrap();
    for _ in 0..500 {
        let y = f.filter(0.05, 1e-3);
        assert!((y - 0.05).abs() < 1e-12);
    }
}
