//! The nose-gear cornering law against its hand-written formula.

use crate::*;
use approx::{assert_abs_diff_eq, assert_relative_eq};
use rollout_tire::{CorneringStiffness, NoseCornering, Surface, TireModel};

/// Cα(Fz) = −p1·Fz0·sin(p3·atan(Fz/(p2·Fz0))) with the thesis's coefficients [T].
fn stiffness_oracle(fz: f64) -> f64 {
    let (p1, p2, p3, fz0) = (-5.614, 0.909, 2.5, 8_251.0);
    -p1 * fz0 * (p3 * (fz / (p2 * fz0)).atan()).sin()
}

#[test]
fn side_force_is_the_tanh_law() {
    let nose = NoseCornering::thesis_nose_gear();
    for (surface, mu) in [(Surface::dry(), 0.8), (Surface::wet(), 0.4)] {
        for &fz in &[500.0, 3_000.0, NOSE_STATIC_LOAD_N, 12_000.0] {
            for &deg in &[0.5_f64, 2.0, 6.0, 15.0, 60.0] {
                let a = deg.to_radians();
                let expected = -mu * fz * (stiffness_oracle(fz) * a / (mu * fz)).tanh();
                let f = forces(&nose, fz, 0.0, a, surface);
                assert_relative_eq!(f.fy_n, expected, max_relative = 1e-12);
            }
        }
    }
}

#[test]
fn unbraked_wheel_has_only_rolling_resistance_along_x() {
    let nose = NoseCornering::thesis_nose_gear();
    for &l in &[-1.0, 0.0, 0.3, 1.0] {
        let f = forces(&nose, NOSE_STATIC_LOAD_N, l, 0.05, Surface::dry());
        assert_abs_diff_eq!(f.fx_n, 0.0);
        assert_abs_diff_eq!(
            f.rolling_resistance_n,
            0.02 * NOSE_STATIC_LOAD_N,
            epsilon = 1e-9
        );
    }
}

#[test]
fn saturates_at_runway_friction() {
    let nose = NoseCornering::thesis_nose_gear();
    let f = forces(
        &nose,
        NOSE_STATIC_LOAD_N,
        0.0,
        89_f64.to_radians(),
        Surface::wet(),
    );
    assert_relative_eq!(-f.fy_n, 0.4 * NOSE_STATIC_LOAD_N, max_relative = 1e-9);
    assert_abs_diff_eq!(nose.peak_friction(Surface::wet()), 0.4);
}

#[test]
fn stiffness_does_not_depend_on_the_surface() {
    // Same initial slope on dry and wet (Cα is a carcass property; only μ changes).
    let nose = NoseCornering::thesis_nose_gear();
    let slope = |s| {
        derivative(
            |a| -forces(&nose, NOSE_STATIC_LOAD_N, 0.0, a, s).fy_n,
            0.0,
            1e-8,
        )
    };
    assert_relative_eq!(
        slope(Surface::dry()),
        slope(Surface::wet()),
        max_relative = 1e-6
    );
}

#[test]
fn stiffness_is_held_above_the_load_limit_and_stays_positive() {
    let k = CorneringStiffness::thesis_nose_gear();
    assert_relative_eq!(
        k.at_load(10_000.0),
        stiffness_oracle(10_000.0),
        max_relative = 1e-12
    );
    let at_limit = stiffness_oracle(15_120.0);
    assert!(at_limit > 0.0);
    for &fz in &[15_120.0, 23_083.0, 30_000.0, 40_000.0] {
        assert_relative_eq!(k.at_load(fz), at_limit, max_relative = 1e-12);
    }
    // The unclamped fit would be negative at 30 kN, which is why the limit exists.
    assert!(stiffness_oracle(30_000.0) < 0.0);
    // Zero-stiffness load p2·Fz0·tan(π/p3) = 23,083 N.
    assert_abs_diff_eq!(k.zero_stiffness_load_n(), 23_083.1, epsilon = 0.1);
}
