//! Wall-time benchmark (divan) of the simulator: the default scenario at the reference RK4
//! step (1e-4 s) on one core with the 100 Hz recorder, and the process's peak memory.
//!
//! `cargo bench -p rollout-sim --bench rollout`. Prints the run's figures (simulated time,
//! steps, derivative evaluations, samples), then divan's timing (5 runs), then the peak
//! memory. Instructions per evaluation: `benches/instructions.sh`.

use divan::{black_box, Bencher};
use rollout_sim::{simulate, Scenario};

/// Peak resident set size of this process (VmHWM), kB, from /proc/self/status (Linux).
fn peak_memory_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

fn main() {
    let scenario = Scenario::default_scenario();
    let out = simulate(&scenario).expect("the default scenario runs");
    let sim_time = out.summary.time_s;
    let steps = (sim_time / scenario.integrator.step_s).round();
    println!(
        "default scenario: RK4 h = {} s, controllers {} Hz, recorder {} Hz",
        scenario.integrator.step_s,
        scenario.integrator.controller_rate_hz,
        scenario.recorder.rate_hz
    );
    println!(
        "  simulated {sim_time:.3} s, {steps:.0} steps, {:.0} derivative evaluations, {} samples recorded",
        4.0 * steps,
        out.history.len()
    );
    divan::main();
    match peak_memory_kb() {
        Some(kb) => println!("peak memory (VmHWM) {:.1} MB", kb as f64 / 1024.0),
        None => println!("peak memory (VmHWM) unavailable"),
    }
}

/// One whole default roll-out (divide by the simulated time for the real-time factor).
#[divan::bench(sample_count = 5, sample_size = 1)]
fn default_scenario_rk4(bencher: Bencher) {
    let scenario = Scenario::default_scenario();
    bencher.bench_local(|| simulate(black_box(&scenario)).expect("the default scenario runs"));
}
