//! Benchmark of the integration modes (docs/integration.md): wall time of the default scenario in the
//! reference mode (RK4, h = 1e-4 s) and in the fast mode, on one core, side by side in one
//! run; derivative evaluations per run (counted through the nose tire, which the model calls
//! once per evaluation) and the fast mode's deviation from the reference on the summary.
//!
//! `cargo bench -p rollout-sim --bench integration`. Prints its figures; asserts nothing.

use rollout_sim::{simulate, simulate_with_tires, IntegrationMethod, Scenario, Summary};
use rollout_tire::{ContactInput, Surface, TireForces, TireModel};
use std::hint::black_box;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::Instant;

/// Timed runs of the reference mode (≈ 1–2 s each) and of the fast mode.
const REFERENCE_RUNS: usize = 5;
const FAST_RUNS: usize = 41;

/// A tire model that counts its calls (not used in the timed runs).
struct Counting<'a> {
    inner: &'a dyn TireModel,
    calls: AtomicU64,
}

impl TireModel for Counting<'_> {
    fn forces(&self, input: &ContactInput) -> TireForces {
        self.calls.fetch_add(1, Ordering::Relaxed);
        self.inner.forces(input)
    }
    fn peak_friction(&self, surface: Surface) -> f64 {
        self.inner.peak_friction(surface)
    }
    fn name(&self) -> &str {
        self.inner.name()
    }
}

/// Derivative evaluations of one run.
fn evaluations(s: &Scenario) -> u64 {
    let main = s.tires.main.main_gear_preset();
    let nose = s.tires.nose.nose_gear_preset();
    let counting = Counting {
        inner: &*nose,
        calls: AtomicU64::new(0),
    };
    simulate_with_tires(s, &*main, &counting).expect("the default scenario runs");
    counting.calls.load(Ordering::Relaxed)
}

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
    (times[0], times[runs / 2], last.expect("at least one run"))
}

fn rel(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

fn main() {
    let mut base = Scenario::default_scenario();
    base.recorder.rate_hz = 0.0; // the campaigns' setting: summary only
    let reference = base.clone().with_integrator(IntegrationMethod::Rk4);
    let fast = base.with_integrator(IntegrationMethod::Fast);
    let (r_best, r_med, rs) = time(&reference, REFERENCE_RUNS);
    let (f_best, f_med, fs) = time(&fast, FAST_RUNS);
    let (r_evals, f_evals) = (evaluations(&reference), evaluations(&fast));
    println!(
        "default scenario ({:.2} s simulated), one core, no recording",
        rs.time_s
    );
    for (name, best, med, evals, s) in [
        ("reference (RK4, h = 1e-4 s)", r_best, r_med, r_evals, &rs),
        ("fast (Heun-Euler, 1 kHz)   ", f_best, f_med, f_evals, &fs),
    ] {
        println!(
            "{name}: best {:8.2} ms  median {:8.2} ms  {:>7} evaluations ({:.2} per ms simulated, {:.2} us each)  {:.0}x real time",
            1e3 * best,
            1e3 * med,
            evals,
            evals as f64 / (1e3 * s.time_s),
            1e6 * best / evals as f64,
            s.time_s / med
        );
    }
    println!(
        "speed-up: {:.1}x (best), {:.1}x (median); evaluations {:.1}x fewer",
        r_best / f_best,
        r_med / f_med,
        r_evals as f64 / f_evals as f64
    );
    println!(
        "fast - reference: max yaw {:+.4} %, max lateral {:+.4} %, path {:+.4} %, time {:+.4} %",
        rel(fs.max_yaw_deg, rs.max_yaw_deg),
        rel(fs.max_lateral_m, rs.max_lateral_m),
        rel(fs.path_m, rs.path_m),
        rel(fs.time_s, rs.time_s)
    );
}
