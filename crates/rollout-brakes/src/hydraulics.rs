//! Hydraulic brake actuation (pressure lag, rate limit, saturation) and brake torque.
//!
//! First-order valve (default, docs/model.md §7.3):
//!
//! ```text
//! P_c = clamp(P_cmd, 0, P_max)
//! Ṗ   = clamp((P_c − P)/τ_p, −R, +R)
//! ```
//!
//! Second-order valve (option): the state carries the pressure rate Q,
//!
//! ```text
//! Q̇ = ω_v²·(P_c − P) − 2·ζ_v·ω_v·Q      (held at 0 while |Q| ≥ R and pushing outwards)
//! Ṗ = clamp(Q, −R, +R)                   (0 while P ≥ P_max and Q > 0, or P ≤ 0 and Q < 0)
//! ```
//!
//! Brake torque capacity: `T_b = K_b·max(0, P − P_ret)` (docs/model.md §7.3).
//!
//! Saturation. The first-order law never carries `P` outside `[0, P_max]` when started inside
//! it (the target `P_c` is inside and a fixed-step RK4 of a stable first-order lag with
//! `h ≪ τ_p` is monotone). The second-order valve can overshoot; its derivative stops at the
//! bounds, and [`project_brake_state`] clamps the state exactly after each step, as
//! [`crate::project_wheel_speed`] does for the wheel.

use crate::error::BrakeError;
use serde::{Deserialize, Serialize};

/// Pressure lag time constant τ_p, s (0.03 s, docs/model.md §7.3 \[S\]\[E\]).
pub const REFERENCE_TIME_CONSTANT_S: f64 = 0.03;
/// Pressure rate limit, Pa/s (60 MPa/s, docs/model.md §7.3 \[S\]\[E\]).
pub const REFERENCE_RATE_LIMIT_PA_S: f64 = 60.0e6;
/// Maximum (system) pressure P_max, Pa (20.7 MPa = 3,000 psi, docs/model.md §7.3 \[S\]).
pub const REFERENCE_MAX_PRESSURE_PA: f64 = 20.7e6;
/// Return-spring (retraction) pressure P_ret, Pa (0.3 MPa, docs/model.md §7.3 \[E\]).
pub const REFERENCE_RETURN_PRESSURE_PA: f64 = 0.3e6;
/// Torque gain K_b = n_f·μ_b·A_p·r_eff, N·m/Pa (2.9e-4, ≈ 6 kN·m at P_max, docs/model.md §7.3 \[E\]).
pub const REFERENCE_TORQUE_GAIN_NM_PER_PA: f64 = 2.9e-4;
/// Natural frequency of the optional second-order valve, rad/s (2π·8 Hz \[E\]: a servo valve
/// with a bandwidth comparable to the first-order lag's 1/τ_p ≈ 5.3 Hz).
pub const REFERENCE_VALVE_NATURAL_FREQUENCY_RAD_S: f64 = 2.0 * std::f64::consts::PI * 8.0;
/// Damping ratio of the optional second-order valve, – (0.7 \[E\]).
pub const REFERENCE_VALVE_DAMPING_RATIO: f64 = 0.7;

/// How the brake pressure follows its command.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", deny_unknown_fields)]
pub enum ValveModel {
    /// First-order lag with time constant `time_constant_s` (default, docs/model.md §7.3).
    FirstOrder,
    /// Second-order valve `ω_v²/(s² + 2ζ_v ω_v s + ω_v²)` with the same rate limit and bounds
    /// (option, docs/model.md §7.3). `time_constant_s` is not used by it.
    SecondOrder {
        /// Natural frequency ω_v, rad/s (default [`REFERENCE_VALVE_NATURAL_FREQUENCY_RAD_S`] \[E\]).
        natural_frequency_rad_s: f64,
        /// Damping ratio ζ_v, – (default [`REFERENCE_VALVE_DAMPING_RATIO`] \[E\]).
        damping_ratio: f64,
    },
}

