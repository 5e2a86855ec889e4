//! Instruction-count benchmark driver: one simulation of the default scenario (recorder off)
//! in the integration mode given on the command line, inside a function callgrind can isolate.
//!
//! Not meant to be timed: `crates/rollout-sim/benches/instructions.sh` runs it once natively
//! with `--count` (derivative evaluations, counted through the nose tire, which the model calls
//! once per evaluation) and once under `valgrind --tool=callgrind
//! --toggle-collect=*instructions_measured_run*`, and prints instructions per evaluation.
//! Instruction counts do not depend on the machine's load the way wall time does.
//!
//! Usage: `instructions <reference|fast> [--count]`.

use rollout_sim::{simulate, simulate_with_tires, IntegrationMethod, RunOutput, Scenario};
use rollout_tire::{ContactInput, Surface, TireForces, TireModel};
use std::hint::black_box;
use std::sync::atomic::{AtomicU64, Ordering};

/// A tire model that counts its calls (used only in the `--count` run, never measured).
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

/// The measured region: exactly one `simulate` call. Its name is what the script's
/// `--toggle-collect` pattern matches, so it must stay out of line.
#[inline(never)]
fn instructions_measured_run(scenario: &Scenario) -> RunOutput {
    simulate(black_box(scenario)).expect("the default scenario runs")
}

fn main() {
    let mut args = std::env::args().skip(1);
    let mode = args.next().unwrap_or_else(|| "reference".to_owned());
    let count = args.next().as_deref() == Some("--count");
    let method = match mode.as_str() {
        "reference" => IntegrationMethod::Rk4,
        "fast" => IntegrationMethod::Fast,
        other => {
            eprintln!("unknown mode {other:?}: expected `reference` or `fast`");
            std::process::exit(2);
        }
    };
    let mut scenario = Scenario::default_scenario();
    scenario.recorder.rate_hz = 0.0; // the campaigns' setting: summary only
    let scenario = scenario.with_integrator(method);
    if count {
        let main = rollout_tire::TireModelKind::MagicFormula.main_gear_preset();
        let nose = rollout_tire::TireModelKind::NoseCornering.nose_gear_preset();
        let counting = Counting {
            inner: &*nose,
            calls: AtomicU64::new(0),
        };
        let out =
            simulate_with_tires(&scenario, &*main, &counting).expect("the default scenario runs");
        println!(
            "evaluations {} simulated_s {:.6}",
            counting.calls.load(Ordering::Relaxed),
            out.summary.time_s
        );
    } else {
        let out = instructions_measured_run(&scenario);
        println!("simulated_s {:.6}", out.summary.time_s);
    }
}
