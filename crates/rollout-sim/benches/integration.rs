//! Wall-time benchmark (divan) of the integration modes: the default scenario in the reference
//! mode (RK4, h = 1e-4 s) and in the fast mode, on one core, recorder off, side by side in one
//! process; first the derivative evaluations per run (counted through the nose tire, which the
//! model calls once per evaluation) and the fast mode's deviation from the reference on the
//! summary.
//!
//! `cargo bench -p rollout-sim --bench integration`. Instructions per evaluation (load
//! independent): `benches/instructions.sh`.

use divan::{black_box, Bencher};
use rollout_sim::{simulate, simulate_with_tires, IntegrationMethod, Scenario, Summary};
use rollout_tire::{ContactInput, Surface, TireForces, TireModel};
use std::sync::atomic::{AtomicU64, Ordering};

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

/// The default scenario in `method`, recorder off (the campaigns' setting: summary only).
fn scenario(method: IntegrationMethod) -> Scenario {
    let mut base = Scenario::default_scenario();
    base.recorder.rate_hz = 0.0;
    base.with_integrator(method)
}

/// Derivative evaluations and summary of one run.
fn counted(s: &Scenario) -> (u64, Summary) {
    let main = rollout_tire::TireModelKind::MagicFormula.main_gear_preset();
    let nose = rollout_tire::TireModelKind::NoseCornering.nose_gear_preset();
    let counting = Counting {
        inner: &*nose,
        calls: AtomicU64::new(0),
    };
    let out = simulate_with_tires(s, &*main, &counting).expect("the default scenario runs");
    (counting.calls.load(Ordering::Relaxed), out.summary)
}

fn rel(a: f64, b: f64) -> f64 {
    100.0 * (a - b) / b
}

fn main() {
    let (r_evals, rs) = counted(&scenario(IntegrationMethod::Rk4));
    let (f_evals, fs) = counted(&scenario(IntegrationMethod::Fast));
    println!(
        "default scenario ({:.2} s simulated), one core, no recording",
        rs.time_s
    );
    println!(
        "evaluations: reference {r_evals} ({:.2} per ms simulated), fast {f_evals} ({:.2} per ms), {:.1}x fewer",
        r_evals as f64 / (1e3 * rs.time_s),
        f_evals as f64 / (1e3 * fs.time_s),
        r_evals as f64 / f_evals as f64
    );
    println!(
        "fast - reference: max yaw {:+.4} %, max lateral {:+.4} %, path {:+.4} %, time {:+.4} %",
        rel(fs.max_yaw_deg, rs.max_yaw_deg),
        rel(fs.max_lateral_m, rs.max_lateral_m),
        rel(fs.path_m, rs.path_m),
        rel(fs.time_s, rs.time_s)
    );
    divan::main();
}

/// Reference mode: RK4 at h = 1e-4 s.
#[divan::bench(sample_count = 5, sample_size = 1)]
fn reference(bencher: Bencher) {
    let s = scenario(IntegrationMethod::Rk4);
    bencher.bench_local(|| simulate(black_box(&s)).expect("the default scenario runs"));
}

/// Fast mode: Heun–Euler 2(1) sub-steps inside 1 kHz controller periods.
#[divan::bench(sample_count = 41, sample_size = 1)]
fn fast(bencher: Bencher) {
    let s = scenario(IntegrationMethod::Fast);
    bencher.bench_local(|| simulate(black_box(&s)).expect("the default scenario runs"));
}
