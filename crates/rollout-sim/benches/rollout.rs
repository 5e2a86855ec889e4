//! Benchmark of the simulator: wall time of the default scenario at the reference RK4 step
//! (1e-4 s) on one core, the cost per derivative evaluation, and the process's peak memory.
//!
//! Run with `cargo bench -p rollout-sim`. Prints its figures; asserts nothing.

use rollout_sim::{simulate, Scenario};
use std::hint::black_box;
use std::time::Instant;

/// Repetitions; the fastest is reported (the least disturbed by other load on the machine).
const REPEATS: usize = 5;

/// Peak resident set size of this process (VmHWM), kB, from /proc/self/status (Linux).
fn peak_memory_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let scenario = Scenario::default_scenario();
    let mut best = f64::INFINITY;
    let mut last = None;
    for _ in 0..REPEATS {
        let t0 = Instant::now();
        let out = simulate(black_box(&scenario)).expect("the default scenario runs");
        best = best.min(t0.elapsed().as_secs_f64());
        last = Some(out);
    }
    let out = last.expect("at least one run");
    let sim_time = out.summary.time_s;
    let steps = (sim_time / scenario.integrator.step_s).round();
    let evals = 4.0 * steps;
    println!(
        "rollout-sim benchmark: default scenario, RK4 h = {} s, controllers {} Hz, recorder {} Hz",
        scenario.integrator.step_s,
        scenario.integrator.controller_rate_hz,
        scenario.recorder.rate_hz
    );
    println!("  simulated time        {sim_time:.3} s ({steps:.0} steps, {evals:.0} derivative evaluations)");
    println!("  wall time (best of {REPEATS})  {best:.3} s");
    println!("  real-time factor      {:.0}x", sim_time / best);
    println!("  per step              {:.0} ns", best / steps * 1e9);
    println!(
        "  per derivative eval   {:.0} ns (whole loop / 4 per step)",
        best / evals * 1e9
    );
    println!(
        "  45 s roll-out, scaled {:.3} s (target 0.5 s)",
        best * 45.0 / sim_time
    );
    println!("  samples recorded      {}", out.history.len());
    match peak_memory_kb() {
        Some(kb) => println!("  peak memory (VmHWM)   {:.1} MB", kb as f64 / 1024.0),
        None => println!("  peak memory (VmHWM)   unavailable"),
    }
}
