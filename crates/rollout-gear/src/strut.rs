//! The oleo-pneumatic shock absorber (docs/model.md §7.1): polytropic air spring, orifice damping,
//! smooth seal friction and penalty end stops, with the dissipated powers for energy audits.

use crate::error::GearError;
use serde::{Deserialize, Serialize};

/// Exponent differences below this are treated as the isothermal limit n = 1 in the air-spring
/// energy (avoids the 0/0 of `(r^(n−1) − 1)/(n − 1)`); a pure numerical guard, not physics.
const ISOTHERMAL_EPS: f64 = 1e-12;

/// Bisection iterations of the static-stroke solver in the end-stop regions (halves the bracket
/// each time: 200 iterations reach machine precision from any finite bracket).
const STATIC_SOLVER_ITERATIONS: usize = 200;

/// Parameters of one oleo-pneumatic strut (docs/model.md §7.1).
///
/// Stroke `s` is measured from full extension (s = 0) towards full compression
/// (s = `max_stroke_m`); forces are compressive-positive (a positive strut force pushes the
/// airframe up and the axle down).
///
/// ```
/// use rollout_gear::StrutParams;
/// let strut = StrutParams::reference_main();
/// strut.validate().unwrap();
/// // Fully extended, the air spring carries its precharge: p0·A_a = 2.0 MPa · 2.4e-3 m² = 4.8 kN.
/// assert!((strut.air_force_n(0.0) - 4800.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StrutParams {
    /// Air-piston area A_a, m². Main 2.4e-3, nose 1.0e-3 \[E\] (docs/model.md §7.1).
    pub air_area_m2: f64,
    /// Hydraulic (oil-piston) area A_h, m². Equal to A_a by default: main 2.4e-3, nose 1.0e-3 \[E\].
    pub hydraulic_area_m2: f64,
    /// Gas precharge pressure p0 at full extension, Pa (absolute). Main 2.0e6, nose 1.7e6 \[E\].
    pub precharge_pressure_pa: f64,
    /// Gas volume V0 at full extension, m³. Main 6.0e-4, nose 2.5e-4 \[E\]. Must exceed A_a·s_max.
    pub gas_volume_m3: f64,
    /// Maximum stroke s_max (full compression), m. Main 0.22, nose 0.20 \[E\].
    pub max_stroke_m: f64,
    /// Polytropic index n of the gas, in [1, 1.4]. Default 1.1 (slow, near-isothermal
    /// compression); 1.3–1.4 for impacts \[E\] (docs/model.md §7.1).
    pub polytropic_index: f64,
    /// Hydraulic-oil density ρ, kg/m³. Default 850 \[S\] (MIL-PRF-5606 class oil).
    pub oil_density_kg_m3: f64,
    /// Orifice discharge coefficient Cd, in (0, 1]. Default 0.7 \[E\].
    pub discharge_coefficient: f64,
    /// Net orifice area A_n in compression, m². Main 4.0e-5, nose 1.9e-5 \[E\] (≈ 2–2.5× the
    /// static load at 2.5 m/s stroke rate).
    pub orifice_area_m2: f64,
    /// Net orifice area in extension (rebound), m²; `None` = the compression orifice is used
    /// both ways. Default `None` \[E\] (docs/model.md §7.1: the separate rebound orifice is optional).
    pub rebound_orifice_area_m2: Option<f64>,
    /// Seal-friction coefficient μ_seal (friction force / air-spring force), in [0, 1).
    /// Default 0.05 \[E\].
    pub seal_friction_coefficient: f64,
    /// Velocity scale ṡ_ε of the smooth friction law tanh(ṡ/ṡ_ε), m/s. Default 0.05 \[E\]:
    /// small against impact stroke rates (metres per second), and large enough that the
    /// friction's slope μ·F_air/ṡ_ε stays within fixed-step RK4 stability at h = 1e-4 s with a
    /// 15 kg unsprung mass (slope/m_u·h ≈ 0.3 at 50 kN air load).
    pub friction_velocity_m_s: f64,
    /// Stiffness of the penalty end stops at s = 0 and s = s_max, N/m. Default 2.0e8 \[E\]:
    /// 0.5 mm of penetration under 100 kN, while the stop mode on the 15 kg nose unsprung mass
    /// (ω = √(k/m) ≈ 3.7e3 rad/s) keeps ω·h ≈ 0.37 at h = 1e-4 s, well inside RK4's stability
    /// limit of 2.8.
    pub stop_stiffness_n_m: f64,
    /// Damping of the penalty end stops while in contact, N·s/m. Default 2.0e4 \[E\]
    /// (damping ratio ≈ 0.18 on 15 kg, 0.11 on 40 kg). The stop force is clamped so that it
    /// never pulls (a stop only pushes out of its own penetration).
    pub stop_damping_n_s_m: f64,
}

