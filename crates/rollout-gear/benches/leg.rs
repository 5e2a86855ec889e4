//! Bench binary: cost of one `leg_derivative` call (the simulator calls it 3 legs × 4 RK4
//! stages per step) and of a full drop test; prints its figures, asserts nothing.

use rollout_gear::{
    drop_test, leg_derivative, DropTestConfig, GearLegParams, LegKinematics, MAIN_STATIC_LOAD_N,
    STANDARD_GRAVITY_M_S2,
};
use std::hint::black_box;
use std::time::Instant;

fn main() {
    let main = GearLegParams::reference_main();
    let eq = main.static_equilibrium(MAIN_STATIC_LOAD_N);
    let state = main.static_state(MAIN_STATIC_LOAD_N, eq.attachment_height_m);
    let calls = 5_000_000_u32;
    let start = Instant::now();
    let mut acc = 0.0;
    for i in 0..calls {
        let kin = LegKinematics {
            attachment_height_m: eq.attachment_height_m + 1e-9 * f64::from(i % 1000),
            attachment_velocity_m_s: -0.1,
            longitudinal_force_n: 0.0,
        };
        acc += leg_derivative(
            black_box(&main),
            black_box(&state),
            &kin,
            STANDARD_GRAVITY_M_S2,
        )
        .strut_force_n;
    }
    let per_call = start.elapsed().as_secs_f64() / f64::from(calls);
    black_box(acc);
    println!("leg_derivative: {:.1} ns/call", per_call * 1e9);

    let config = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 3.0);
    let runs = 20_u32;
    let start = Instant::now();
    for _ in 0..runs {
        black_box(drop_test(&main, black_box(&config)).expect("valid drop"));
    }
    let per_run = start.elapsed().as_secs_f64() / f64::from(runs);
    let steps = config.duration_s / config.step_s;
    println!(
        "drop_test (main, 3 m/s, {:.1} s at h = {:.0e} s, {steps:.0} RK4 steps): {:.1} ms/run",
        config.duration_s,
        config.step_s,
        per_run * 1e3
    );
}
