//! Campaign C6 (thesis Table 4.5): the on-board PHM estimate of each landing's worn volume
//! against the physical simulation, per C5 scenario and main tire, error in percent.

use super::landing::LandingOutcome;
use super::recorder::{LEFT, RIGHT};
use crate::phm::{GustClass, LandingCondition};
use serde::Serialize;

/// Documented bound of the PHM error per scenario and main tire where the PHM model's
/// assumptions hold, % (the aim is ≤ 15 %; `docs/phm.md`, "Jet life").
pub const PHM_ERROR_BOUND_PCT: f64 = 15.0;

/// Largest over-prediction the PHM model may show in any scenario, % \[D\]: it omits only
/// effects that increase the wear (lateral slip, thermal softening of the tread), so it can
/// over-predict only through the small difference between the CG ground speed it uses and the
/// wheel-centre speed of the physical model.
pub const PHM_MAX_OVERPREDICTION_PCT: f64 = 2.0;

/// The error bound of a condition class, % — `None` where the PHM model is outside its
/// validity: under a constant crosswind the main tires run at slip angles the on-board model
/// cannot see (it has no lateral channel), so its error there is reported, not bounded.
///
/// ```
/// use rollout::life::phm_error_bound_pct;
/// use rollout::phm::LandingCondition;
/// assert_eq!(phm_error_bound_pct(LandingCondition::WET_BUMP), Some(15.0));
/// assert_eq!(phm_error_bound_pct(LandingCondition::DRY_CONSTANT), None);
/// ```
pub fn phm_error_bound_pct(condition: LandingCondition) -> Option<f64> {
    match condition.gust {
        GustClass::Calm | GustClass::Bump => Some(PHM_ERROR_BOUND_PCT),
        GustClass::Constant => None,
    }
}

/// One row of C6.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PhmVerificationRow {
    /// Condition class.
    pub condition: LandingCondition,
    /// Scenario name.
    pub scenario: String,
    /// Main tire (`left` or `right`).
    pub tire: &'static str,
    /// Physical worn volume (simulator), m³.
    pub simulated_worn_m3: f64,
    /// PHM estimate, m³.
    pub phm_worn_m3: f64,
    /// PHM friction work estimate, J.
    pub phm_friction_work_j: f64,
    /// (V_PHM − V_sim)/V_sim·100, % (NaN if the simulation wore nothing).
    pub error_pct: f64,
}

impl PhmVerificationRow {
    /// Whether the error is within the class's bound ([`phm_error_bound_pct`]; `None` for an
    /// unbounded class) and the over-prediction within [`PHM_MAX_OVERPREDICTION_PCT`].
    pub fn within_bound(&self) -> Option<bool> {
        phm_error_bound_pct(self.condition)
            .map(|b| self.error_pct.abs() <= b && self.error_pct <= PHM_MAX_OVERPREDICTION_PCT)
    }
}

/// The C6 rows, two per landing (left, right), in landing order.
pub fn verify_phm(landings: &[LandingOutcome]) -> Vec<PhmVerificationRow> {
    let mut rows = Vec::with_capacity(2 * landings.len());
    for l in landings {
        for (tire, sim, est) in [
            (LEFT, l.physical_worn_m3.left, &l.phm_left),
            (RIGHT, l.physical_worn_m3.right, &l.phm_right),
        ] {
            let error_pct = if sim > 0.0 {
                (est.worn_volume_m3 - sim) / sim * 100.0
            } else {
                f64::NAN
            };
            rows.push(PhmVerificationRow {
                condition: l.condition,
                scenario: l.scenario.clone(),
                tire,
                simulated_worn_m3: sim,
                phm_worn_m3: est.worn_volume_m3,
                phm_friction_work_j: est.friction_work_j,
                error_pct,
            });
        }
    }
    rows
}