/// The strut force split into its physical parts, with the dissipated powers.
///
/// Forces are compressive-positive; powers are the rates of energy removed from the
/// mechanical system (all ≥ 0).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct StrutForces {
    /// Polytropic air-spring force F_air, N (> 0).
    pub air_n: f64,
    /// Orifice (hydraulic) damping force F_oil, N; same sign as the stroke rate.
    pub orifice_n: f64,
    /// Seal-friction force F_friction, N; same sign as the stroke rate.
    pub friction_n: f64,
    /// End-stop force, N: ≤ 0 at the extension stop, ≥ 0 at the compression stop, else 0.
    pub end_stop_n: f64,
    /// Total strut force F_s = F_air + F_oil + F_friction + F_stop, N.
    pub total_n: f64,
    /// Orifice dissipation F_oil·ṡ, W (≥ 0).
    pub orifice_power_w: f64,
    /// Seal-friction dissipation F_friction·ṡ, W (≥ 0).
    pub friction_power_w: f64,
    /// End-stop damping dissipation (F_stop − k·penetration)·ṡ, W (≥ 0).
    pub end_stop_power_w: f64,
}

impl StrutParams {
    /// The reference aircraft's main-gear strut (docs/model.md §7.1, all \[E\] unless noted).
    ///
    /// ```
    /// let strut = rollout_gear::StrutParams::reference_main();
    /// assert!(strut.validate().is_ok());
    /// ```
    pub fn reference_main() -> Self {
        Self {
            air_area_m2: 2.4e-3,
            hydraulic_area_m2: 2.4e-3,
            precharge_pressure_pa: 2.0e6,
            gas_volume_m3: 6.0e-4,
            max_stroke_m: 0.22,
            polytropic_index: 1.1,
            oil_density_kg_m3: 850.0,
            discharge_coefficient: 0.7,
            orifice_area_m2: 4.0e-5,
            rebound_orifice_area_m2: None,
            seal_friction_coefficient: 0.05,
            friction_velocity_m_s: 0.05,
            stop_stiffness_n_m: 2.0e8,
            stop_damping_n_s_m: 2.0e4,
        }
    }

    /// The reference aircraft's nose-gear strut (docs/model.md §7.1, all \[E\] unless noted).
    ///
    /// ```
    /// let strut = rollout_gear::StrutParams::reference_nose();
    /// assert!(strut.validate().is_ok());
    /// ```
    pub fn reference_nose() -> Self {
        Self {
            air_area_m2: 1.0e-3,
            hydraulic_area_m2: 1.0e-3,
            precharge_pressure_pa: 1.7e6,
            gas_volume_m3: 2.5e-4,
            max_stroke_m: 0.20,
            orifice_area_m2: 1.9e-5,
            ..Self::reference_main()
        }
    }

