//! Benchmark against NASA ProgPy 1.9: the one-state tread-wear Monte Carlo RUL problem of
//! `examples/peers/progpy_rul.py`, solved with `rollout-phm`'s seeded Monte Carlo.
//!
//! Problem (one time unit = one landing): worn volume V₀ ~ N(20, 1) cm³, V += 0.35 + N(0, 0.1)
//! cm³ per landing (ProgPy's `normal_process_noise`: x += dt·N(0, σ)), removal at V ≥ 100 cm³;
//! the RUL is the first landing at which the threshold is met (ProgPy's time of event with
//! dt = 1). Renewal theory: mean ≈ 80/0.35 + (0.01 + 0.1225)/(2·0.1225) = 229.1 landings,
//! spread ≈ √(80·0.01/0.35³ + (1/0.35)²) = 5.18 landings.
//!
//! Run: `cargo bench -p rollout-phm --bench progpy_rul`; prints the mean and spread of the RUL
//! for 1,000 and 10,000 samples, then divan times both (fastest, median, mean of 10 runs).

use divan::{black_box, Bencher};
use rollout_phm::{
    ConditionWear, InitialWorn, LandingCondition, LandingMix, LifeModel, MonteCarloConfig,
    WearDistribution,
};

/// cm³ in m³.
const CM3: f64 = 1e-6;
/// Sample counts of the comparison (ProgPy is run at the same counts).
const SAMPLES: [usize; 2] = [1_000, 10_000];
/// Seed of the Monte Carlo.
const SEED: u64 = 2024;

/// The anchor problem: the life model and the initial worn volume.
fn problem() -> (LifeModel, InitialWorn) {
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
    (life, initial)
}

fn main() {
    let (life, initial) = problem();
    let analytic_mean = 80.0 / 0.35 + (0.01 + 0.1225) / (2.0 * 0.1225);
    let analytic_sd = (80.0 * 0.01 / 0.35_f64.powi(3) + (1.0 / 0.35_f64).powi(2)).sqrt();
    println!(
        "rollout-phm Monte Carlo RUL, ProgPy anchor problem (renewal theory: mean {analytic_mean:.1}, std {analytic_sd:.2} landings)"
    );
    for samples in SAMPLES {
        let rul = life
            .monte_carlo(initial, &MonteCarloConfig::new(samples, SEED))
            .expect("benchmark run");
        let se = rul.std_dev / (samples as f64).sqrt();
        println!(
            "rollout-phm MonteCarlo n={samples}: RUL mean={:.1} (± {:.2} s.e.) std={:.2} landings  p05={:.1} p95={:.1}",
            rul.mean, se, rul.std_dev, rul.p05, rul.p95
        );
    }
    divan::main();
}

#[divan::bench(args = SAMPLES, sample_count = 10, sample_size = 1)]
fn monte_carlo(bencher: Bencher, samples: usize) {
    let (life, initial) = problem();
    let config = MonteCarloConfig::new(samples, SEED);
    bencher.bench_local(|| {
        life.monte_carlo(black_box(initial), &config)
            .expect("benchmark run")
    });
}
