//! Benchmark of the per-tire cost the simulator pays: one `rates` call (four per RK4 step) and
//! one full RK4 step, on a braking sample and a spin-up sample. Prints ns per call.

use std::hint::black_box;
use std::time::Instant;

use rollout_wear::{rates, rk4_step, ContactSample, TreadParams, TreadState};

/// Calls per measurement.
const CALLS: u32 = 2_000_000;

fn time_ns(mut f: impl FnMut()) -> f64 {
    // Warm-up, then the timed run.
    for _ in 0..CALLS / 10 {
        f();
    }
    let start = Instant::now();
    for _ in 0..CALLS {
        f();
    }
    start.elapsed().as_secs_f64() * 1e9 / f64::from(CALLS)
}

fn main() {
    let p = TreadParams::reference_main();
    let mut s = TreadState::initial(288.15);
    s.contact_time_s = 1.0;
    s.heated_fraction = 0.5;
    s.surface_temp_k = 330.0;
    for (name, c) in [
        (
            "braking λ 0.05",
            ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15),
        ),
        (
            "spin-up λ 0.6",
            ContactSample::braking(19_000.0, 50.0, 0.6, 0.8, 288.15),
        ),
    ] {
        let per_rates = time_ns(|| {
            black_box(rates(black_box(&p), black_box(&s), black_box(&c)));
        });
        let per_step = time_ns(|| {
            black_box(rk4_step(
                black_box(&p),
                black_box(&s),
                black_box(&c),
                black_box(1e-4),
            ));
        });
        println!("{name}: rates {per_rates:.1} ns/call, rk4_step {per_step:.1} ns/step");
        // A 60 s roll-out at h = 1e-4 s with three tires.
        println!(
            "  60 s roll-out, 3 tires, h = 1e-4 s: {:.1} ms of tread physics",
            per_step * 3.0 * 6e5 / 1e6
        );
    }
}
