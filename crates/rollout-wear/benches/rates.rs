//! Wall-time benchmark (divan) of the per-tire cost the simulator pays: one `rates` call (four
//! per RK4 step) and one full RK4 step of the tread alone, on a braking sample and a spin-up
//! sample. `cargo bench -p rollout-wear`.

use divan::{black_box, Bencher};
use rollout_wear::{rates, rk4_step, ContactSample, TreadParams, TreadState};

fn main() {
    divan::main();
}

/// A warm tread mid-roll-out.
fn state() -> TreadState {
    let mut s = TreadState::initial(288.15);
    s.contact_time_s = 1.0;
    s.heated_fraction = 0.5;
    s.surface_temp_k = 330.0;
    s
}

/// Braking at λ = 0.05 (μ 0.39) or the spin-up at λ = 0.6 (μ 0.8), 19 kN at 50 m/s.
fn sample(case: &str) -> ContactSample {
    if case == "braking" {
        ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15)
    } else {
        ContactSample::braking(19_000.0, 50.0, 0.6, 0.8, 288.15)
    }
}

#[divan::bench(args = ["braking", "spin_up"])]
fn rates_call(bencher: Bencher, case: &str) {
    let (p, s, c) = (TreadParams::reference_main(), state(), sample(case));
    bencher.bench_local(|| rates(black_box(&p), black_box(&s), black_box(&c)));
}

#[divan::bench(args = ["braking", "spin_up"])]
fn rk4_step_1e_4(bencher: Bencher, case: &str) {
    let (p, s, c) = (TreadParams::reference_main(), state(), sample(case));
    bencher.bench_local(|| rk4_step(black_box(&p), black_box(&s), black_box(&c), black_box(1e-4)));
}
