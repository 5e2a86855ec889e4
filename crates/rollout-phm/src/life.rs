//! Jet-life prognosis: per-condition wear, expected RUL for a mix, and the seeded Monte Carlo
//! RUL distribution over landing sequences.
//!
//! A tire's worn volume after n landings is V_n = V_0 + Σ ΔV_i, where each landing's condition is
//! drawn from the mix and its wear ΔV_i from that condition's [`WearDistribution`]. The tire is
//! removed at the first landing N with V_N ≥ V_crit; N is the **remaining useful life in
//! landings**.
//!
//! - **Expected RUL** (renewal rate, [`LifeModel::expected_rul_landings`]):
//!   (V_crit − V_worn) / E\[ΔV\], E\[ΔV\] = Σ_c share_c · mean_c. It is the elementary renewal
//!   theorem's leading term; the mean first-passage count exceeds it by the mean overshoot,
//!   ≈ E\[ΔV²\] / (2 E\[ΔV\]²) landings (≈ ½ landing for a nearly constant wear).
//! - **Monte Carlo** ([`LifeModel::monte_carlo`]): first-passage counts N over `samples`
//!   independent landing sequences. Sample `i` draws from its own ChaCha8 stream `i` of the
//!   given seed, so results are identical for equal seeds and independent of evaluation order.

use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

use crate::condition::LandingCondition;
use crate::error::{check_range, PhmError};
use crate::mix::LandingMix;
use crate::stats::{quantile_sorted, stream_rng, MeanStd};

/// Default Monte Carlo landing horizon per sample (a safety stop), landings \[E\].
pub const DEFAULT_MAX_LANDINGS: u64 = 1_000_000;

/// Per-landing worn volume of one condition class.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub enum WearDistribution {
    /// The same wear every landing (one nominal simulation), m³.
    Constant {
        /// Wear per landing, m³ (≥ 0).
        wear_m3: f64,
    },
    /// Normally distributed wear, truncated at 0 when drawn, m³.
    ///
    /// The mean used for the expected RUL is `mean_m3` (the untruncated mean; the truncation
    /// changes it by less than 1e-4·σ when σ < mean/3).
    Normal {
        /// Mean wear per landing, m³ (≥ 0).
        mean_m3: f64,
        /// Standard deviation, m³ (≥ 0).
        std_dev_m3: f64,
    },
    /// Wear of dispersed simulations of the class; each landing draws one at random (bootstrap).
    Samples {
        /// Wear of each dispersed simulation, m³ (each ≥ 0, at least one).
        wear_m3: Vec<f64>,
    },
}

impl WearDistribution {
    /// Mean wear per landing, m³.
    pub fn mean_m3(&self) -> f64 {
        match self {
            Self::Constant { wear_m3 } => *wear_m3,
            Self::Normal { mean_m3, .. } => *mean_m3,
            Self::Samples { wear_m3 } => wear_m3.iter().sum::<f64>() / wear_m3.len() as f64,
        }
    }

    /// Variance of the wear per landing, m⁶ (0 for a constant; the sample variance, divisor n,
    /// for a list of samples).
    pub fn variance_m6(&self) -> f64 {
        match self {
            Self::Constant { .. } => 0.0,
            Self::Normal { std_dev_m3, .. } => std_dev_m3 * std_dev_m3,
            Self::Samples { wear_m3 } => {
                let mean = self.mean_m3();
                wear_m3.iter().map(|w| (w - mean).powi(2)).sum::<f64>() / wear_m3.len() as f64
            }
        }
    }

    /// The landing-to-landing scatter this distribution stands for, as a variance, m⁶: for a
    /// list of samples the **sample** variance (divisor n − 1, [`MeanStd`]; 0 for one sample),
    /// the unbiased estimate of the scatter of the landings the samples were drawn from —
    /// unlike [`variance_m6`](Self::variance_m6), the exact variance of a draw from the list.
    pub fn scatter_variance_m6(&self) -> f64 {
        match self {
            Self::Samples { wear_m3 } => {
                MeanStd::of(wear_m3).map_or(0.0, |s| s.std_dev_or_zero().powi(2))
            }
            other => other.variance_m6(),
        }
    }