    /// Checks every parameter against its physical bound.
    ///
    /// Errors: non-positive areas, pressures, volumes, stiffness, density or friction velocity
    /// ([`GearError::NotPositive`]); negative stop damping ([`GearError::Negative`]); a
    /// polytropic index outside [1, 1.4], a discharge coefficient outside (0, 1] or a seal
    /// friction outside [0, 0.99] ([`GearError::OutOfRange`]); V0 ≤ A_a·s_max
    /// ([`GearError::GasVolumeCollapses`]).
    pub fn validate(&self) -> Result<(), GearError> {
        use crate::limits as l;
        l::STRUT_AIR_AREA_M2.check(self.air_area_m2)?;
        l::STRUT_HYDRAULIC_AREA_M2.check(self.hydraulic_area_m2)?;
        l::STRUT_PRECHARGE_PRESSURE_PA.check(self.precharge_pressure_pa)?;
        l::STRUT_GAS_VOLUME_M3.check(self.gas_volume_m3)?;
        l::STRUT_MAX_STROKE_M.check(self.max_stroke_m)?;
        l::STRUT_POLYTROPIC_INDEX.check(self.polytropic_index)?;
        l::STRUT_OIL_DENSITY_KG_M3.check(self.oil_density_kg_m3)?;
        l::STRUT_DISCHARGE_COEFFICIENT.check(self.discharge_coefficient)?;
        l::STRUT_ORIFICE_AREA_M2.check(self.orifice_area_m2)?;
        if let Some(a) = self.rebound_orifice_area_m2 {
            l::STRUT_REBOUND_ORIFICE_AREA_M2.check(a)?;
        }
        l::STRUT_SEAL_FRICTION_COEFFICIENT.check(self.seal_friction_coefficient)?;
        l::STRUT_FRICTION_VELOCITY_M_S.check(self.friction_velocity_m_s)?;
        l::STRUT_STOP_STIFFNESS_N_M.check(self.stop_stiffness_n_m)?;
        l::STRUT_STOP_DAMPING_N_S_M.check(self.stop_damping_n_s_m)?;
        // The orifice coefficient grows as (A_h/A_o)²: a pin-hole orifice makes the strut a
        // rigid link (and the equations stiff beyond any step).
        let min_orifice_m2 = l::MIN_ORIFICE_TO_HYDRAULIC_AREA * self.hydraulic_area_m2;
        for (field, area) in [
            (l::STRUT_ORIFICE_AREA_M2, Some(self.orifice_area_m2)),
            (
                l::STRUT_REBOUND_ORIFICE_AREA_M2,
                self.rebound_orifice_area_m2,
            ),
        ] {
            if let Some(area) = area {
                if area < min_orifice_m2 {
                    return Err(GearError::OutOfRange {
                        name: field.field,
                        value: area,
                        min: min_orifice_m2,
                        max: field.max,
                    });
                }
            }
        }
        let swept = self.air_area_m2 * self.max_stroke_m;
        if self.gas_volume_m3 <= swept {
            return Err(GearError::GasVolumeCollapses {
                gas_volume_m3: self.gas_volume_m3,
                swept_volume_m3: swept,
            });
        }
        Ok(())
    }

    /// Gas volume ratio V0/(V0 − A_a·s) of the polytropic law at a stroke within [s(<0), s_max].
    #[inline]
    fn volume_ratio(&self, stroke_m: f64) -> f64 {
        self.gas_volume_m3 / (self.gas_volume_m3 - self.air_area_m2 * stroke_m)
    }

    /// Polytropic air force F_air(s) = p0·A_a·(V0/(V0 − A_a·s))^n for s ≤ s_max, N.
    ///
    /// Beyond s_max (only reached by the small penetration of the compression stop) the
    /// curve is continued along its tangent, so it stays finite for any stroke; the stored
    /// energy [`air_energy_j`](Self::air_energy_j) follows the same continuation.
    #[inline]
    pub fn air_force_n(&self, stroke_m: f64) -> f64 {
        let p0a = self.precharge_pressure_pa * self.air_area_m2;
        let n = self.polytropic_index;
        if stroke_m <= self.max_stroke_m {
            p0a * self.volume_ratio(stroke_m).powf(n)
        } else {
            let (f, slope) = self.air_force_and_slope_at_max();
            f + slope * (stroke_m - self.max_stroke_m)
        }
    }

