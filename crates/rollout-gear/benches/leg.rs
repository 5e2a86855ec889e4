//! Wall-time benchmark (divan): one leg derivative (the simulator evaluates 3 legs per
//! derivative evaluation), with and without the stored spring energy, and a full drop test.
//! `cargo bench -p rollout-gear`.

use divan::{black_box, Bencher};
use rollout_gear::{
    drop_test, leg_derivative, leg_dynamics, DropTestConfig, GearLegParams, LegKinematics,
    MAIN_STATIC_LOAD_N, STANDARD_GRAVITY_M_S2,
};

fn main() {
    divan::main();
}

/// Runs `f` on the main leg near static equilibrium, attachment heights cycling over 1 µm.
fn run(
    bencher: Bencher,
    f: fn(&GearLegParams, &rollout_gear::GearLegState, &LegKinematics, f64) -> f64,
) {
    let main = GearLegParams::reference_main();
    let eq = main.static_equilibrium(MAIN_STATIC_LOAD_N);
    let state = main.static_state(MAIN_STATIC_LOAD_N, eq.attachment_height_m);
    let mut i = 0_u32;
    bencher.bench_local(|| {
        i = (i + 1) % 1000;
        let kin = LegKinematics {
            attachment_height_m: eq.attachment_height_m + 1e-9 * f64::from(i),
            attachment_velocity_m_s: -0.1,
            longitudinal_force_n: 0.0,
        };
        f(
            black_box(&main),
            black_box(&state),
            &kin,
            STANDARD_GRAVITY_M_S2,
        )
    });
}

#[divan::bench]
fn leg_derivative_with_energy(bencher: Bencher) {
    run(bencher, |p, s, k, g| {
        let o = leg_derivative(p, s, k, g);
        o.strut_force_n + o.spring_energy_j
    });
}

#[divan::bench]
fn leg_dynamics_without_energy(bencher: Bencher) {
    run(bencher, |p, s, k, g| leg_dynamics(p, s, k, g).strut_force_n);
}

/// Main leg dropped at 3 m/s (RK4, the config's step and duration).
#[divan::bench(sample_count = 20, sample_size = 1)]
fn drop_test_main_3_m_s(bencher: Bencher) {
    let main = GearLegParams::reference_main();
    let config = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 3.0);
    bencher.bench_local(|| drop_test(&main, black_box(&config)).expect("valid drop"));
}
