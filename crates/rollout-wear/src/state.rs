//! The tread state integrated by the caller (temperatures, heated layer, wear, energy
//! accumulators) and the vector arithmetic an explicit integrator needs.

use core::ops::{Add, Mul};

use serde::{Deserialize, Serialize};

/// State of one tire's tread; its time derivative, from [`crate::rates`], has the same type.
///
/// It is `Copy` and implements `Add` and `Mul<f64>` so that any explicit integrator can form
/// `state + derivative * h`. The accumulators (`friction_work_j`, `heat_into_tire_j`,
/// `convected_heat_j`, `ablated_heat_j`, `sliding_distance_m`) integrate the model's power and speed outputs so
/// that the energy bookkeeping can be closed at any time:
/// `heat_into_tire_j − convected_heat_j − ablated_heat_j = stored heat − initial stored heat`
/// ([`crate::stored_heat_j`]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TreadState {
    /// Temperature of the heated surface layer \[K\].
    pub surface_temp_k: f64,
    /// Temperature of the bulk tread node \[K\].
    pub bulk_temp_k: f64,
    /// Total rubber volume worn off the tread \[m³\] (≥ 0, non-decreasing).
    pub worn_volume_m3: f64,
    /// Depth of the flat spot worn by locked-wheel skids \[m\] (≥ 0, non-decreasing).
    pub flat_spot_depth_m: f64,
    /// Frictional work done at the contact, ∫(|Fx·Vsx| + |Fy·Vsy|)dt \[J\].
    pub friction_work_j: f64,
    /// Part of the friction work that entered the tire, ∫η·Q̇ dt \[J\].
    pub heat_into_tire_j: f64,
    /// Heat the tread gave to the air by convection \[J\].
    pub convected_heat_j: f64,
    /// Heat carried away by the worn-off rubber (debris leaves at the surface temperature, so
    /// it takes the layer's excess ρc·(T_s − T_b) per unit volume), plus the heat taken by the
    /// decomposition products while the layer is pinned at its decomposition temperature \[J\].
    pub ablated_heat_j: f64,
    /// Distance slid at the contact, ∫|V_slip|dt while loaded \[m\].
    pub sliding_distance_m: f64,
    /// Time spent in contact, the age t of the heated layer in d = c_d·sqrt(κ·t) \[s\].
    pub contact_time_s: f64,
    /// Fraction φ ∈ [0, 1] of the tread band beyond the footprint that the heat has spread to:
    /// heated area A_h = A_p + (A_band − A_p)·φ \[-\].
    pub heated_fraction: f64,
}

impl TreadState {
    /// A fresh, cold tread at the ambient temperature: no wear, no heat, layer not yet formed.
    ///
    /// ```
    /// use rollout_wear::TreadState;
    /// let s = TreadState::initial(288.15);
    /// assert!((s.surface_temp_k - 288.15).abs() < 1e-12);
    /// assert!(s.worn_volume_m3.abs() < 1e-30);
    /// ```
    pub fn initial(ambient_k: f64) -> Self {
        Self {
            surface_temp_k: ambient_k,
            bulk_temp_k: ambient_k,
            worn_volume_m3: 0.0,
            flat_spot_depth_m: 0.0,
            friction_work_j: 0.0,
            heat_into_tire_j: 0.0,
            convected_heat_j: 0.0,
            ablated_heat_j: 0.0,
            sliding_distance_m: 0.0,
            contact_time_s: 0.0,
            heated_fraction: 0.0,
        }
    }

    /// The state with its thermal history reset for a new landing (cold tread at `ambient_k`,
    /// no heated layer, energy accumulators at zero) but its wear (`worn_volume_m3`,
    /// `flat_spot_depth_m`) kept: what a tire carries from one landing to the next.
    pub fn next_landing(&self, ambient_k: f64) -> Self {
        Self {
            worn_volume_m3: self.worn_volume_m3,
            flat_spot_depth_m: self.flat_spot_depth_m,
            ..Self::initial(ambient_k)
        }
    }

    /// `true` when every field is finite.
    pub fn is_finite(&self) -> bool {
        [
            self.surface_temp_k,
            self.bulk_temp_k,
            self.worn_volume_m3,
            self.flat_spot_depth_m,
            self.friction_work_j,
            self.heat_into_tire_j,
            self.convected_heat_j,
            self.ablated_heat_j,
            self.sliding_distance_m,
            self.contact_time_s,
            self.heated_fraction,
        ]
        .iter()
        .all(|v| v.is_finite())
    }
}

impl Add for TreadState {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            surface_temp_k: self.surface_temp_k + o.surface_temp_k,
            bulk_temp_k: self.bulk_temp_k + o.bulk_temp_k,
            worn_volume_m3: self.worn_volume_m3 + o.worn_volume_m3,
            flat_spot_depth_m: self.flat_spot_depth_m + o.flat_spot_depth_m,
            friction_work_j: self.friction_work_j + o.friction_work_j,
            heat_into_tire_j: self.heat_into_tire_j + o.heat_into_tire_j,
            convected_heat_j: self.convected_heat_j + o.convected_heat_j,
            ablated_heat_j: self.ablated_heat_j + o.ablated_heat_j,
            sliding_distance_m: self.sliding_distance_m + o.sliding_distance_m,
            contact_time_s: self.contact_time_s + o.contact_time_s,
            heated_fraction: self.heated_fraction + o.heated_fraction,
        }
    }
}

impl Mul<f64> for TreadState {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            surface_temp_k: self.surface_temp_k * k,
            bulk_temp_k: self.bulk_temp_k * k,
            worn_volume_m3: self.worn_volume_m3 * k,
            flat_spot_depth_m: self.flat_spot_depth_m * k,
            friction_work_j: self.friction_work_j * k,
            heat_into_tire_j: self.heat_into_tire_j * k,
            convected_heat_j: self.convected_heat_j * k,
            ablated_heat_j: self.ablated_heat_j * k,
            sliding_distance_m: self.sliding_distance_m * k,
            contact_time_s: self.contact_time_s * k,
            heated_fraction: self.heated_fraction * k,
        }
    }
}
