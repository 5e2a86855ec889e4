//! The tire's vertical spring-damper (docs/model.md §7.1–7.2): pushes only, never pulls.

use crate::error::GearError;
use serde::{Deserialize, Serialize};

/// Vertical tire parameters: a linear spring-damper acting between the axle and the ground
/// while the tire is deflected (δ > 0), with no tension (F_t = max(0, k_t·δ + c_t·δ̇)).
///
/// ```
/// let tire = rollout_gear::TireSpringParams::reference_main();
/// tire.validate().unwrap();
/// // 18,909 N static load on 0.80 MN/m: δ = 23.6 mm.
/// assert!((tire.static_deflection_m(18_909.0) - 18_909.0 / 0.80e6).abs() < 1e-15);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireSpringParams {
    /// Vertical stiffness k_t, N/m. Main 0.80e6, nose 0.35e6 \[S\]\[E\] (docs/model.md §7.1).
    pub stiffness_n_m: f64,
    /// Vertical damping c_t, N·s/m. Default 2.0e3 on both gears \[S\]\[E\] (docs/model.md §7.1).
    pub damping_n_s_m: f64,
    /// Unloaded tire radius (half the outside diameter), m. Main 0.559/2 = 0.2795
    /// (22x5.75-12), nose 0.406/2 = 0.203 (16x4.4) \[S\] (docs/model.md §7.2).
    pub unloaded_radius_m: f64,
}

/// Main-tire outside diameter, m \[S\] (docs/model.md §7.2, 22x5.75-12 class).
pub const MAIN_TIRE_OUTSIDE_DIAMETER_M: f64 = 0.559;
/// Nose-tire outside diameter, m \[S\] (docs/model.md §7.2, 16x4.4 class).
pub const NOSE_TIRE_OUTSIDE_DIAMETER_M: f64 = 0.406;

/// The tire's vertical force and its damping dissipation at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TireVerticalForce {
    /// Normal load on the ground (= upward force on the axle), N, ≥ 0.
    pub load_n: f64,
    /// Damping dissipation (F_t − k_t·δ)·δ̇, W, ≥ 0 (zero in the air).
    pub damping_power_w: f64,
}

impl TireSpringParams {
    /// The main tire (22x5.75-12 class): k_t = 0.80 MN/m, c_t = 2 kN·s/m, R = 0.2795 m.
    ///
    /// ```
    /// assert!(rollout_gear::TireSpringParams::reference_main().validate().is_ok());
    /// ```
    pub fn reference_main() -> Self {
        Self {
            stiffness_n_m: 0.80e6,
            damping_n_s_m: 2.0e3,
            unloaded_radius_m: 0.5 * MAIN_TIRE_OUTSIDE_DIAMETER_M,
        }
    }

    /// The nose tire (16x4.4 class): k_t = 0.35 MN/m, c_t = 2 kN·s/m, R = 0.203 m.
    ///
    /// ```
    /// assert!(rollout_gear::TireSpringParams::reference_nose().validate().is_ok());
    /// ```
    pub fn reference_nose() -> Self {
        Self {
            stiffness_n_m: 0.35e6,
            damping_n_s_m: 2.0e3,
            unloaded_radius_m: 0.5 * NOSE_TIRE_OUTSIDE_DIAMETER_M,
        }
    }

    /// Checks stiffness and radius > 0, damping ≥ 0.
    pub fn validate(&self) -> Result<(), GearError> {
        crate::limits::TIRE_STIFFNESS_N_M.check(self.stiffness_n_m)?;
        crate::limits::TIRE_DAMPING_N_S_M.check(self.damping_n_s_m)?;
        crate::limits::TIRE_UNLOADED_RADIUS_M.check(self.unloaded_radius_m)?;
        Ok(())
    }

    /// The normal load F_t = max(0, k_t·δ + c_t·δ̇) for δ > 0, 0 for δ ≤ 0 (no tension), and
    /// the damping dissipation. δ is the deflection (m), δ̇ its rate (m/s, compressing +).
    #[inline]
    pub fn force(&self, deflection_m: f64, deflection_rate_m_s: f64) -> TireVerticalForce {
        if deflection_m <= 0.0 {
            return TireVerticalForce::default();
        }
        let spring = self.stiffness_n_m * deflection_m;
        let load = (spring + self.damping_n_s_m * deflection_rate_m_s).max(0.0);
        TireVerticalForce {
            load_n: load,
            damping_power_w: ((load - spring) * deflection_rate_m_s).max(0.0),
        }
    }

    /// Elastic energy ½·k_t·δ² stored in the tire (0 in the air), J.
    pub fn spring_energy_j(&self, deflection_m: f64) -> f64 {
        let d = deflection_m.max(0.0);
        0.5 * self.stiffness_n_m * d * d
    }

    /// Static deflection under a normal load, δ = F/k_t (0 for F ≤ 0), m.
    pub fn static_deflection_m(&self, load_n: f64) -> f64 {
        load_n.max(0.0) / self.stiffness_n_m
    }
}
