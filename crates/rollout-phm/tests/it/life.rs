//! Expected RUL and Monte Carlo RUL against the analytic constant-wear result, renewal theory
//! and the central limit theorem.

use approx::assert_relative_eq;
use rollout_phm::{
    ConditionWear, InitialWorn, LandingCondition, LandingMix, LifeModel, MonteCarloConfig,
    WearDistribution,
};

fn single(wear: WearDistribution, critical_m3: f64) -> LifeModel {
    let condition = LandingCondition::DRY_CALM;
    LifeModel::new(
        critical_m3,
        LandingMix::single(condition),
        vec![ConditionWear { condition, wear }],
    )
    .unwrap()
}

/// C7 mix with a distinct normal wear per class (synthetic values, m³).
fn c7_normal_table() -> Vec<ConditionWear> {
    let w = |condition, mean: f64, sd: f64| ConditionWear {
        condition,
        wear: WearDistribution::Normal {
            mean_m3: mean * 1e-6,
            std_dev_m3: sd * 1e-6,
        },
    };
    vec![
        w(LandingCondition::DRY_CALM, 3.5, 0.5),
        w(LandingCondition::DRY_BUMP, 4.0, 0.6),
        w(LandingCondition::DRY_CONSTANT, 4.5, 0.7),
        w(LandingCondition::WET_CALM, 2.5, 0.4),
        w(LandingCondition::WET_BUMP, 2.8, 0.4),
        w(LandingCondition::WET_CONSTANT, 3.0, 0.5),
        w(LandingCondition::DRY_CONSTANT_STEERING_FAILURE, 8.0, 2.0),
    ]
}

#[test]
fn constant_wear_expected_rul_is_remaining_volume_over_wear() {
    let (critical, worn, dv) = (1.25e-3, 0.3e-3, 3.7e-6);
    let life = single(WearDistribution::Constant { wear_m3: dv }, critical);
    // (1.25e-3 − 0.3e-3)/3.7e-6 = 256.756… landings.
    assert_relative_eq!(
        life.expected_rul_landings(worn).unwrap(),
        (critical - worn) / dv,
        max_relative = 1e-15
    );
    assert_relative_eq!(life.expected_rul_landings(critical + 1e-4).unwrap(), 0.0);
    // Monte Carlo of a constant wear: every sequence is removed at landing ⌈256.76⌉ = 257.
    let mc = life
        .monte_carlo(
            InitialWorn::Known { worn_m3: worn },
            &MonteCarloConfig::new(100, 1),
        )
        .unwrap();
    assert!(
        mc.landings.iter().all(|&n| n == 257),
        "{:?}",
        &mc.landings[..5]
    );
    // Already at the critical volume: zero landings left.
    let done = life
        .monte_carlo(
            InitialWorn::Known { worn_m3: critical },
            &MonteCarloConfig::new(10, 1),
        )
        .unwrap();
    assert!(done.landings.iter().all(|&n| n == 0));
}

#[test]
fn expected_rul_of_a_mix_uses_the_share_weighted_mean_wear() {
    let life = LifeModel::new(1.2e-3, LandingMix::c7_default(), c7_normal_table()).unwrap();
    // Hand calculation, cm³: 0.55·3.5 + 0.20·4.0 + 0.10·4.5 + 0.08·2.5 + 0.04·2.8 + 0.02·3.0
    //   + 0.01·8.0 = 1.925 + 0.8 + 0.45 + 0.2 + 0.112 + 0.06 + 0.08 = 3.627 cm³/landing.
    assert_relative_eq!(
        life.expected_wear_per_landing_m3().unwrap(),
        3.627e-6,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        life.expected_rul_landings(0.2e-3).unwrap(),
        1.0e-3 / 3.627e-6,
        max_relative = 1e-12
    );
}

/// Renewal theory for i.i.d. increments X > 0 (mean μ, second moment m₂ = σ² + μ²) and
/// threshold V. N = min{n : S_n ≥ V} is a stopping time, so Wald's identity gives
/// E[S_N] = μ·E[N]. S_N = V + R_V, where the overshoot R_V converges in distribution to the
/// equilibrium (residual-life) law, whose mean is m₂/(2μ) for a non-lattice X. Hence
///     E[N] = (V + E[R_V])/μ ≈ V/μ + m₂/(2μ²) = V/μ + (σ² + μ²)/(2μ²).
/// The renewal central limit theorem gives N ≈ Normal(V/μ, V·σ²/μ³), so σ_N ≈ sqrt(V·σ²/μ³).
fn renewal_mean(v: f64, mu: f64, m2: f64) -> f64 {
    v / mu + m2 / (2.0 * mu * mu)
}
fn clt_std(v: f64, mu: f64, var: f64) -> f64 {
    (v * var / mu.powi(3)).sqrt()
}

