//! Actuator models: the nose-wheel steering electromechanical actuator (second order with rate
//! and position limits, plus its failure modes) and the rudder actuator (first order with limits).
//!
//! Each actuator is a `Copy` state with a pure derivative (for the vehicle's integrator, e.g.
//! RK4: the states implement `Add` and `Mul<f64>`), a projection applied after each step (the
//! limits), and a convenience discrete update ([`step_steering`], [`step_rudder`]) that does both.
//!
//! Steering (docs/model.md §8 \[S\]\[E\]), for the command `u` clamped to the travel `[δmin, δmax]`:
//!
//! ```text
//! δ̇ = sat(ω, ±ω̇max)                      (rate limit 30°/s)
//! ω̇ = ωn²·(u − δ) − 2ζωn·ω                (ωn = 2π·6 rad/s, ζ = 0.7)
//! ```
//!
//! with `ω̇` set to zero while the rate sits on its limit and is pushed further, and `δ̇` set to
//! zero at a travel stop when it would push through it. [`project_steering`] then clamps the
//! rate to `±ω̇max` and the angle to the travel (zeroing an outward rate at a stop).
//!
//! Failure modes ([`ActuatorMode`]):
//! - `Jammed { angle_rad }`: the angle is frozen at `angle_rad` (clamped to the travel), rate 0.
//! - `Runaway { rate_rad_s }`: the motor drives at the constant signed rate (bounded by the rate
//!   limit) to the hard-over stop, and stays there. The motor's own spin-up lag is neglected.
//! - `FreeCaster`: the motor is declutched; the wheel trails to the angle supplied by the
//!   vehicle model (`caster_angle_rad`, clamped to the caster travel) through a fast first-order
//!   lag `δ̇ = (δcaster − δ)/τc`; the rate limit does not apply.
//!
//! Rudder (docs/model.md §8 \[E\]): `δ̇r = (sat(u) − δr)/τr`, τr = 0.05 s, |δr| ≤ 10° \[T\].

use core::ops::{Add, Mul};

use serde::{Deserialize, Serialize};

use crate::error::{self, ControlError};

/// Largest substep of the discrete updates, as a fraction of the fastest time scale of the
/// model (1/ωn, τc or τr): 0.1 keeps RK4 within 1e-6 of the exact linear response \[D\].
pub const SUBSTEP_FRACTION: f64 = 0.1;

/// Upper bound on the number of substeps one discrete update takes, so an absurd `dt` cannot
/// stall the caller \[E\].
pub const MAX_SUBSTEPS: usize = 100_000;

/// Clamp that never panics: a NaN `x` maps to `lo` only through the caller's sanitising, and
/// limits are taken as given (`x.max(lo).min(hi)`, odd in `x` for symmetric limits).
pub(crate) fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// `x` if finite, else `fallback`.
pub(crate) fn finite_or(x: f64, fallback: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        fallback
    }
}

/// Parameters of the nose-wheel steering electromechanical actuator (docs/model.md §8).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SteeringActuatorParams {
    /// Natural frequency ωn of the position loop, rad/s. Default 2π·6 = 37.70 rad/s \[S\]\[E\].
    pub natural_frequency_rad_s: f64,
    /// Damping ratio ζ of the position loop, dimensionless. Default 0.7 \[S\]\[E\].
    pub damping_ratio: f64,
    /// Slew-rate limit |δ̇| ≤ ω̇max, rad/s. Default 30°/s = 0.5236 rad/s \[S\]\[E\].
    pub rate_limit_rad_s: f64,
    /// Lower travel limit (wheel turned left), rad. Default −10° \[S\]\[E\] (roll-out speeds).
    pub min_angle_rad: f64,
    /// Upper travel limit (wheel turned right), rad. Default +10° \[S\]\[E\] (roll-out speeds).
    pub max_angle_rad: f64,
    /// Time constant τc of a free-castering wheel trailing to its caster angle, s.
    /// Default 0.02 s \[E\] (fast compared with the yaw dynamics, slow compared with h = 1e-4 s).
    pub caster_time_constant_s: f64,
    /// Lower mechanical travel of a free-castering (declutched) wheel, rad. Default −45° \[E\].
    pub caster_min_angle_rad: f64,
    /// Upper mechanical travel of a free-castering (declutched) wheel, rad. Default +45° \[E\].
    pub caster_max_angle_rad: f64,
}

