//! The Dugoff model against its textbook form (docs/model.md §6.3).

use crate::*;
use approx::{assert_abs_diff_eq, assert_relative_eq};
use rollout_tire::{Dugoff, Surface};

/// Textbook Dugoff (valid for λ < 1): returns (Fx, Fy) with the textbook signs (positive for
/// positive slip).
fn textbook(cx: f64, cy: f64, mu: f64, fz: f64, l: f64, a: f64) -> (f64, f64) {
    let t = a.tan();
    let big_l = mu * fz * (1.0 - l) / (2.0 * ((cx * l).powi(2) + (cy * t).powi(2)).sqrt());
    let f = if big_l < 1.0 {
        big_l * (2.0 - big_l)
    } else {
        1.0
    };
    (cx * l / (1.0 - l) * f, cy * t / (1.0 - l) * f)
}

#[test]
fn matches_textbook_form_on_both_branches() {
    let d = Dugoff::thesis_main_gear();
    let fz = MAIN_STATIC_LOAD_N;
    let cases = [
        (
            Surface::dry(),
            6.5 * 1.346 * 0.86,
            10.3 * 1.324 * 0.457,
            0.8,
        ),
        (
            Surface::wet(),
            10.5 * 1.323 * 0.43,
            12.4 * 1.312 * 0.229,
            0.4,
        ),
    ];
    for (surface, kx, ky, mu) in cases {
        for &l in &[-0.5, -0.01, 0.005, 0.02, 0.05, 0.2, 0.6, 0.95] {
            for &deg in &[0.0_f64, 0.3, 2.0, 10.0, 45.0] {
                let a = deg.to_radians();
                let (ex, ey) = textbook(kx * fz, ky * fz, mu, fz, l, a);
                let f = forces(&d, fz, l, a, surface);
                assert_relative_eq!(-f.fx_n, ex, max_relative = 1e-12, epsilon = 1e-9);
                assert_relative_eq!(-f.fy_n, ey, max_relative = 1e-12, epsilon = 1e-9);
            }
        }
    }
}

#[test]
fn locked_wheel_has_the_finite_limit() {
    // λ → 1: L → 0 and f(L)/(1 − λ) → μFz/(2S)·2, so |F| → μ·Fz along the slip direction.
    let d = Dugoff::thesis_main_gear();
    let fz = MAIN_STATIC_LOAD_N;
    let locked = forces(&d, fz, 1.0, 0.0, Surface::dry());
    assert_relative_eq!(locked.fx_n, -0.8 * fz, max_relative = 1e-12);
    let near = forces(&d, fz, 1.0 - 1e-9, 0.0, Surface::dry());
    assert_relative_eq!(near.fx_n, locked.fx_n, max_relative = 1e-6);
    let a = 10_f64.to_radians();
    let skid = forces(&d, fz, 1.0, a, Surface::dry());
    assert_relative_eq!(skid.tangential_n(), 0.8 * fz, max_relative = 1e-12);
    // Direction of the force: along (Cx·1, Cy·tan α).
    let (kx, ky) = (6.5 * 1.346 * 0.86, 10.3 * 1.324 * 0.457);
    assert_relative_eq!(
        skid.fy_n / skid.fx_n,
        ky * a.tan() / kx,
        max_relative = 1e-12
    );
}

#[test]
fn friction_reduction_lowers_the_sliding_force() {
    // μ_eff = μ·(1 − ε_r·V·√(λ² + tan²α)) = 0.8·(1 − 0.01·40·1) = 0.48 for a locked wheel.
    let d = Dugoff {
        friction_reduction_s_m: 0.01,
        ..Dugoff::thesis_main_gear()
    };
    assert!(d.validate().is_ok());
    let f = forces(&d, 10_000.0, 1.0, 0.0, Surface::dry());
    assert_relative_eq!(f.fx_n, -0.48 * 10_000.0, max_relative = 1e-12);
}

#[test]
fn friction_coefficient_does_not_depend_on_load() {
    // Cx, Cy ∝ Fz: μ(λ, α) is load-independent.
    let d = Dugoff::thesis_main_gear();
    let a = 3_f64.to_radians();
    let light = forces(&d, 1_000.0, 0.1, a, Surface::wet());
    let heavy = forces(&d, 30_000.0, 0.1, a, Surface::wet());
    assert_relative_eq!(
        light.fx_n / 1_000.0,
        heavy.fx_n / 30_000.0,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        light.fy_n / 1_000.0,
        heavy.fy_n / 30_000.0,
        max_relative = 1e-12
    );
}

#[test]
fn nose_preset_and_rolling_resistance() {
    let d = Dugoff::thesis_nose_gear();
    assert!(d.validate().is_ok());
    let f = forces(&d, NOSE_STATIC_LOAD_N, 0.0, 0.0, Surface::dry());
    assert_abs_diff_eq!(f.fx_n, 0.0);
    assert_abs_diff_eq!(f.fy_n, 0.0);
    assert_abs_diff_eq!(
        f.rolling_resistance_n,
        0.02 * NOSE_STATIC_LOAD_N,
        epsilon = 1e-9
    );
}