impl ValveModel {
    /// The second-order valve with the reference natural frequency and damping \[E\].
    pub fn reference_second_order() -> Self {
        Self::SecondOrder {
            natural_frequency_rad_s: REFERENCE_VALVE_NATURAL_FREQUENCY_RAD_S,
            damping_ratio: REFERENCE_VALVE_DAMPING_RATIO,
        }
    }
}

/// Parameters of one hydraulic brake (valve, pressure limits, torque gain).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BrakeParams {
    /// Pressure lag time constant τ_p, s (default 0.03 \[S\]\[E\]; first-order valve).
    pub time_constant_s: f64,
    /// Pressure rate limit R (both directions), Pa/s (default 60e6 \[S\]\[E\]).
    pub rate_limit_pa_s: f64,
    /// Maximum pressure P_max, Pa (default 20.7e6 \[S\]).
    pub max_pressure_pa: f64,
    /// Return-spring pressure P_ret below which the brake produces no torque, Pa
    /// (default 0.3e6 \[E\]); `0 ≤ P_ret < P_max`.
    pub return_pressure_pa: f64,
    /// Torque gain K_b, N·m/Pa (default 2.9e-4 \[E\]).
    pub torque_gain_nm_per_pa: f64,
    /// Valve dynamics (default [`ValveModel::FirstOrder`]).
    pub valve: ValveModel,
}

impl BrakeParams {
    /// The main-gear brake of the reference aircraft (docs/model.md §7.3).
    ///
    /// ```
    /// use rollout_brakes::{brake_torque_nm, BrakeParams};
    /// let p = BrakeParams::reference_main();
    /// assert!(p.validate().is_ok());
    /// // ≈ 6 kN·m at full pressure: 2.9e-4 · (20.7 − 0.3) MPa = 5,916 N·m.
    /// assert!((brake_torque_nm(&p, p.max_pressure_pa) - 5916.0).abs() < 1e-6);
    /// ```
    pub fn reference_main() -> Self {
        Self {
            time_constant_s: REFERENCE_TIME_CONSTANT_S,
            rate_limit_pa_s: REFERENCE_RATE_LIMIT_PA_S,
            max_pressure_pa: REFERENCE_MAX_PRESSURE_PA,
            return_pressure_pa: REFERENCE_RETURN_PRESSURE_PA,
            torque_gain_nm_per_pa: REFERENCE_TORQUE_GAIN_NM_PER_PA,
            valve: ValveModel::FirstOrder,
        }
    }

    /// Checks every field; the first offending one is returned.
    pub fn validate(&self) -> Result<(), BrakeError> {
        crate::limits::TIME_CONSTANT_S.check(self.time_constant_s)?;
        crate::limits::RATE_LIMIT_PA_S.check(self.rate_limit_pa_s)?;
        crate::limits::MAX_PRESSURE_PA.check(self.max_pressure_pa)?;
        crate::limits::TORQUE_GAIN_NM_PER_PA.check(self.torque_gain_nm_per_pa)?;
        if !(self.return_pressure_pa >= 0.0 && self.return_pressure_pa < self.max_pressure_pa) {
            return Err(BrakeError::OutOfRange {
                name: crate::limits::RETURN_PRESSURE_PA.field,
                value: self.return_pressure_pa,
                min: 0.0,
                max: self.max_pressure_pa,
            });
        }
        crate::limits::RETURN_PRESSURE_PA.check(self.return_pressure_pa)?;
        if let ValveModel::SecondOrder {
            natural_frequency_rad_s,
            damping_ratio,
        } = self.valve
        {
            crate::limits::VALVE_NATURAL_FREQUENCY_RAD_S.check(natural_frequency_rad_s)?;
            crate::limits::VALVE_DAMPING_RATIO.check(damping_ratio)?;
        }
        Ok(())
    }

    /// The pressure command clamped to what the hydraulic system can deliver, `[0, P_max]`.
    pub fn clamp_command(&self, command_pa: f64) -> f64 {
        if command_pa.is_nan() {
            return 0.0;
        }
        command_pa.clamp(0.0, self.max_pressure_pa)
    }
}