impl SteeringActuatorParams {
    /// The reference steering actuator: ωn = 2π·6 rad/s, ζ = 0.7, 30°/s, ±10° (docs/model.md §8),
    /// caster lag 0.02 s and caster travel ±45° \[E\].
    ///
    /// ```
    /// use rollout_control::SteeringActuatorParams;
    /// let p = SteeringActuatorParams::reference();
    /// assert!(p.validate().is_ok());
    /// assert!((p.max_angle_rad.to_degrees() - 10.0).abs() < 1e-12);
    /// ```
    pub fn reference() -> Self {
        Self {
            natural_frequency_rad_s: 2.0 * core::f64::consts::PI * 6.0,
            damping_ratio: 0.7,
            rate_limit_rad_s: 30f64.to_radians(),
            min_angle_rad: -(10f64.to_radians()),
            max_angle_rad: 10f64.to_radians(),
            caster_time_constant_s: 0.02,
            caster_min_angle_rad: -(45f64.to_radians()),
            caster_max_angle_rad: 45f64.to_radians(),
        }
    }

    /// Checks every field: positive finite dynamics, ordered limits that contain 0.
    pub fn validate(&self) -> Result<(), ControlError> {
        crate::limits::STEERING_NATURAL_FREQUENCY_RAD_S.check(self.natural_frequency_rad_s)?;
        crate::limits::STEERING_DAMPING_RATIO.check(self.damping_ratio)?;
        crate::limits::STEERING_RATE_LIMIT_RAD_S.check(self.rate_limit_rad_s)?;
        error::ordered_about_zero(
            "steering_actuator.min_angle_rad/max_angle_rad",
            "steering_actuator.min_angle_rad",
            self.min_angle_rad,
            "steering_actuator.max_angle_rad",
            self.max_angle_rad,
        )?;
        crate::limits::STEERING_MIN_ANGLE_RAD.check(self.min_angle_rad)?;
        crate::limits::STEERING_MAX_ANGLE_RAD.check(self.max_angle_rad)?;
        crate::limits::STEERING_CASTER_TIME_CONSTANT_S.check(self.caster_time_constant_s)?;
        error::ordered_about_zero(
            "steering_actuator.caster_min_angle_rad/caster_max_angle_rad",
            "steering_actuator.caster_min_angle_rad",
            self.caster_min_angle_rad,
            "steering_actuator.caster_max_angle_rad",
            self.caster_max_angle_rad,
        )?;
        crate::limits::STEERING_CASTER_MIN_ANGLE_RAD.check(self.caster_min_angle_rad)?;
        crate::limits::STEERING_CASTER_MAX_ANGLE_RAD.check(self.caster_max_angle_rad)
    }

    /// The travel `(min, max)` in rad that applies in `mode` (caster travel when castering).
    pub fn travel_rad(&self, mode: ActuatorMode) -> (f64, f64) {
        match mode {
            ActuatorMode::FreeCaster => (self.caster_min_angle_rad, self.caster_max_angle_rad),
            _ => (self.min_angle_rad, self.max_angle_rad),
        }
    }

    /// The command clamped to the steering travel; a non-finite command maps to 0 (centre).
    pub fn clamp_command(&self, command_rad: f64) -> f64 {
        clamp(
            finite_or(command_rad, 0.0),
            self.min_angle_rad,
            self.max_angle_rad,
        )
    }
}

/// State of the steering actuator. Implements `Add` and `Mul<f64>` for the vehicle's integrator;
/// the derivative returned by [`steering_derivative`] has the same type.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SteeringActuatorState {
    /// Nose-wheel steering angle δn, rad (positive = wheel turned right). In a derivative: rad/s.
    pub angle_rad: f64,
    /// Steering rate δ̇n, rad/s. In a derivative: rad/s².
    pub rate_rad_s: f64,
}

impl Add for SteeringActuatorState {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self {
            angle_rad: self.angle_rad + rhs.angle_rad,
            rate_rad_s: self.rate_rad_s + rhs.rate_rad_s,
        }
    }
}

impl Mul<f64> for SteeringActuatorState {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            angle_rad: self.angle_rad * k,
            rate_rad_s: self.rate_rad_s * k,
        }
    }
}