    /// Checks finite, non-negative values and a non-empty sample list.
    pub fn validate(&self, condition: LandingCondition) -> Result<(), PhmError> {
        let bad = |field: &'static str, value: f64| PhmError::InvalidWear {
            condition: condition.to_string(),
            field,
            value,
        };
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        match self {
            Self::Constant { wear_m3 } if !ok(*wear_m3) => Err(bad("wear_m3", *wear_m3)),
            Self::Normal { mean_m3, .. } if !ok(*mean_m3) => Err(bad("mean_m3", *mean_m3)),
            Self::Normal { std_dev_m3, .. } if !ok(*std_dev_m3) => {
                Err(bad("std_dev_m3", *std_dev_m3))
            }
            Self::Samples { wear_m3 } if wear_m3.is_empty() => Err(bad("wear_m3", f64::NAN)),
            Self::Samples { wear_m3 } => match wear_m3.iter().find(|v| !ok(**v)) {
                Some(v) => Err(bad("wear_m3", *v)),
                None => Ok(()),
            },
            _ => Ok(()),
        }
    }

    /// Draws one landing's wear.
    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        match self {
            Self::Constant { wear_m3 } => *wear_m3,
            Self::Normal {
                mean_m3,
                std_dev_m3,
            } => {
                let z: f64 = rng.sample(StandardNormal);
                (mean_m3 + std_dev_m3 * z).max(0.0)
            }
            Self::Samples { wear_m3 } => wear_m3[rng.random_range(0..wear_m3.len())],
        }
    }
}

/// The per-landing wear of one condition class.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionWear {
    /// Condition class.
    pub condition: LandingCondition,
    /// Its per-landing wear.
    pub wear: WearDistribution,
}

/// The worn volume the prognosis starts from.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, rename_all = "kebab-case")]
pub enum InitialWorn {
    /// A known worn volume, m³ (≥ 0).
    Known {
        /// Worn volume, m³.
        worn_m3: f64,
    },
    /// An uncertain worn volume, normally distributed (truncated at 0 when drawn), m³.
    Normal {
        /// Mean, m³ (≥ 0).
        mean_m3: f64,
        /// Standard deviation, m³ (≥ 0).
        std_dev_m3: f64,
    },
}

impl InitialWorn {
    fn validate(&self) -> Result<(), PhmError> {
        match *self {
            Self::Known { worn_m3 } => check_range("worn_m3", worn_m3, 0.0, f64::MAX),
            Self::Normal {
                mean_m3,
                std_dev_m3,
            } => {
                check_range("initial_worn.mean_m3", mean_m3, 0.0, f64::MAX)?;
                check_range("initial_worn.std_dev_m3", std_dev_m3, 0.0, f64::MAX)
            }
        }
    }

    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        match *self {
            Self::Known { worn_m3 } => worn_m3,
            Self::Normal {
                mean_m3,
                std_dev_m3,
            } => {
                let z: f64 = rng.sample(StandardNormal);
                (mean_m3 + std_dev_m3 * z).max(0.0)
            }
        }
    }
}

/// Monte Carlo settings.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MonteCarloConfig {
    /// Number of landing sequences, − (≥ 1; e.g. 10,000).
    pub samples: usize,
    /// Seed of the ChaCha8 generator; sample i uses stream i.
    pub seed: u64,
    /// Landing horizon per sample, landings (default [`DEFAULT_MAX_LANDINGS`] \[E\]); a sample
    /// still below the critical volume then is an error.
    pub max_landings: u64,
}

impl MonteCarloConfig {
    /// `samples` sequences with `seed` and the default horizon.
    ///
    /// ```
    /// let c = rollout_phm::MonteCarloConfig::new(10_000, 42);
    /// assert_eq!(c.max_landings, rollout_phm::DEFAULT_MAX_LANDINGS);
    /// ```
    pub fn new(samples: usize, seed: u64) -> Self {
        Self {
            samples,
            seed,
            max_landings: DEFAULT_MAX_LANDINGS,
        }
    }
}

/// Monte Carlo RUL distribution, in landings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RulDistribution {
    /// Landings to removal of each sample, in sample order.
    pub landings: Vec<u64>,
    /// Sample mean, landings.
    pub mean: f64,
    /// Sample standard deviation (divisor n − 1, [`MeanStd`]; 0 for one sample, NaN for
    /// none), landings.
    pub std_dev: f64,
    /// 5 % quantile (linear interpolation between order statistics), landings.
    pub p05: f64,
    /// Median, landings.
    pub p50: f64,
    /// 95 % quantile, landings.
    pub p95: f64,
}

