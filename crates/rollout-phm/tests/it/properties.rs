//! Property tests: monotonicity of the RUL in worn volume and mix severity, seed determinism.

use proptest::prelude::*;
use rollout_phm::{
    ConditionShare, ConditionWear, InitialWorn, LandingCondition, LandingMix, LifeModel,
    MonteCarloConfig, WearDistribution,
};

const CONDITIONS: [LandingCondition; 7] = [
    LandingCondition::DRY_CALM,
    LandingCondition::DRY_BUMP,
    LandingCondition::DRY_CONSTANT,
    LandingCondition::WET_CALM,
    LandingCondition::WET_BUMP,
    LandingCondition::WET_CONSTANT,
    LandingCondition::DRY_CONSTANT_STEERING_FAILURE,
];

/// A random life model: 7 classes with mean wear 0.5–10 cm³ and CoV ≤ 0.3, random shares.
fn life_model() -> impl Strategy<Value = LifeModel> {
    (
        prop::array::uniform7(0.5f64..10.0),
        prop::array::uniform7(0.0f64..0.3),
        prop::array::uniform7(0.01f64..1.0),
        200.0f64..2000.0,
    )
        .prop_map(|(means, covs, weights, critical_cm3)| {
            let total: f64 = weights.iter().sum();
            let mut shares: Vec<ConditionShare> = CONDITIONS
                .iter()
                .zip(weights)
                .map(|(&condition, w)| ConditionShare {
                    condition,
                    share: w / total,
                })
                .collect();
            // Put the rounding remainder on the first share so the sum is 1 to ~1e-16.
            let rest: f64 = shares[1..].iter().map(|s| s.share).sum();
            shares[0].share = 1.0 - rest;
            let wear = CONDITIONS
                .iter()
                .enumerate()
                .map(|(i, &condition)| ConditionWear {
                    condition,
                    wear: WearDistribution::Normal {
                        mean_m3: means[i] * 1e-6,
                        std_dev_m3: covs[i] * means[i] * 1e-6,
                    },
                })
                .collect();
            LifeModel::new(critical_cm3 * 1e-6, LandingMix { shares }, wear).unwrap()
        })
}

fn mean_of(life: &LifeModel, c: LandingCondition) -> f64 {
    life.wear_of(c).unwrap().mean_m3()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn rul_never_increases_as_worn_volume_grows(life in life_model(), a in 0.0f64..1.0, b in 0.0f64..1.0, seed in any::<u64>()) {
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let (w_lo, w_hi) = (lo * life.critical_volume_m3, hi * life.critical_volume_m3);
        prop_assert!(life.expected_rul_landings(w_hi).unwrap() <= life.expected_rul_landings(w_lo).unwrap());
        // Monte Carlo with equal seeds uses the same wear sequence per sample: a tire that starts
        // more worn is removed no later, sample by sample.
        let cfg = MonteCarloConfig::new(50, seed);
        let n_lo = life.monte_carlo(InitialWorn::Known { worn_m3: w_lo }, &cfg).unwrap();
        let n_hi = life.monte_carlo(InitialWorn::Known { worn_m3: w_hi }, &cfg).unwrap();
        for (h, l) in n_hi.landings.iter().zip(&n_lo.landings) {
            prop_assert!(h <= l);
        }
        prop_assert!(n_hi.mean <= n_lo.mean);
    }

    #[test]
    fn a_more_severe_mix_never_gives_a_longer_expected_rul(life in life_model(), i in 0usize..7, j in 0usize..7, frac in 0.0f64..=1.0, worn in 0.0f64..0.9) {
        // Move a fraction of the share of the milder of two classes to the more severe one.
        let (ci, cj) = (CONDITIONS[i], CONDITIONS[j]);
        let (mild, severe) = if mean_of(&life, ci) <= mean_of(&life, cj) { (i, j) } else { (j, i) };
        let mut harsher = life.clone();
        let moved = frac * harsher.mix.shares[mild].share;
        harsher.mix.shares[mild].share -= moved;
        harsher.mix.shares[severe].share += moved;
        prop_assume!(harsher.mix.validate().is_ok());
        let w = worn * life.critical_volume_m3;
        let before = life.expected_rul_landings(w).unwrap();
        let after = harsher.expected_rul_landings(w).unwrap();
        prop_assert!(after <= before * (1.0 + 1e-12), "{after} > {before}");
    }

    #[test]
    fn identical_seeds_give_identical_results(life in life_model(), seed in any::<u64>(), sd in 0.0f64..5.0) {
        let init = InitialWorn::Normal { mean_m3: 10e-6, std_dev_m3: sd * 1e-6 };
        let cfg = MonteCarloConfig::new(40, seed);
        let a = life.monte_carlo(init, &cfg).unwrap();
        let b = life.monte_carlo(init, &cfg).unwrap();
        prop_assert_eq!(&a.landings, &b.landings);
        prop_assert_eq!(a.mean.to_bits(), b.mean.to_bits());
        prop_assert_eq!(a.p95.to_bits(), b.p95.to_bits());
    }
}