    /// F_air(s_max) and dF_air/ds at s_max = n·A_a·F_air/(V0 − A_a·s_max).
    fn air_force_and_slope_at_max(&self) -> (f64, f64) {
        let f = self.precharge_pressure_pa
            * self.air_area_m2
            * self
                .volume_ratio(self.max_stroke_m)
                .powf(self.polytropic_index);
        let slope = self.polytropic_index * self.air_area_m2 * f
            / (self.gas_volume_m3 - self.air_area_m2 * self.max_stroke_m);
        (f, slope)
    }

    /// Gas pressure p0·(V0/(V0 − A_a·s))^n, Pa (absolute; on the tangent continuation beyond
    /// s_max, the continued force divided by A_a).
    pub fn air_pressure_pa(&self, stroke_m: f64) -> f64 {
        self.air_force_n(stroke_m) / self.air_area_m2
    }

    /// Energy stored in the gas from full extension to stroke s, J:
    /// ∫₀ˢ F_air ds = p0·V0·(r^(n−1) − 1)/(n − 1) with r = V0/(V0 − A_a·s)
    /// (p0·V0·ln r for n = 1), and the tangent continuation's integral beyond s_max.
    /// Negative for s < 0 (over-extension into the extension stop).
    pub fn air_energy_j(&self, stroke_m: f64) -> f64 {
        let p0v0 = self.precharge_pressure_pa * self.gas_volume_m3;
        let nm1 = self.polytropic_index - 1.0;
        let within = |s: f64| {
            let ln_r = self.volume_ratio(s).ln();
            if nm1 < ISOTHERMAL_EPS {
                p0v0 * ln_r
            } else {
                p0v0 * (nm1 * ln_r).exp_m1() / nm1
            }
        };
        if stroke_m <= self.max_stroke_m {
            within(stroke_m)
        } else {
            let (f, slope) = self.air_force_and_slope_at_max();
            let p = stroke_m - self.max_stroke_m;
            within(self.max_stroke_m) + f * p + 0.5 * slope * p * p
        }
    }

    /// Orifice coefficient K = ρ·A_h³/(2·(Cd·A_n)²), N·s²/m², with the compression orifice
    /// for ṡ ≥ 0 and the rebound orifice (if any) for ṡ < 0. F_oil = K·ṡ·|ṡ|.
    #[inline]
    pub fn orifice_coefficient(&self, stroke_rate_m_s: f64) -> f64 {
        let area = match self.rebound_orifice_area_m2 {
            Some(a) if stroke_rate_m_s < 0.0 => a,
            _ => self.orifice_area_m2,
        };
        let cd_an = self.discharge_coefficient * area;
        self.oil_density_kg_m3 * self.hydraulic_area_m2.powi(3) / (2.0 * cd_an * cd_an)
    }

    /// End-stop penetration: negative past full extension (s < 0), positive past full
    /// compression (s > s_max), zero between, m.
    #[inline]
    pub fn stop_penetration_m(&self, stroke_m: f64) -> f64 {
        if stroke_m < 0.0 {
            stroke_m
        } else if stroke_m > self.max_stroke_m {
            stroke_m - self.max_stroke_m
        } else {
            0.0
        }
    }

    /// Elastic energy stored in the end-stop springs, ½·k·penetration², J.
    pub fn stop_energy_j(&self, stroke_m: f64) -> f64 {
        let p = self.stop_penetration_m(stroke_m);
        0.5 * self.stop_stiffness_n_m * p * p
    }