impl RulDistribution {
    /// Summary statistics of a set of landing counts.
    pub fn from_landings(landings: Vec<u64>) -> Self {
        let mut values: Vec<f64> = landings.iter().map(|&n| n as f64).collect();
        let (mean, std_dev) =
            MeanStd::of(&values).map_or((f64::NAN, f64::NAN), |s| (s.mean, s.std_dev_or_zero()));
        values.sort_by(f64::total_cmp);
        Self {
            mean,
            std_dev,
            p05: quantile_sorted(&values, 0.05),
            p50: quantile_sorted(&values, 0.50),
            p95: quantile_sorted(&values, 0.95),
            landings,
        }
    }
}

/// Everything a RUL prognosis needs: the removal volume, the mix and each condition's wear.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LifeModel {
    /// Critical (removal) worn volume V_crit, m³ (> 0; ≈ 2π·R·w_tread·d_groove, docs/model.md §10).
    pub critical_volume_m3: f64,
    /// Landing-condition mix.
    pub mix: LandingMix,
    /// Per-landing wear of each condition class (at least those named by the mix).
    pub wear: Vec<ConditionWear>,
}

/// Condition sampler of a validated model: cumulative shares and their wear.
struct Sampler<'a> {
    cumulative: Vec<(f64, &'a WearDistribution)>,
}

impl Sampler<'_> {
    fn draw(&self, rng: &mut ChaCha8Rng) -> f64 {
        let chosen = match self.cumulative.as_slice() {
            [(_, only)] => Some(only),
            all => {
                let u: f64 = rng.random();
                all.iter()
                    .find(|(c, _)| u < *c)
                    .or(all.last())
                    .map(|(_, d)| d)
            }
        };
        // A validated model always has a positive share, so `chosen` is `Some`.
        chosen.map_or(0.0, |d| d.draw(rng))
    }
}

impl LifeModel {
    /// A validated life model.
    ///
    /// ```
    /// use rollout_phm::{ConditionWear, LandingCondition, LandingMix, LifeModel, WearDistribution};
    /// let wear = vec![ConditionWear {
    ///     condition: LandingCondition::DRY_CALM,
    ///     wear: WearDistribution::Constant { wear_m3: 4e-6 },
    /// }];
    /// let life = LifeModel::new(1.2e-3, LandingMix::single(LandingCondition::DRY_CALM), wear).unwrap();
    /// assert!((life.expected_rul_landings(0.0).unwrap() - 300.0).abs() < 1e-9);
    /// ```
    pub fn new(
        critical_volume_m3: f64,
        mix: LandingMix,
        wear: Vec<ConditionWear>,
    ) -> Result<Self, PhmError> {
        let model = Self {
            critical_volume_m3,
            mix,
            wear,
        };
        model.validate()?;
        Ok(model)
    }

    /// Checks the critical volume, the mix, every wear entry (no duplicates), that every
    /// condition of the mix has a wear entry, and that the expected wear per landing is > 0.
    pub fn validate(&self) -> Result<(), PhmError> {
        if !(self.critical_volume_m3.is_finite() && self.critical_volume_m3 > 0.0) {
            return Err(PhmError::NonPositiveCriticalVolume {
                value: self.critical_volume_m3,
            });
        }
        self.mix.validate()?;
        for (i, w) in self.wear.iter().enumerate() {
            w.wear.validate(w.condition)?;
            if self.wear[..i].iter().any(|o| o.condition == w.condition) {
                return Err(PhmError::DuplicateCondition {
                    condition: w.condition.to_string(),
                    context: "wear table",
                });
            }
        }
        for s in &self.mix.shares {
            if self.wear_of(s.condition).is_none() {
                return Err(PhmError::MissingWear {
                    condition: s.condition.to_string(),
                });
            }
        }
        let expected = self.mean_wear();
        if expected > 0.0 && expected.is_finite() {
            Ok(())
        } else {
            Err(PhmError::NoWear { value: expected })
        }
    }

    /// The wear distribution of a condition, if the table has it.
    pub fn wear_of(&self, condition: LandingCondition) -> Option<&WearDistribution> {
        self.wear
            .iter()
            .find(|w| w.condition == condition)
            .map(|w| &w.wear)
    }

    fn mean_wear(&self) -> f64 {
        self.mix
            .shares
            .iter()
            .map(|s| s.share * self.wear_of(s.condition).map_or(0.0, |w| w.mean_m3()))
            .sum()
    }

