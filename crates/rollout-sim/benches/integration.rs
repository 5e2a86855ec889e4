//! Benchmark of the integration modes (issue 10): wall time of the default scenario in the
//! reference mode (RK4, h = 1e-4 s) and in the fast mode, on one core, side by side in one
//! run, with the fast mode's deviation from the reference on the summary metrics.
//!
//! `cargo bench -p rollout-sim --bench integration`

use rollout_sim::{simulate, IntegrationMethod, Scenario, Summary};
use std::hint::black_box;
use std::time::Instant;

/// Best and median wall time of `runs` simulations, s, and the last summary.
fn time(scenario: &Scenario, runs: usize) -> (f64, f64, Summary) {
    let mut times = Vec::with_capacity(runs);
    let mut last = None;
    for _ in 0..runs {
        let start = Instant::now();
        let out = simulate(black_box(scenario)).expect("the default scenario runs");
        times.push(start.elapsed().as_secs_f64());
        last = Some(out.summary);
    }
    times.sort_by(f64::total_cmp);
    let summary = last.expect("at least one run");
    (times[0], times[runs / 2], summary)
}

fn rel(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

fn main() {
    let mut base = Scenario::default_scenario();
    base.recorder.rate_hz = 0.0; // the campaigns' setting: summary only
    let reference = base.clone().with_integrator(IntegrationMethod::Rk4);
    let fast = base.with_integrator(IntegrationMethod::Fast);
    let (r_best, r_med, rs) = time(&reference, 7);
    let (f_best, f_med, fs) = time(&fast, 31);
    println!(
        "default scenario ({:.2} s simulated), one core, no recording",
        rs.time_s
    );
    println!(
        "reference (RK4, h = 1e-4 s): best {:8.2} ms  median {:8.2} ms  ({:.0}x real time)",
        1e3 * r_best,
        1e3 * r_med,
        rs.time_s / r_med
    );
    println!(
        "fast (Heun-Euler, 1 kHz)   : best {:8.2} ms  median {:8.2} ms  ({:.0}x real time)",
        1e3 * f_best,
        1e3 * f_med,
        fs.time_s / f_med
    );
    println!("speed-up (median)          : {:.1}x", r_med / f_med);
    println!(
        "fast - reference: max yaw {:+.4} %, max lateral {:+.4} %, path {:+.4} %, time {:+.4} %",
        rel(fs.max_yaw_deg, rs.max_yaw_deg),
        rel(fs.max_lateral_m, rs.max_lateral_m),
        rel(fs.path_m, rs.path_m),
        rel(fs.time_s, rs.time_s)
    );
}
