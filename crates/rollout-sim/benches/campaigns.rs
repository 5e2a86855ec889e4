//! Wall time of the directional campaigns C1–C4 (and the sensitivity study) on the calibrated
//! reference scenario, with rayon's default pool (all cores): `cargo bench -p rollout-sim
//! --bench campaigns`. Prints one line per campaign: runs, wall time, time per run.

use rollout_sim::campaign::directional as dir;
use rollout_sim::Scenario;
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

fn time<R>(name: &str, f: impl FnOnce(&(dyn Fn() + Sync)) -> R) -> f64 {
    let runs = AtomicUsize::new(0);
    let tick = || {
        runs.fetch_add(1, Ordering::Relaxed);
    };
    let t0 = Instant::now();
    black_box(f(&tick));
    let wall = t0.elapsed().as_secs_f64();
    let n = runs.load(Ordering::Relaxed).max(1);
    println!(
        "{name:>22}: {n:>3} runs  {wall:>7.2} s wall  {:>6.3} s/run (wall, {} threads)",
        wall / n as f64,
        rayon::current_num_threads()
    );
    wall
}

fn main() {
    let base = Scenario::default_scenario();
    let mut total = 0.0;
    total += time("C1 authority", |p| dir::authority(&base, p));
    total += time("C2 commands", |p| dir::commands(&base, p));
    total += time("sensitivity", |p| dir::sensitivity(&base, p));
    total += time("C3 latency", |p| dir::latency(&base, p));
    total += time("C4 latency-requirement", |p| {
        dir::latency_requirement(&base, dir::LOCKED_WHEEL_THRESHOLD_S, p)
    });
    println!("{:>22}: {total:.2} s wall", "directional total");
}
