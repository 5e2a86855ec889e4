//! Gear walk: the optional fore-aft compliance of the axle that brake torque excites
//! (docs/model.md §7.1).

use crate::error::GearError;
use serde::{Deserialize, Serialize};

/// Fore-aft axle compliance, a linear spring-damper on the unsprung mass tuned by its natural
/// frequency and damping ratio: k = m_u·ω², c = 2·ζ·m_u·ω, ω = 2π·f.
///
/// ```
/// let walk = rollout_gear::GearWalkParams::reference();
/// walk.validate().unwrap();
/// let (k, c) = walk.stiffness_and_damping(40.0);
/// let omega = 2.0 * std::f64::consts::PI * 15.0;
/// assert!((k - 40.0 * omega * omega).abs() < 1e-6);
/// assert!((c - 2.0 * 0.05 * 40.0 * omega).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearWalkParams {
    /// Natural frequency of the fore-aft axle mode with the unsprung mass, Hz.
    /// Default 15 \[E\] (docs/model.md §7.1).
    pub natural_frequency_hz: f64,
    /// Damping ratio ζ of that mode, in [0, 1]. Default 0.05 \[E\] (docs/model.md §7.1).
    pub damping_ratio: f64,
}

impl GearWalkParams {
    /// 15 Hz, ζ = 0.05 \[E\].
    pub fn reference() -> Self {
        Self {
            natural_frequency_hz: 15.0,
            damping_ratio: 0.05,
        }
    }

    /// Checks f > 0 and ζ ∈ [0, 1].
    pub fn validate(&self) -> Result<(), GearError> {
        crate::limits::GEAR_WALK_NATURAL_FREQUENCY_HZ.check(self.natural_frequency_hz)?;
        crate::limits::GEAR_WALK_DAMPING_RATIO.check(self.damping_ratio)
    }

    /// Spring stiffness (N/m) and damping (N·s/m) of the mode on a mass `mass_kg`.
    pub fn stiffness_and_damping(&self, mass_kg: f64) -> (f64, f64) {
        let omega = 2.0 * std::f64::consts::PI * self.natural_frequency_hz;
        (
            mass_kg * omega * omega,
            2.0 * self.damping_ratio * mass_kg * omega,
        )
    }
}
