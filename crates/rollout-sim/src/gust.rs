//! Lateral gusts (docs/model.md §4): the classical 1−cos discrete gust as a function of the
//! distance penetrated since onset, s(t) = ∫_{t_g}^{t} V dt (V the ground speed).
//!
//! - bump: v_w = (U/2)·(1 − cos(2π·s/L)) for 0 < s < L, zero otherwise;
//! - constant: the same rise for 0 < s < L/2, then v_w = U for s ≥ L/2.
//!
//! U = U_de = 15.24 m/s (50 ft/s) \[T\], L = 25·c̄ = 53.5 m \[T\]\[D\] (the thesis text is garbled
//! around the length, so it is a parameter). A gust "from the left" blows toward +y
//! (positive, docs/model.md §1): the aircraft weathercocks left (negative yaw) and drifts right.

use crate::error::ScenarioError;
use serde::{Deserialize, Serialize};

/// Derived gust velocity U_de = 50 ft/s, m/s \[T\].
pub const DERIVED_GUST_VELOCITY_M_S: f64 = 15.24;
/// Gust onset time t_g, s \[T\].
pub const GUST_ONSET_S: f64 = 3.0;
/// Gust length 25·c̄ with c̄ = 2.14 m, m \[T\]\[D\].
pub const GUST_LENGTH_M: f64 = 25.0 * 2.14;

/// Which side the gust comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum GustSide {
    /// Wind from the left, blowing toward +y (positive gust, docs/model.md §1).
    FromLeft,
    /// Wind from the right, blowing toward −y.
    FromRight,
}

impl GustSide {
    /// The side as data files spell it (kebab case, as every enum in the CSV files):
    /// `from-left`, `from-right`. The scenario (RON) keeps the variant names.
    pub fn name(self) -> &'static str {
        match self {
            Self::FromLeft => "from-left",
            Self::FromRight => "from-right",
        }
    }

    /// The side named `name` ([`name`](Self::name)), if it is one.
    pub fn from_name(name: &str) -> Option<Self> {
        [Self::FromLeft, Self::FromRight]
            .into_iter()
            .find(|s| s.name() == name)
    }

    /// +1 for [`FromLeft`](Self::FromLeft), −1 for [`FromRight`](Self::FromRight).
    pub fn sign(self) -> f64 {
        match self {
            Self::FromLeft => 1.0,
            Self::FromRight => -1.0,
        }
    }
}

/// Parameters of a discrete gust.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GustParams {
    /// Peak (bump) or plateau (constant) lateral wind U, m/s. Default 15.24 \[T\]. Allowed 0–40.
    pub amplitude_m_s: f64,
    /// Onset time t_g, s. Default 3.0 \[T\]. Allowed 0–200.
    pub onset_s: f64,
    /// Gust length L (full 1−cos wavelength), m. Default 53.5 = 25·c̄ \[T\]\[D\]. Allowed 1–1000.
    pub length_m: f64,
    /// Side the wind comes from. Default `FromLeft` (positive gust).
    pub from: GustSide,
}

impl Default for GustParams {
    fn default() -> Self {
        Self {
            amplitude_m_s: DERIVED_GUST_VELOCITY_M_S,
            onset_s: GUST_ONSET_S,
            length_m: GUST_LENGTH_M,
            from: GustSide::FromLeft,
        }
    }
}

impl GustParams {
    fn validate(&self, path: &str) -> Result<(), ScenarioError> {
        crate::limits::GUST_AMPLITUDE_M_S.check(path, self.amplitude_m_s)?;
        crate::limits::GUST_ONSET_S.check(path, self.onset_s)?;
        crate::limits::GUST_LENGTH_M.check(path, self.length_m)
    }
}

/// The lateral gust of a scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Gust {
    /// Calm air.
    None,
    /// 1−cos bump: rises and falls back over one length.
    Bump(GustParams),
    /// 1−cos rise over half a length, then held.
    Constant(GustParams),
}

impl Default for Gust {
    fn default() -> Self {
        Self::Constant(GustParams::default())
    }
}

impl Gust {
    /// Checks the ranges; `path` is the field path (e.g. `gust`).
    pub fn validate(&self, path: &str) -> Result<(), ScenarioError> {
        match self {
            Self::None => Ok(()),
            Self::Bump(p) | Self::Constant(p) => p.validate(path),
        }
    }

    /// Onset time, s (`None` in calm air).
    pub fn onset_s(&self) -> Option<f64> {
        match self {
            Self::None => None,
            Self::Bump(p) | Self::Constant(p) => Some(p.onset_s),
        }
    }

    /// Lateral wind toward +y in the runway frame, m/s, after penetrating `distance_m` into
    /// the gust (0 before onset).
    ///
    /// ```
    /// use rollout_sim::{Gust, GustParams};
    /// let g = Gust::Constant(GustParams::default());
    /// assert!((g.lateral_wind_m_s(53.5 / 4.0) - 15.24 / 2.0).abs() < 1e-12);
    /// assert_eq!(g.lateral_wind_m_s(1000.0), 15.24);
    /// ```
    #[inline]
    pub fn lateral_wind_m_s(&self, distance_m: f64) -> f64 {
        let (p, hold) = match self {
            Self::None => return 0.0,
            Self::Bump(p) => (p, false),
            Self::Constant(p) => (p, true),
        };
        if distance_m <= 0.0 {
            return 0.0;
        }
        let magnitude = if hold && distance_m >= 0.5 * p.length_m {
            p.amplitude_m_s
        } else if distance_m >= p.length_m {
            0.0
        } else {
            let phase = core::f64::consts::TAU * distance_m / p.length_m;
            0.5 * p.amplitude_m_s * (1.0 - phase.cos())
        };
        p.from.sign() * magnitude
    }
}
