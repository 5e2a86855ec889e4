//! The state as an RK4 integrator sees it: smoothness (4th-order convergence) and carrying a
//! worn tire from one landing to the next.

use approx::assert_relative_eq;
use rollout_wear::{rk4_step, ContactSample, TreadParams, TreadState};

use crate::common::AMBIENT_K;

#[test]
fn rates_are_smooth_enough_for_fourth_order_convergence() {
    // Reference at h = 1e-5 s; at h = 2 ms and 1 ms the error must fall by ≈ 2⁴ = 16 if the
    // right-hand side is smooth along the trajectory. The sample is held over each step (so
    // the ramp itself is piecewise constant at the step): use a ramp-free comparison, the
    // surface temperature at a fixed sample.
    let p = TreadParams::reference_main();
    let c = ContactSample::braking(19_000.0, 50.0, 0.3, 0.8, AMBIENT_K);
    let run = |h: f64| {
        let mut s = TreadState::initial(AMBIENT_K);
        for _ in 0..(0.1 / h).round() as usize {
            s = rk4_step(&p, &s, &c, h);
        }
        s.surface_temp_k
    };
    let reference = run(1e-5);
    let e1 = (run(1e-3) - reference).abs();
    let e2 = (run(5e-4) - reference).abs();
    assert!(e1 > 0.0 && e2 > 0.0);
    let order = (e1 / e2).log2();
    assert!(order > 3.5, "observed order {order} (errors {e1}, {e2})");
    // The simulator's step (1e-4 s) is then accurate to far below a millikelvin.
    assert!((run(1e-4) - reference).abs() < 1e-3);
}

#[test]
fn next_landing_keeps_the_wear_and_resets_the_heat() {
    let mut s = TreadState::initial(AMBIENT_K);
    s.worn_volume_m3 = 4e-6;
    s.flat_spot_depth_m = 1e-4;
    s.surface_temp_k = 400.0;
    s.heat_into_tire_j = 1e4;
    s.contact_time_s = 40.0;
    let n = s.next_landing(300.0);
    assert_relative_eq!(n.worn_volume_m3, 4e-6, max_relative = 1e-15);
    assert_relative_eq!(n.flat_spot_depth_m, 1e-4, max_relative = 1e-15);
    assert_eq!(
        n,
        TreadState {
            worn_volume_m3: 4e-6,
            flat_spot_depth_m: 1e-4,
            ..TreadState::initial(300.0)
        }
    );
}

#[test]
fn state_arithmetic_is_fieldwise() {
    let mut a = TreadState::initial(300.0);
    a.worn_volume_m3 = 2.0;
    a.heated_fraction = 0.5;
    let b = a + a * 0.5;
    assert_relative_eq!(b.surface_temp_k, 450.0, max_relative = 1e-15);
    assert_relative_eq!(b.worn_volume_m3, 3.0, max_relative = 1e-15);
    assert_relative_eq!(b.heated_fraction, 0.75, max_relative = 1e-15);
}