/// What the steering actuator is doing: healthy, or one of its failure modes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum ActuatorMode {
    /// Healthy: follows the command through its second-order, rate- and travel-limited loop.
    Normal,
    /// Jammed: the angle is frozen at `angle_rad` (clamped to the travel).
    Jammed {
        /// The frozen angle, rad.
        angle_rad: f64,
    },
    /// Runaway: the motor drives at `rate_rad_s` (signed, bounded by the rate limit) to the
    /// hard-over stop in that direction.
    Runaway {
        /// Runaway rate, rad/s (positive = toward the right stop).
        rate_rad_s: f64,
    },
    /// Free castering: the declutched wheel trails to the caster angle the vehicle supplies.
    FreeCaster,
}

/// Zeroes a rate that would push `angle` through a stop of `[lo, hi]`.
fn stop_rate(angle: f64, rate: f64, lo: f64, hi: f64) -> f64 {
    if (angle >= hi && rate > 0.0) || (angle <= lo && rate < 0.0) {
        0.0
    } else {
        rate
    }
}

/// Time derivative of the steering actuator state (pure).
///
/// `command_rad` is the controller's command (held between samples); `caster_angle_rad` is the
/// angle a free-castering wheel would trail to (supplied by the vehicle model; used only in
/// [`ActuatorMode::FreeCaster`]). Non-finite commands are treated as 0 (centre), a non-finite
/// caster angle as the current angle. Apply [`project_steering`] after each integration step.
///
/// ```
/// use rollout_control::{steering_derivative, ActuatorMode, SteeringActuatorParams, SteeringActuatorState};
/// let p = SteeringActuatorParams::reference();
/// let d = steering_derivative(&p, &SteeringActuatorState::default(), 0.01, ActuatorMode::Normal, 0.0);
/// // at rest, the acceleration is ωn²·u
/// assert!((d.rate_rad_s - p.natural_frequency_rad_s.powi(2) * 0.01).abs() < 1e-9);
/// ```
pub fn steering_derivative(
    p: &SteeringActuatorParams,
    s: &SteeringActuatorState,
    command_rad: f64,
    mode: ActuatorMode,
    caster_angle_rad: f64,
) -> SteeringActuatorState {
    let (lo, hi) = p.travel_rad(mode);
    let r_max = p.rate_limit_rad_s;
    match mode {
        ActuatorMode::Normal => {
            let u = p.clamp_command(command_rad);
            let wn = p.natural_frequency_rad_s;
            let rate = clamp(s.rate_rad_s, -r_max, r_max);
            let mut accel = wn * wn * (u - s.angle_rad) - 2.0 * p.damping_ratio * wn * rate;
            if (s.rate_rad_s >= r_max && accel > 0.0) || (s.rate_rad_s <= -r_max && accel < 0.0) {
                accel = 0.0;
            }
            SteeringActuatorState {
                angle_rad: stop_rate(s.angle_rad, rate, lo, hi),
                rate_rad_s: accel,
            }
        }
        ActuatorMode::Jammed { .. } => SteeringActuatorState::default(),
        ActuatorMode::Runaway { rate_rad_s } => {
            let rate = clamp(finite_or(rate_rad_s, 0.0), -r_max, r_max);
            SteeringActuatorState {
                angle_rad: stop_rate(s.angle_rad, rate, lo, hi),
                rate_rad_s: 0.0,
            }
        }
        ActuatorMode::FreeCaster => {
            let tau = p.caster_time_constant_s;
            let target = clamp(finite_or(caster_angle_rad, s.angle_rad), lo, hi);
            let d_angle = stop_rate(s.angle_rad, (target - s.angle_rad) / tau, lo, hi);
            SteeringActuatorState {
                angle_rad: d_angle,
                rate_rad_s: (d_angle - s.rate_rad_s) / tau,
            }
        }
    }
}