/// State of one brake's hydraulics.
///
/// `pressure_rate_pa_s` is the valve's rate state for [`ValveModel::SecondOrder`]; the
/// first-order valve leaves it at 0.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct BrakeState {
    /// Brake pressure P, Pa.
    pub pressure_pa: f64,
    /// Pressure rate state Q, Pa/s (second-order valve only; 0 otherwise).
    pub pressure_rate_pa_s: f64,
}

impl core::ops::Add for BrakeState {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self {
            pressure_pa: self.pressure_pa + rhs.pressure_pa,
            pressure_rate_pa_s: self.pressure_rate_pa_s + rhs.pressure_rate_pa_s,
        }
    }
}

impl core::ops::Mul<f64> for BrakeState {
    type Output = Self;
    #[inline]
    fn mul(self, h: f64) -> Self {
        Self {
            pressure_pa: self.pressure_pa * h,
            pressure_rate_pa_s: self.pressure_rate_pa_s * h,
        }
    }
}

/// Time derivative of the brake state for a held pressure command (pure; usable inside RK4).
///
/// The command is first clamped to `[0, P_max]`; the pressure rate never exceeds the rate
/// limit in magnitude (module docs give the equations).
pub fn pressure_derivative(p: &BrakeParams, s: &BrakeState, command_pa: f64) -> BrakeState {
    let target = p.clamp_command(command_pa);
    let r = p.rate_limit_pa_s;
    match p.valve {
        ValveModel::FirstOrder => BrakeState {
            pressure_pa: ((target - s.pressure_pa) / p.time_constant_s).clamp(-r, r),
            pressure_rate_pa_s: 0.0,
        },
        ValveModel::SecondOrder {
            natural_frequency_rad_s: wn,
            damping_ratio: zeta,
        } => {
            let q = s.pressure_rate_pa_s;
            let mut q_dot = wn * wn * (target - s.pressure_pa) - 2.0 * zeta * wn * q;
            if (q >= r && q_dot > 0.0) || (q <= -r && q_dot < 0.0) {
                q_dot = 0.0;
            }
            let at_top = s.pressure_pa >= p.max_pressure_pa && q > 0.0;
            let at_bottom = s.pressure_pa <= 0.0 && q < 0.0;
            let p_dot = if at_top || at_bottom {
                0.0
            } else {
                q.clamp(-r, r)
            };
            BrakeState {
                pressure_pa: p_dot,
                pressure_rate_pa_s: q_dot,
            }
        }
    }
}

/// Clamps a brake state after an integration step: `0 ≤ P ≤ P_max`, `|Q| ≤ R`, and no rate
/// pushing into a bound it already sits on. A no-op for a first-order valve started in range.
pub fn project_brake_state(p: &BrakeParams, s: BrakeState) -> BrakeState {
    let pressure_pa = s.pressure_pa.clamp(0.0, p.max_pressure_pa);
    let r = p.rate_limit_pa_s;
    let mut rate = match p.valve {
        ValveModel::FirstOrder => 0.0,
        ValveModel::SecondOrder { .. } => s.pressure_rate_pa_s.clamp(-r, r),
    };
    if (pressure_pa >= p.max_pressure_pa && rate > 0.0) || (pressure_pa <= 0.0 && rate < 0.0) {
        rate = 0.0;
    }
    BrakeState {
        pressure_pa,
        pressure_rate_pa_s: rate,
    }
}

/// Brake torque capacity `K_b·max(0, P − P_ret)`, N·m (≥ 0). It is the largest torque the
/// brake can exert; on a rolling wheel it is the torque applied, on a stopped wheel it is the
/// holding limit (see [`crate::wheel_acceleration`]).
pub fn brake_torque_nm(p: &BrakeParams, pressure_pa: f64) -> f64 {
    let t = p.torque_gain_nm_per_pa * (pressure_pa - p.return_pressure_pa);
    if t > 0.0 {
        t
    } else {
        0.0
    }
}

/// The reference main-wheel brake, [`BrakeParams::reference_main`] (so a scenario file names only the fields it changes).
impl Default for BrakeParams {
    fn default() -> Self {
        Self::reference_main()
    }
}
