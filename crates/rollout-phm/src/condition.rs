//! Landing-condition classes (runway × gust × steering failure) and their names.
//!
//! A condition is written `<runway>-<gust>[-steering-failure]`, e.g. `dry-calm`, `wet-bump`,
//! `dry-constant-steering-failure` (docs/campaigns.md C7). The composition that simulates a jet life
//! maps each field to a scenario: the runway to the surface, the gust class to the gust profile
//! and the failure flag to a steering-failure schedule.

use std::fmt;
use std::str::FromStr;

use serde::{Deserialize, Serialize};

use crate::error::PhmError;
use crate::record::RunwayCondition;

/// Lateral gust class of a landing (docs/model.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum GustClass {
    /// No gust.
    Calm,
    /// A "1 − cos" bump gust.
    Bump,
    /// A constant crosswind gust.
    Constant,
}

impl GustClass {
    /// Lower-case name used in condition names.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Calm => "calm",
            Self::Bump => "bump",
            Self::Constant => "constant",
        }
    }
}

/// One landing-condition class. Serialised as its name (`"dry-calm"`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub struct LandingCondition {
    /// Runway surface condition.
    pub runway: RunwayCondition,
    /// Gust class.
    pub gust: GustClass,
    /// Whether the nose-wheel steering fails during the roll-out.
    pub steering_failure: bool,
}

/// Suffix of the names of conditions with a steering failure.
const FAILURE_SUFFIX: &str = "-steering-failure";

impl LandingCondition {
    /// Dry runway, no gust.
    pub const DRY_CALM: Self = Self::new(RunwayCondition::Dry, GustClass::Calm, false);
    /// Dry runway, bump gust.
    pub const DRY_BUMP: Self = Self::new(RunwayCondition::Dry, GustClass::Bump, false);
    /// Dry runway, constant gust.
    pub const DRY_CONSTANT: Self = Self::new(RunwayCondition::Dry, GustClass::Constant, false);
    /// Wet runway, no gust.
    pub const WET_CALM: Self = Self::new(RunwayCondition::Wet, GustClass::Calm, false);
    /// Wet runway, bump gust.
    pub const WET_BUMP: Self = Self::new(RunwayCondition::Wet, GustClass::Bump, false);
    /// Wet runway, constant gust.
    pub const WET_CONSTANT: Self = Self::new(RunwayCondition::Wet, GustClass::Constant, false);
    /// Dry runway, constant gust, nose-wheel steering failure.
    pub const DRY_CONSTANT_STEERING_FAILURE: Self =
        Self::new(RunwayCondition::Dry, GustClass::Constant, true);

    /// A condition from its parts.
    ///
    /// ```
    /// use rollout_phm::{GustClass, LandingCondition, RunwayCondition};
    /// let c = LandingCondition::new(RunwayCondition::Wet, GustClass::Bump, false);
    /// assert_eq!(c.to_string(), "wet-bump");
    /// assert_eq!("wet-bump".parse::<LandingCondition>().unwrap(), c);
    /// ```
    pub const fn new(runway: RunwayCondition, gust: GustClass, steering_failure: bool) -> Self {
        Self {
            runway,
            gust,
            steering_failure,
        }
    }
}

impl fmt::Display for LandingCondition {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}-{}", self.runway.as_str(), self.gust.as_str())?;
        if self.steering_failure {
            f.write_str(FAILURE_SUFFIX)?;
        }
        Ok(())
    }
}

impl FromStr for LandingCondition {
    type Err = PhmError;

    fn from_str(name: &str) -> Result<Self, Self::Err> {
        let unknown = || PhmError::UnknownCondition {
            name: name.to_owned(),
        };
        let (base, steering_failure) = match name.strip_suffix(FAILURE_SUFFIX) {
            Some(base) => (base, true),
            None => (name, false),
        };
        let (runway, gust) = base.split_once('-').ok_or_else(unknown)?;
        let runway = match runway {
            "dry" => RunwayCondition::Dry,
            "wet" => RunwayCondition::Wet,
            _ => return Err(unknown()),
        };
        let gust = match gust {
            "calm" => GustClass::Calm,
            "bump" => GustClass::Bump,
            "constant" => GustClass::Constant,
            _ => return Err(unknown()),
        };
        Ok(Self::new(runway, gust, steering_failure))
    }
}

impl TryFrom<String> for LandingCondition {
    type Error = PhmError;

    fn try_from(name: String) -> Result<Self, Self::Error> {
        name.parse()
    }
}

impl From<LandingCondition> for String {
    fn from(c: LandingCondition) -> Self {
        c.to_string()
    }
}
