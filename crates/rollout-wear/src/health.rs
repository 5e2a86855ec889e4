//! Tire health: worn volume against the critical volume, remaining groove depth, flat spot,
//! peak temperatures and the removal criterion.

use serde::{Deserialize, Serialize};

use crate::params::TreadParams;
use crate::state::TreadState;

/// Running maxima of the tread temperatures (the caller updates it after every step).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PeakTracker {
    /// Highest surface-layer temperature seen \[K\].
    pub surface_k: f64,
    /// Highest bulk temperature seen \[K\].
    pub bulk_k: f64,
}

impl PeakTracker {
    /// Starts from the temperatures of `state`.
    ///
    /// ```
    /// use rollout_wear::{PeakTracker, TreadState};
    /// let mut peaks = PeakTracker::new(&TreadState::initial(288.15));
    /// let mut hot = TreadState::initial(288.15);
    /// hot.surface_temp_k = 400.0;
    /// peaks.update(&hot);
    /// peaks.update(&TreadState::initial(288.15));
    /// assert!((peaks.surface_k - 400.0).abs() < 1e-12);
    /// ```
    pub fn new(state: &TreadState) -> Self {
        Self {
            surface_k: state.surface_temp_k,
            bulk_k: state.bulk_temp_k,
        }
    }

    /// Takes the maxima with the temperatures of `state`.
    pub fn update(&mut self, state: &TreadState) {
        self.surface_k = self.surface_k.max(state.surface_temp_k);
        self.bulk_k = self.bulk_k.max(state.bulk_temp_k);
    }
}

/// Why a tire must be removed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RemovalReason {
    /// The worn volume reached the critical volume (tread worn to the groove bottoms).
    TreadWorn,
    /// A flat spot is as deep as the remaining groove depth (a local wear-through).
    FlatSpot,
}

/// Health of one tire.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct TireHealth {
    /// Worn volume \[m³\].
    pub worn_volume_m3: f64,
    /// Critical volume 2π·R·w_tread·d_groove \[m³\].
    pub critical_volume_m3: f64,
    /// Worn volume as a fraction of the critical volume \[-\].
    pub worn_fraction: f64,
    /// Mean remaining groove depth d_groove − V/A_band, ≥ 0 \[m\].
    pub remaining_groove_depth_m: f64,
    /// Flat-spot depth \[m\].
    pub flat_spot_depth_m: f64,
    /// Remaining groove depth at the flat spot, ≥ 0 \[m\].
    pub remaining_groove_at_flat_spot_m: f64,
    /// Peak surface-layer temperature \[K\].
    pub peak_surface_temp_k: f64,
    /// Peak bulk temperature \[K\].
    pub peak_bulk_temp_k: f64,
    /// `Some` when the tire must be removed.
    pub removal: Option<RemovalReason>,
}

impl TireHealth {
    /// Health from the state and the peaks. Removal when V ≥ V_crit (docs/model.md §10), or when the
    /// flat spot wears through the remaining groove depth \[E\].
    ///
    /// ```
    /// use rollout_wear::{PeakTracker, RemovalReason, TireHealth, TreadParams, TreadState};
    /// let p = TreadParams::reference_main();
    /// let mut s = TreadState::initial(288.15);
    /// s.worn_volume_m3 = p.critical_volume_m3();
    /// let h = TireHealth::new(&p, &s, &PeakTracker::new(&s));
    /// assert_eq!(h.removal, Some(RemovalReason::TreadWorn));
    /// assert!(h.remaining_groove_depth_m.abs() < 1e-12);
    /// ```
    pub fn new(p: &TreadParams, s: &TreadState, peaks: &PeakTracker) -> Self {
        let critical = p.critical_volume_m3();
        let remaining = (p.groove_depth_m - s.worn_volume_m3 / p.band_area_m2()).max(0.0);
        let at_flat = (remaining - s.flat_spot_depth_m).max(0.0);
        let removal = if s.worn_volume_m3 >= critical {
            Some(RemovalReason::TreadWorn)
        } else if s.flat_spot_depth_m >= remaining {
            Some(RemovalReason::FlatSpot)
        } else {
            None
        };
        Self {
            worn_volume_m3: s.worn_volume_m3,
            critical_volume_m3: critical,
            worn_fraction: s.worn_volume_m3 / critical,
            remaining_groove_depth_m: remaining,
            flat_spot_depth_m: s.flat_spot_depth_m,
            remaining_groove_at_flat_spot_m: at_flat,
            peak_surface_temp_k: peaks.surface_k.max(s.surface_temp_k),
            peak_bulk_temp_k: peaks.bulk_k.max(s.bulk_temp_k),
            removal,
        }
    }
}