fn check_renewal(life: &LifeModel, mu: f64, m2: f64, seed: u64) {
    let samples = 10_000;
    let v = life.critical_volume_m3;
    let mc = life
        .monte_carlo(
            InitialWorn::Known { worn_m3: 0.0 },
            &MonteCarloConfig::new(samples, seed),
        )
        .unwrap();
    let expected = renewal_mean(v, mu, m2);
    let sigma_n = clt_std(v, mu, m2 - mu * mu);
    // Within 1 %, and sharper: within 4 standard errors (σ_N/√n ≈ 0.05
    // landings), which the overshoot term (≈ 0.55 landings) must be included to pass.
    assert!(
        (mc.mean - expected).abs() < 0.01 * expected,
        "mean {} vs {expected}",
        mc.mean
    );
    let se = sigma_n / (samples as f64).sqrt();
    assert!(
        (mc.mean - expected).abs() < 4.0 * se,
        "mean {} vs {expected} ± {se}",
        mc.mean
    );
    assert!(
        (mc.mean - v / mu).abs() > 4.0 * se,
        "the overshoot must be visible"
    );
    // Spread: sampling error of a std ≈ 1/√(2n) = 0.7 %; CLT approximation error O(1/N).
    assert_relative_eq!(mc.std_dev, sigma_n, max_relative = 0.03);
}

#[test]
fn iid_normal_wear_matches_renewal_mean_and_clt_spread() {
    // μ = 4 cm³, σ = 1.2 cm³, V = 1200 cm³: E[N] = 300 + (1.44 + 16)/32 = 300.545, σ_N = √27.
    let (mu, sd) = (4e-6, 1.2e-6);
    let life = single(
        WearDistribution::Normal {
            mean_m3: mu,
            std_dev_m3: sd,
        },
        1.2e-3,
    );
    check_renewal(&life, mu, sd * sd + mu * mu, 2024);
}

#[test]
fn c7_mix_of_normal_wears_matches_renewal_theory_of_the_mixture() {
    // Increments are i.i.d. draws from the mixture: μ = Σ p·μ_c, m₂ = Σ p·(σ_c² + μ_c²).
    let table = c7_normal_table();
    let mix = LandingMix::c7_default();
    let (mut mu, mut m2) = (0.0, 0.0);
    for w in &table {
        if let WearDistribution::Normal {
            mean_m3,
            std_dev_m3,
        } = w.wear
        {
            let p = mix.share_of(w.condition);
            mu += p * mean_m3;
            m2 += p * (std_dev_m3 * std_dev_m3 + mean_m3 * mean_m3);
        }
    }
    let life = LifeModel::new(1.2e-3, mix, table).unwrap();
    check_renewal(&life, mu, m2, 99);
}

#[test]
fn uncertain_initial_wear_adds_its_variance() {
    // ProgPy anchor problem (cm³ as 1e-6 m³): V0 ~ N(20, 1), ΔV ~ N(0.35, 0.1), removal at 100.
    // E[N] ≈ 80/0.35 + (0.01 + 0.1225)/(2·0.1225) = 229.11;
    // Var N ≈ 80·0.01/0.35³ + (1/0.35)² = 18.66 + 8.16 → σ_N ≈ 5.18.
    let life = single(
        WearDistribution::Normal {
            mean_m3: 0.35e-6,
            std_dev_m3: 0.1e-6,
        },
        100e-6,
    );
    let init = InitialWorn::Normal {
        mean_m3: 20e-6,
        std_dev_m3: 1e-6,
    };
    let mc = life
        .monte_carlo(init, &MonteCarloConfig::new(10_000, 5))
        .unwrap();
    let mean = 80.0 / 0.35 + (0.01 + 0.1225) / (2.0 * 0.1225);
    let sd = (80.0 * 0.01 / 0.35_f64.powi(3) + (1.0 / 0.35_f64).powi(2)).sqrt();
    assert!(
        (mc.mean - mean).abs() < 4.0 * sd / 100.0,
        "{} vs {mean}",
        mc.mean
    );
    assert_relative_eq!(mc.std_dev, sd, max_relative = 0.03);
    // Quantiles of the (near-normal) distribution: mean ∓ 1.645 σ.
    assert!((mc.p05 - (mean - 1.645 * sd)).abs() < 1.0, "p05 {}", mc.p05);
    assert!((mc.p95 - (mean + 1.645 * sd)).abs() < 1.0, "p95 {}", mc.p95);
}

#[test]
fn bootstrap_samples_reproduce_their_mean_wear() {
    // Three dispersed simulations, 3, 4 and 5 cm³: mean 4, m₂ = (9 + 16 + 25)/3 = 50/3 cm⁶.
    let samples = vec![3e-6, 4e-6, 5e-6];
    let life = single(WearDistribution::Samples { wear_m3: samples }, 1.2e-3);
    assert_relative_eq!(
        life.expected_rul_landings(0.0).unwrap(),
        300.0,
        max_relative = 1e-12
    );
    // Lattice increments (span 1 cm³): the mean overshoot differs from the non-lattice value,
    // so only the 1 % acceptance bound of renewal theory is checked here.
    let mc = life
        .monte_carlo(
            InitialWorn::Known { worn_m3: 0.0 },
            &MonteCarloConfig::new(4000, 3),
        )
        .unwrap();
    let expected = renewal_mean(1.2e-3, 4e-6, 50.0 / 3.0 * 1e-12);
    assert!(
        (mc.mean - expected).abs() < 0.01 * expected,
        "{} vs {expected}",
        mc.mean
    );
}