    /// Every force of the strut at stroke `s` and stroke rate `ṡ` (compression positive),
    /// with the dissipated powers (docs/model.md §7.1):
    ///
    /// - F_air = p0·A_a·(V0/(V0 − A_a·s))^n
    /// - F_oil = ρ·A_h³/(2·(Cd·A_n)²)·ṡ·|ṡ|
    /// - F_friction = μ_seal·|F_air|·tanh(ṡ/ṡ_ε)
    /// - F_stop = min(0, k·s + c·ṡ) for s < 0, max(0, k·(s − s_max) + c·ṡ) for s > s_max
    #[inline]
    pub fn forces(&self, stroke_m: f64, stroke_rate_m_s: f64) -> StrutForces {
        let air = self.air_force_n(stroke_m);
        let orifice =
            self.orifice_coefficient(stroke_rate_m_s) * stroke_rate_m_s * stroke_rate_m_s.abs();
        let friction = self.seal_friction_coefficient
            * air.abs()
            * crate::math::tanh(stroke_rate_m_s / self.friction_velocity_m_s);
        let pen = self.stop_penetration_m(stroke_m);
        let spring = self.stop_stiffness_n_m * pen;
        let raw = spring + self.stop_damping_n_s_m * stroke_rate_m_s;
        let stop = if pen < 0.0 {
            raw.min(0.0)
        } else if pen > 0.0 {
            raw.max(0.0)
        } else {
            0.0
        };
        StrutForces {
            air_n: air,
            orifice_n: orifice,
            friction_n: friction,
            end_stop_n: stop,
            total_n: air + orifice + friction + stop,
            orifice_power_w: orifice * stroke_rate_m_s,
            friction_power_w: friction * stroke_rate_m_s,
            end_stop_power_w: ((stop - spring) * stroke_rate_m_s).max(0.0),
        }
    }

    /// The strut force at rest (ṡ = 0): air spring plus end-stop springs, N. Monotone
    /// increasing in the stroke.
    pub fn static_force_n(&self, stroke_m: f64) -> f64 {
        self.air_force_n(stroke_m) + self.stop_stiffness_n_m * self.stop_penetration_m(stroke_m)
    }

    /// The analytic static stroke under a static strut force F, inverting the polytropic law:
    /// s = (V0/A_a)·(1 − (p0·A_a/F)^(1/n)). `None` when F lies outside
    /// [p0·A_a, F_air(s_max)], where an end stop carries part of the load.
    ///
    /// ```
    /// let strut = rollout_gear::StrutParams::reference_main();
    /// // Under exactly the precharge force the strut just stays fully extended.
    /// let s = strut.analytic_static_stroke_m(4800.0).unwrap();
    /// assert!(s.abs() < 1e-12);
    /// assert!(strut.analytic_static_stroke_m(1000.0).is_none());
    /// ```
    pub fn analytic_static_stroke_m(&self, strut_force_n: f64) -> Option<f64> {
        let p0a = self.precharge_pressure_pa * self.air_area_m2;
        if !(strut_force_n >= p0a && strut_force_n <= self.air_force_n(self.max_stroke_m)) {
            return None;
        }
        let s = self.gas_volume_m3 / self.air_area_m2
            * (1.0 - (p0a / strut_force_n).powf(1.0 / self.polytropic_index));
        Some(s.clamp(0.0, self.max_stroke_m))
    }

    /// The static stroke under any finite strut force F (the root of
    /// [`static_force_n`](Self::static_force_n)(s) = F): the analytic inversion between the
    /// stops, and the end-stop penetration (solved by bisection) where a stop carries load —
    /// e.g. a hanging leg (F ≤ p0·A_a) sits slightly past full extension, s < 0.
    pub fn static_stroke_m(&self, strut_force_n: f64) -> f64 {
        if let Some(s) = self.analytic_static_stroke_m(strut_force_n) {
            return s;
        }
        let k = self.stop_stiffness_n_m;
        let (mut lo, mut hi) = if strut_force_n < self.air_force_n(0.0) {
            // G(s) ≤ F_air(0) + k·s for s ≤ 0, so G((F − F_air(0))/k) ≤ F.
            ((strut_force_n - self.air_force_n(0.0)) / k, 0.0)
        } else {
            // G(s) ≥ F_air(s_max) + k·(s − s_max) for s ≥ s_max.
            let fmax = self.air_force_n(self.max_stroke_m);
            (
                self.max_stroke_m,
                self.max_stroke_m + (strut_force_n - fmax) / k,
            )
        };
        for _ in 0..STATIC_SOLVER_ITERATIONS {
            let mid = 0.5 * (lo + hi);
            if self.static_force_n(mid) < strut_force_n {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        0.5 * (lo + hi)
    }
}
