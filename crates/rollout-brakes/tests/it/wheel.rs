//! Wheel spin: rolling dynamics, stiction hold at ω = 0, no reversal, no chattering.

use approx::assert_relative_eq;
use proptest::prelude::*;
use rollout_brakes::{
    applied_brake_torque_nm, project_wheel_speed, wheel_acceleration, WheelParams,
};

/// One RK4 step of ω for constant torques, then the projection ω ← max(0, ω).
fn rk4_omega(w: &WheelParams, omega: f64, g: f64, c: f64, m: f64, h: f64) -> f64 {
    let f = |o: f64| wheel_acceleration(w, o, g, c, m);
    let k1 = f(omega);
    let k2 = f(omega + 0.5 * h * k1);
    let k3 = f(omega + 0.5 * h * k2);
    let k4 = f(omega + h * k3);
    project_wheel_speed(omega + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4))
}

#[test]
fn rolling_wheel_obeys_newton() {
    // J·ω̇ = G − T_b − M_roll: (3000 − 1000 − 95)/1.2 = 1587.5 rad/s².
    let w = WheelParams::reference_main();
    assert_relative_eq!(
        wheel_acceleration(&w, 100.0, 3000.0, 1000.0, 95.0),
        1587.5,
        max_relative = 1e-12
    );
    // Brake stronger than the ground torque: decelerates at (2000 − 3500)/1.2 = −1250 rad/s².
    assert_relative_eq!(
        wheel_acceleration(&w, 100.0, 2000.0, 3500.0, 0.0),
        -1250.0,
        max_relative = 1e-12
    );
    // Nose wheel: J = 0.3 kg·m², 30 N·m of rolling moment alone: −100 rad/s².
    let n = WheelParams::reference_nose();
    assert_relative_eq!(
        wheel_acceleration(&n, 10.0, 0.0, 0.0, 30.0),
        -100.0,
        max_relative = 1e-12
    );
}

#[test]
fn touchdown_spin_up_from_rest() {
    // A stopped wheel under a ground torque with no brake spins up at G/J:
    // μ(1)·Fz·Re = 0.757·18,909·0.25 = 3,578.5 N·m → 2,982 rad/s².
    let w = WheelParams::reference_main();
    let g = 0.757 * 18_909.0 * 0.25;
    assert_relative_eq!(
        wheel_acceleration(&w, 0.0, g, 0.0, 0.0),
        g / 1.2,
        max_relative = 1e-12
    );
}

#[test]
fn brake_holds_a_locked_wheel_and_releases_it_when_outgrown() {
    let w = WheelParams::reference_main();
    // Held: G = 3,578 N·m < capacity 5,916 N·m.
    assert_eq!(
        wheel_acceleration(&w, 0.0, 3578.0, 5916.0, 95.0).to_bits(),
        0.0_f64.to_bits()
    );
    assert_relative_eq!(applied_brake_torque_nm(0.0, 3578.0, 5916.0, 95.0), 3483.0);
    // Breaks away: G = 3,578 N·m > capacity 2,000 + 95: (3578 − 2095)/1.2.
    assert_relative_eq!(
        wheel_acceleration(&w, 0.0, 3578.0, 2000.0, 95.0),
        (3578.0 - 2095.0) / 1.2,
        max_relative = 1e-12
    );
    // A reversed ground torque cannot turn a stopped wheel backwards.
    assert_eq!(
        wheel_acceleration(&w, 0.0, -500.0, 0.0, 0.0).to_bits(),
        0.0_f64.to_bits()
    );
}

#[test]
fn braked_wheel_stops_in_the_analytic_time_and_stays_stopped() {
    // ω0 = 40 rad/s, net torque −600 N·m: stops at t = J·ω0/600 = 0.08 s, linearly.
    let w = WheelParams::reference_main();
    let h = 1e-4;
    let mut omega = 40.0;
    let mut t = 0.0;
    let mut stop_time = None;
    for _ in 0..2000 {
        omega = rk4_omega(&w, omega, 1000.0, 1500.0, 100.0, h);
        t += h;
        if omega > 0.0 {
            assert_relative_eq!(omega, 40.0 - 500.0 * t, epsilon = 1e-9);
        } else if stop_time.is_none() {
            stop_time = Some(t);
        }
    }
    let stop = stop_time.expect("the wheel stops");
    assert!((stop - 0.08).abs() <= 1.5 * h, "stopped at {stop}");
    // After stopping it stays exactly at zero.
    assert_eq!(omega.to_bits(), 0.0_f64.to_bits());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// For any sequence of ground torques (either sign), brake capacities and rolling moments,
    /// a stopped or overshot wheel is never accelerated backwards, and the pure derivative at
    /// ω ≤ 0 is never negative (so no RK4 stage can push it backwards).
    #[test]
    fn wheel_never_spins_backwards(
        omega0 in 0.0..250.0_f64,
        inputs in prop::collection::vec((-8000.0..8000.0_f64, 0.0..8000.0_f64, 0.0..200.0_f64, 1usize..400), 1..30),
    ) {
        let w = WheelParams::reference_main();
        let h = 1e-4;
        let mut omega = omega0;
        for (g, c, m, n) in inputs {
            for probe in [-1e-3, -1e-9, 0.0] {
                prop_assert!(wheel_acceleration(&w, probe, g, c, m) >= 0.0);
            }
            for _ in 0..n {
                // The raw RK4 update (before the projection) overshoots zero by at most one
                // step of the rolling deceleration: |ω̇|·h.
                let f = |o: f64| wheel_acceleration(&w, o, g, c, m);
                let k1 = f(omega);
                let k2 = f(omega + 0.5 * h * k1);
                let k3 = f(omega + 0.5 * h * k2);
                let k4 = f(omega + h * k3);
                let raw = omega + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
                let worst_decel = (c + m + g.abs()) / w.inertia_kg_m2;
                prop_assert!(raw >= -worst_decel * h, "raw {raw} from {omega}");
                let next = project_wheel_speed(raw);
                prop_assert!(next >= 0.0);
                // No chattering: while the resisting torque wins (G ≤ C + M), ω never rises.
                if g <= c + m {
                    prop_assert!(next <= omega, "ω rose from {omega} to {next} with G ≤ C");
                }
                // Brakes only remove energy: ω never rises faster than without the brake.
                prop_assert!(f(omega) <= wheel_acceleration(&w, omega, g, 0.0, m));
                omega = next;
            }
        }
    }

    /// Once stopped under a winning brake, the wheel stays at exactly zero for any number of
    /// steps and any inputs that keep G ≤ C + M (the hold is exact, not a limit cycle).
    #[test]
    fn held_wheel_stays_exactly_at_zero(
        seq in prop::collection::vec((0.0..6000.0_f64, 0.0..1.0_f64, 0.0..150.0_f64), 1..50),
    ) {
        let w = WheelParams::reference_main();
        let mut omega = 0.0;
        for (c, frac, m) in seq {
            let g = frac * (c + m);
            for _ in 0..50 {
                omega = rk4_omega(&w, omega, g, c, m, 1e-4);
                prop_assert_eq!(omega.to_bits(), 0.0_f64.to_bits());
            }
        }
    }
}
