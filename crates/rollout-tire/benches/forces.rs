//! Benchmark: nanoseconds per `forces` call of each built-in model, pure and combined slip.
//!
//! Run with `cargo bench -p rollout-tire`. Each case cycles through a table of 1,024 contact
//! states (so neither the branch predictor nor the optimiser sees one constant input), calls
//! the model through `&dyn TireModel` as a simulator holding `Box<dyn TireModel>` would, and
//! reports the best of several timed batches.

use rollout_tire::{ContactInput, Dugoff, MagicFormula, NoseCornering, Surface, TireModel};
use std::hint::black_box;
use std::time::Instant;

/// Contact states per table.
const TABLE_LEN: usize = 1_024;
/// Calls per timed batch.
const CALLS_PER_BATCH: usize = 200_000;
/// Timed batches per case; the fastest is reported (the least disturbed by the OS).
const BATCHES: usize = 50;

/// A table of contact states: loads 5–25 kN, λ in (0, 0.3] (or 0), α in (0°, 8°] (or 0), on
/// `surface`, or alternating dry and wet if `None`.
fn table(longitudinal: bool, lateral: bool, surface: Option<Surface>) -> Vec<ContactInput> {
    (0..TABLE_LEN)
        .map(|i| {
            let f = (i as f64 + 0.5) / TABLE_LEN as f64;
            ContactInput {
                load_n: 5_000.0 + 20_000.0 * f,
                slip_ratio: if longitudinal { 0.3 * f } else { 0.0 },
                slip_angle_rad: if lateral {
                    (8.0 * (1.0 - f)).to_radians()
                } else {
                    0.0
                },
                speed_m_s: 40.0,
                surface: surface.unwrap_or(if i % 2 == 0 {
                    Surface::dry()
                } else {
                    Surface::wet()
                }),
            }
        })
        .collect()
}

/// Best-of-batches time per call, ns.
fn time(model: &dyn TireModel, inputs: &[ContactInput]) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..BATCHES {
        let start = Instant::now();
        let mut sum = 0.0;
        for k in 0..CALLS_PER_BATCH {
            let f = black_box(model).forces(black_box(&inputs[k % TABLE_LEN]));
            sum += f.fx_n + f.fy_n;
        }
        black_box(sum);
        best = best.min(start.elapsed().as_secs_f64() * 1e9 / CALLS_PER_BATCH as f64);
    }
    best
}

fn main() {
    let mf = MagicFormula::thesis_main_gear();
    let nose = NoseCornering::thesis_nose_gear();
    let dugoff = Dugoff::thesis_main_gear();
    let pure_x = table(true, false, None);
    let pure_y = table(false, true, None);
    let combined = table(true, true, None);
    let combined_dry = table(true, true, Some(Surface::dry()));
    let combined_wet = table(true, true, Some(Surface::wet()));
    println!("rollout-tire forces(): ns per call (best of {BATCHES} x {CALLS_PER_BATCH} calls)");
    println!("(pure λ, pure α and combined: dry and wet contact states alternating)");
    println!(
        "{:<16} {:>10} {:>10} {:>10} {:>13} {:>13}",
        "model", "pure λ", "pure α", "combined", "combined dry", "combined wet"
    );
    let models: [&dyn TireModel; 3] = [&mf, &nose, &dugoff];
    for m in models {
        println!(
            "{:<16} {:>10.1} {:>10.1} {:>10.1} {:>13.1} {:>13.1}",
            m.name(),
            time(m, &pure_x),
            time(m, &pure_y),
            time(m, &combined),
            time(m, &combined_dry),
            time(m, &combined_wet)
        );
    }
}