/// Applies the actuator's limits after an integration step (pure).
///
/// Normal and runaway: rate clamped to `±rate_limit_rad_s`, angle clamped to the travel, an
/// outward rate at a stop zeroed (runaway: the rate is set to the runaway rate). Jammed: angle
/// set to the jam angle (clamped to the travel), rate 0. Free caster: angle clamped to the
/// caster travel. Non-finite state components are reset to 0.
///
/// ```
/// use rollout_control::{project_steering, ActuatorMode, SteeringActuatorParams, SteeringActuatorState};
/// let p = SteeringActuatorParams::reference();
/// let s = SteeringActuatorState { angle_rad: 1.0, rate_rad_s: 5.0 };
/// let s = project_steering(&p, s, ActuatorMode::Normal);
/// assert_eq!(s.angle_rad.to_bits(), p.max_angle_rad.to_bits());
/// assert_eq!(s.rate_rad_s.to_bits(), 0f64.to_bits());
/// ```
pub fn project_steering(
    p: &SteeringActuatorParams,
    s: SteeringActuatorState,
    mode: ActuatorMode,
) -> SteeringActuatorState {
    let (lo, hi) = p.travel_rad(mode);
    let r_max = p.rate_limit_rad_s;
    let raw_angle = finite_or(s.angle_rad, 0.0);
    let angle = clamp(raw_angle, lo, hi);
    match mode {
        ActuatorMode::Normal => SteeringActuatorState {
            angle_rad: angle,
            rate_rad_s: stop_rate(
                angle,
                clamp(finite_or(s.rate_rad_s, 0.0), -r_max, r_max),
                lo,
                hi,
            ),
        },
        ActuatorMode::Jammed { angle_rad } => SteeringActuatorState {
            angle_rad: clamp(finite_or(angle_rad, raw_angle), lo, hi),
            rate_rad_s: 0.0,
        },
        ActuatorMode::Runaway { rate_rad_s } => SteeringActuatorState {
            angle_rad: angle,
            rate_rad_s: stop_rate(
                angle,
                clamp(finite_or(rate_rad_s, 0.0), -r_max, r_max),
                lo,
                hi,
            ),
        },
        ActuatorMode::FreeCaster => SteeringActuatorState {
            angle_rad: angle,
            rate_rad_s: stop_rate(angle, finite_or(s.rate_rad_s, 0.0), lo, hi),
        },
    }
}

/// Number of RK4 substeps for an update over `dt_s` whose fastest time scale is `time_scale_s`.
fn substeps(dt_s: f64, time_scale_s: f64) -> usize {
    let n = (dt_s / (SUBSTEP_FRACTION * time_scale_s)).ceil();
    if n.is_finite() && n >= 1.0 {
        (n as usize).min(MAX_SUBSTEPS)
    } else {
        1
    }
}

/// One classical RK4 step of `f` over `h`.
fn rk4<S, F>(s: S, h: f64, f: F) -> S
where
    S: Copy + Add<Output = S> + Mul<f64, Output = S>,
    F: Fn(&S) -> S,
{
    let k1 = f(&s);
    let k2 = f(&(s + k1 * (0.5 * h)));
    let k3 = f(&(s + k2 * (0.5 * h)));
    let k4 = f(&(s + k3 * h));
    s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
}

/// Discrete update of the steering actuator over `dt_s` with a held command: RK4 substeps of at
/// most [`SUBSTEP_FRACTION`] of the fastest time scale, each followed by [`project_steering`].
/// A non-positive or non-finite `dt_s` only projects the state.
///
/// ```
/// use rollout_control::{step_steering, ActuatorMode, SteeringActuatorParams, SteeringActuatorState};
/// let p = SteeringActuatorParams::reference();
/// let mut s = SteeringActuatorState::default();
/// for _ in 0..1000 {
///     s = step_steering(&p, s, 0.05, ActuatorMode::Normal, 0.0, 1e-3);
/// }
/// assert!((s.angle_rad - 0.05).abs() < 1e-6); // settled on the command after 1 s
/// ```
pub fn step_steering(
    p: &SteeringActuatorParams,
    s: SteeringActuatorState,
    command_rad: f64,
    mode: ActuatorMode,
    caster_angle_rad: f64,
    dt_s: f64,
) -> SteeringActuatorState {
    let mut s = project_steering(p, s, mode);
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return s;
    }
    let scale = (1.0 / p.natural_frequency_rad_s).min(p.caster_time_constant_s);
    let n = substeps(dt_s, scale);
    let h = dt_s / n as f64;
    for _ in 0..n {
        s = rk4(s, h, |x| {
            steering_derivative(p, x, command_rad, mode, caster_angle_rad)
        });
        s = project_steering(p, s, mode);
    }
    s
}

/// Parameters of the rudder actuator (docs/model.md §8, §5).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RudderActuatorParams {
    /// First-order time constant τr, s. Default 0.05 s \[E\].
    pub time_constant_s: f64,
    /// Lower travel limit, rad. Default −10° \[T\].
    pub min_angle_rad: f64,
    /// Upper travel limit, rad. Default +10° \[T\].
    pub max_angle_rad: f64,
}

