//! Landing-condition mixes: the share of each condition class over a jet life.

use serde::{Deserialize, Serialize};

use crate::condition::LandingCondition;
use crate::error::PhmError;

/// Allowed deviation of the sum of a mix's shares from 1.
pub const SHARE_SUM_TOLERANCE: f64 = 1e-9;

/// The share of one condition class in a mix.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConditionShare {
    /// Condition class (serialised by name, e.g. `"dry-calm"`).
    pub condition: LandingCondition,
    /// Fraction of the landings flown in this condition, − (≥ 0; all shares sum to 1).
    pub share: f64,
}

/// A mix of landing conditions: which fraction of a jet's landings falls in each class.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandingMix {
    /// One entry per condition class; shares ≥ 0 summing to 1 within [`SHARE_SUM_TOLERANCE`].
    pub shares: Vec<ConditionShare>,
}

fn share(condition: LandingCondition, share: f64) -> ConditionShare {
    ConditionShare { condition, share }
}

impl LandingMix {
    /// A validated mix.
    ///
    /// ```
    /// use rollout_phm::{ConditionShare, LandingCondition, LandingMix, PhmError};
    /// let half = |condition| ConditionShare { condition, share: 0.5 };
    /// assert!(LandingMix::new(vec![half(LandingCondition::DRY_CALM), half(LandingCondition::WET_CALM)]).is_ok());
    /// let bad = LandingMix::new(vec![half(LandingCondition::DRY_CALM)]);
    /// assert!(matches!(bad, Err(PhmError::SharesDoNotSumToOne { .. })));
    /// ```
    pub fn new(shares: Vec<ConditionShare>) -> Result<Self, PhmError> {
        let mix = Self { shares };
        mix.validate()?;
        Ok(mix)
    }

    /// docs/campaigns.md C7 default mix \[E\] (the thesis's own percentages are not available):
    /// dry-calm 55 %, dry-bump 20 %, dry-constant 10 %, wet-calm 8 %, wet-bump 4 %,
    /// wet-constant 2 %, dry-constant-steering-failure 1 %.
    ///
    /// ```
    /// let mix = rollout_phm::LandingMix::c7_default();
    /// assert!(mix.validate().is_ok());
    /// assert_eq!(mix.share_of(rollout_phm::LandingCondition::DRY_CALM), 0.55);
    /// ```
    pub fn c7_default() -> Self {
        Self {
            shares: vec![
                share(LandingCondition::DRY_CALM, 0.55),
                share(LandingCondition::DRY_BUMP, 0.20),
                share(LandingCondition::DRY_CONSTANT, 0.10),
                share(LandingCondition::WET_CALM, 0.08),
                share(LandingCondition::WET_BUMP, 0.04),
                share(LandingCondition::WET_CONSTANT, 0.02),
                share(LandingCondition::DRY_CONSTANT_STEERING_FAILURE, 0.01),
            ],
        }
    }

    /// A dry-climate operator \[E\]: 95 % dry landings, gust split as in C7 (dry-calm 62 %,
    /// dry-bump 22 %, dry-constant 11 %, wet-calm 3 %, wet-bump 1 %, wet-constant 0.5 %,
    /// dry-constant-steering-failure 0.5 %).
    pub fn dry_climate() -> Self {
        Self {
            shares: vec![
                share(LandingCondition::DRY_CALM, 0.62),
                share(LandingCondition::DRY_BUMP, 0.22),
                share(LandingCondition::DRY_CONSTANT, 0.11),
                share(LandingCondition::WET_CALM, 0.03),
                share(LandingCondition::WET_BUMP, 0.01),
                share(LandingCondition::WET_CONSTANT, 0.005),
                share(LandingCondition::DRY_CONSTANT_STEERING_FAILURE, 0.005),
            ],
        }
    }

    /// A wet-climate operator \[E\]: 53 % wet landings (dry-calm 30 %, dry-bump 11 %,
    /// dry-constant 5 %, wet-calm 33 %, wet-bump 13 %, wet-constant 7 %,
    /// dry-constant-steering-failure 1 %).
    pub fn wet_climate() -> Self {
        Self {
            shares: vec![
                share(LandingCondition::DRY_CALM, 0.30),
                share(LandingCondition::DRY_BUMP, 0.11),
                share(LandingCondition::DRY_CONSTANT, 0.05),
                share(LandingCondition::WET_CALM, 0.33),
                share(LandingCondition::WET_BUMP, 0.13),
                share(LandingCondition::WET_CONSTANT, 0.07),
                share(LandingCondition::DRY_CONSTANT_STEERING_FAILURE, 0.01),
            ],
        }
    }

    /// A mix of one condition only.
    pub fn single(condition: LandingCondition) -> Self {
        Self {
            shares: vec![share(condition, 1.0)],
        }
    }

    /// Checks: not empty, no duplicate condition, every share finite and ≥ 0, sum 1 within
    /// [`SHARE_SUM_TOLERANCE`].
    pub fn validate(&self) -> Result<(), PhmError> {
        if self.shares.is_empty() {
            return Err(PhmError::EmptyMix);
        }
        for (i, s) in self.shares.iter().enumerate() {
            if !(s.share.is_finite() && s.share >= 0.0) {
                return Err(PhmError::NegativeShare {
                    condition: s.condition.to_string(),
                    share: s.share,
                });
            }
            if self.shares[..i].iter().any(|o| o.condition == s.condition) {
                return Err(PhmError::DuplicateCondition {
                    condition: s.condition.to_string(),
                    context: "mix",
                });
            }
        }
        let sum: f64 = self.shares.iter().map(|s| s.share).sum();
        if (sum - 1.0).abs() > SHARE_SUM_TOLERANCE {
            return Err(PhmError::SharesDoNotSumToOne {
                sum,
                tolerance: SHARE_SUM_TOLERANCE,
            });
        }
        Ok(())
    }

    /// The share of a condition (0 if the mix does not name it).
    pub fn share_of(&self, condition: LandingCondition) -> f64 {
        self.shares
            .iter()
            .find(|s| s.condition == condition)
            .map_or(0.0, |s| s.share)
    }
}