    /// Expected wear per landing of the mix, E\[ΔV\] = Σ share · mean, m³.
    pub fn expected_wear_per_landing_m3(&self) -> Result<f64, PhmError> {
        self.validate()?;
        Ok(self.mean_wear())
    }

    /// Variance of the wear per landing of the mix (a mixture), m⁶:
    /// Σ share·(σ_c² + μ_c²) − E\[ΔV\]².
    pub fn wear_variance_per_landing_m6(&self) -> Result<f64, PhmError> {
        let mean = self.expected_wear_per_landing_m3()?;
        let second: f64 = self
            .mix
            .shares
            .iter()
            .filter_map(|s| {
                self.wear_of(s.condition)
                    .map(|w| s.share * (w.variance_m6() + w.mean_m3().powi(2)))
            })
            .sum();
        Ok((second - mean * mean).max(0.0))
    }

    /// Estimated landing-to-landing scatter of the mix's wear (a mixture), m⁶:
    /// Σ share·(s_c² + μ_c²) − E\[ΔV\]² with s_c² each class's
    /// [`scatter_variance_m6`](WearDistribution::scatter_variance_m6) (n − 1).
    pub fn wear_scatter_per_landing_m6(&self) -> Result<f64, PhmError> {
        let mean = self.expected_wear_per_landing_m3()?;
        let second: f64 = self
            .mix
            .shares
            .iter()
            .filter_map(|s| {
                self.wear_of(s.condition)
                    .map(|w| s.share * (w.scatter_variance_m6() + w.mean_m3().powi(2)))
            })
            .sum();
        Ok((second - mean * mean).max(0.0))
    }

    /// Expected RUL for the mix from a worn volume: max(0, V_crit − V_worn) / E\[ΔV\], landings.
    pub fn expected_rul_landings(&self, worn_m3: f64) -> Result<f64, PhmError> {
        self.validate()?;
        check_range("worn_m3", worn_m3, 0.0, f64::MAX)?;
        Ok((self.critical_volume_m3 - worn_m3).max(0.0) / self.mean_wear())
    }

    fn sampler(&self) -> Sampler<'_> {
        let mut total = 0.0;
        let cumulative = self
            .mix
            .shares
            .iter()
            .filter(|s| s.share > 0.0)
            .filter_map(|s| {
                total += s.share;
                self.wear_of(s.condition).map(|w| (total, w))
            })
            .collect();
        Sampler { cumulative }
    }

    /// Monte Carlo RUL distribution: landings to removal over `config.samples` seeded sequences.
    ///
    /// ```
    /// use rollout_phm::{ConditionWear, InitialWorn, LandingCondition, LandingMix, LifeModel,
    ///                   MonteCarloConfig, WearDistribution};
    /// let wear = vec![ConditionWear {
    ///     condition: LandingCondition::DRY_CALM,
    ///     wear: WearDistribution::Normal { mean_m3: 4e-6, std_dev_m3: 1e-6 },
    /// }];
    /// let life = LifeModel::new(1.2e-3, LandingMix::single(LandingCondition::DRY_CALM), wear).unwrap();
    /// let rul = life.monte_carlo(InitialWorn::Known { worn_m3: 0.0 }, &MonteCarloConfig::new(1000, 7)).unwrap();
    /// assert!(rul.p05 < rul.mean && rul.mean < rul.p95);
    /// assert!((rul.mean - 300.5).abs() < 1.0); // V/μ + (σ² + μ²)/(2μ²), renewal theory
    /// ```
    pub fn monte_carlo(
        &self,
        initial: InitialWorn,
        config: &MonteCarloConfig,
    ) -> Result<RulDistribution, PhmError> {
        self.validate()?;
        initial.validate()?;
        if config.samples == 0 {
            return Err(PhmError::OutOfRange {
                name: "samples",
                value: 0.0,
                min: 1.0,
                max: usize::MAX as f64,
            });
        }
        let sampler = self.sampler();
        let critical = self.critical_volume_m3;
        let landings = (0..config.samples)
            .map(|sample| {
                let mut rng = stream_rng(config.seed, sample as u64);
                let mut worn = initial.draw(&mut rng);
                let mut n = 0_u64;
                while worn < critical {
                    if n >= config.max_landings {
                        return Err(PhmError::HorizonExceeded {
                            sample,
                            max_landings: config.max_landings,
                        });
                    }
                    worn += sampler.draw(&mut rng);
                    n += 1;
                }
                Ok(n)
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(RulDistribution::from_landings(landings))
    }
}