impl RudderActuatorParams {
    /// The reference rudder actuator: τ = 0.05 s \[E\], ±10° \[T\].
    ///
    /// ```
    /// use rollout_control::RudderActuatorParams;
    /// let p = RudderActuatorParams::reference();
    /// assert!(p.validate().is_ok());
    /// assert!((p.time_constant_s - 0.05).abs() < 1e-15);
    /// ```
    pub fn reference() -> Self {
        Self {
            time_constant_s: 0.05,
            min_angle_rad: -(10f64.to_radians()),
            max_angle_rad: 10f64.to_radians(),
        }
    }

    /// Checks every field: positive finite time constant, ordered limits that contain 0.
    pub fn validate(&self) -> Result<(), ControlError> {
        crate::limits::RUDDER_TIME_CONSTANT_S.check(self.time_constant_s)?;
        error::ordered_about_zero(
            "rudder_actuator.min_angle_rad/max_angle_rad",
            "rudder_actuator.min_angle_rad",
            self.min_angle_rad,
            "rudder_actuator.max_angle_rad",
            self.max_angle_rad,
        )?;
        crate::limits::RUDDER_MIN_ANGLE_RAD.check(self.min_angle_rad)?;
        crate::limits::RUDDER_MAX_ANGLE_RAD.check(self.max_angle_rad)
    }

    /// The command clamped to the rudder travel; a non-finite command maps to 0 (neutral).
    pub fn clamp_command(&self, command_rad: f64) -> f64 {
        clamp(
            finite_or(command_rad, 0.0),
            self.min_angle_rad,
            self.max_angle_rad,
        )
    }
}

/// State of the rudder actuator. Implements `Add` and `Mul<f64>` for the vehicle's integrator.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RudderActuatorState {
    /// Rudder deflection δr, rad (Stengel's convention: positive gives a nose-left moment).
    /// In a derivative: rad/s.
    pub angle_rad: f64,
}

impl Add for RudderActuatorState {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self {
            angle_rad: self.angle_rad + rhs.angle_rad,
        }
    }
}

impl Mul<f64> for RudderActuatorState {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            angle_rad: self.angle_rad * k,
        }
    }
}

/// Time derivative of the rudder actuator (pure): `(sat(u) − δr)/τr`; non-finite command → 0.
///
/// ```
/// use rollout_control::{rudder_derivative, RudderActuatorParams, RudderActuatorState};
/// let p = RudderActuatorParams::reference();
/// let d = rudder_derivative(&p, &RudderActuatorState::default(), 0.1);
/// assert!((d.angle_rad - 0.1 / 0.05).abs() < 1e-12);
/// ```
pub fn rudder_derivative(
    p: &RudderActuatorParams,
    s: &RudderActuatorState,
    command_rad: f64,
) -> RudderActuatorState {
    RudderActuatorState {
        angle_rad: (p.clamp_command(command_rad) - s.angle_rad) / p.time_constant_s,
    }
}

/// Clamps the rudder angle to its travel after an integration step (non-finite → 0).
pub fn project_rudder(p: &RudderActuatorParams, s: RudderActuatorState) -> RudderActuatorState {
    RudderActuatorState {
        angle_rad: clamp(
            finite_or(s.angle_rad, 0.0),
            p.min_angle_rad,
            p.max_angle_rad,
        ),
    }
}

/// Discrete update of the rudder actuator over `dt_s` (RK4 substeps + [`project_rudder`]).
/// A non-positive or non-finite `dt_s` only projects the state.
pub fn step_rudder(
    p: &RudderActuatorParams,
    s: RudderActuatorState,
    command_rad: f64,
    dt_s: f64,
) -> RudderActuatorState {
    let mut s = project_rudder(p, s);
    if !(dt_s.is_finite() && dt_s > 0.0) {
        return s;
    }
    let n = substeps(dt_s, p.time_constant_s);
    let h = dt_s / n as f64;
    for _ in 0..n {
        s = rk4(s, h, |x| rudder_derivative(p, x, command_rad));
        s = project_rudder(p, s);
    }
    s
}

/// The reference steering actuator, [`SteeringActuatorParams::reference`] (so a scenario file names only the fields it changes).
impl Default for SteeringActuatorParams {
    fn default() -> Self {
        Self::reference()
    }
}

/// The reference rudder actuator, [`RudderActuatorParams::reference`] (so a scenario file names only the fields it changes).
impl Default for RudderActuatorParams {
    fn default() -> Self {
        Self::reference()
    }
}
