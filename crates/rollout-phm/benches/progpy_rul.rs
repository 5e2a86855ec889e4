//! Benchmark against NASA ProgPy 1.9: the one-state tread-wear Monte Carlo RUL problem of
//! `examples/peers/progpy_rul.py`, solved with `rollout-phm`'s seeded Monte Carlo.
//!
//! Problem (one time unit = one landing): worn volume V₀ ~ N(20, 1) cm³, V += 0.35 + N(0, 0.1)
//! cm³ per landing (ProgPy's `normal_process_noise`: x += dt·N(0, σ)), removal at V ≥ 100 cm³;
//! the RUL is the first landing at which the threshold is met (ProgPy's time of event with
//! dt = 1). Renewal theory: mean ≈ 80/0.35 + (0.01 + 0.1225)/(2·0.1225) = 229.1 landings,
//! spread ≈ √(80·0.01/0.35³ + (1/0.35)²) = 5.18 landings.
//!
//! Run: `cargo bench -p rollout-phm --bench progpy_rul`; prints wall time (best of 5 repeats),
//! mean and spread of the RUL for 1,000 and 10,000 samples.

use std::hint::black_box;
use std::time::Instant;

use rollout_phm::{
    ConditionWear, InitialWorn, LandingCondition, LandingMix, LifeModel, MonteCarloConfig,
    WearDistribution,
};

/// cm³ in m³.
const CM3: f64 = 1e-6;
/// Repeats per sample count (best wall time reported).
const REPEATS: usize = 5;

fn main() {
    let condition = LandingCondition::DRY_CALM;
    let life = LifeModel::new(
        100.0 * CM3,
        LandingMix::single(condition),
        vec![ConditionWear {
            condition,
            wear: WearDistribution::Normal {
                mean_m3: 0.35 * CM3,
                std_dev_m3: 0.1 * CM3,
            },
        }],
    )
    .expect("valid benchmark problem");
    let initial = InitialWorn::Normal {
        mean_m3: 20.0 * CM3,
        std_dev_m3: 1.0 * CM3,
    };
    let analytic_mean = 80.0 / 0.35 + (0.01 + 0.1225) / (2.0 * 0.1225);
    let analytic_sd = (80.0 * 0.01 / 0.35_f64.powi(3) + (1.0 / 0.35_f64).powi(2)).sqrt();
    println!(
        "rollout-phm Monte Carlo RUL, ProgPy anchor problem (renewal theory: mean {analytic_mean:.1}, std {analytic_sd:.2} landings)"
    );
    for samples in [1_000, 10_000] {
        let mut best = f64::INFINITY;
        let mut result = None;
        for repeat in 0..REPEATS {
            let config = MonteCarloConfig::new(samples, 2024 + repeat as u64);
            let t0 = Instant::now();
            let rul =
                black_box(life.monte_carlo(black_box(initial), &config)).expect("benchmark run");
            best = best.min(t0.elapsed().as_secs_f64());
            result.get_or_insert(rul);
        }
        let rul = result.expect("at least one repeat");
        let se = rul.std_dev / (samples as f64).sqrt();
        println!(
            "rollout-phm MonteCarlo n={samples}: wall={:.3} ms  RUL mean={:.1} (± {:.2} s.e.) std={:.2} landings  p05={:.1} p95={:.1}",
            best * 1e3,
            rul.mean,
            se,
            rul.std_dev,
            rul.p05,
            rul.p95
        );
    }
}
