//! The RK4 reference integrator: 4th-order convergence on a linear oscillator.

use rollout_sim::{rk4_step, steps_per_period, Vec3};

/// Integrates x'' = −x from (1, 0) to t = 1 with step h; returns the position error
/// against cos(1).
fn oscillator_error(h: f64) -> f64 {
    let n = (1.0 / h).round() as usize;
    let mut y = Vec3::new(1.0, 0.0, 0.0);
    let mut t = 0.0;
    for _ in 0..n {
        y = rk4_step(t, y, h, |_, s: &Vec3| (Vec3::new(s.y, -s.x, 0.0), ())).0;
        t += h;
    }
    (y.x - 1f64.cos()).abs()
}

#[test]
fn rk4_is_fourth_order() {
    let e1 = oscillator_error(0.1);
    let e2 = oscillator_error(0.05);
    let order = (e1 / e2).log2();
    assert!((order - 4.0).abs() < 0.15, "observed order {order}");
}

#[test]
fn controller_period_must_be_whole_steps() {
    assert_eq!(steps_per_period(1e-4, 1000.0), Some(10));
    assert_eq!(steps_per_period(5e-5, 1000.0), Some(20));
    assert_eq!(steps_per_period(3e-4, 1000.0), None);
}
