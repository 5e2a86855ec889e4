//! Steering failure modes, the failure schedule, and the active/stand-by reconfiguration
//! settings and modes (docs/model.md §8.1).

use serde::{Deserialize, Serialize};

use crate::actuator::ActuatorMode;
use crate::error::ControlError;

/// Tolerance on scheduled event times, s: an event scheduled at `t` counts as reached at any
/// time `≥ t − EVENT_TIME_TOLERANCE_S`, so a sampled clock built by repeated addition
/// (`t += 0.001`, rounding errors ~1e-13 s) still hits the sample the event falls on \[E\].
pub const EVENT_TIME_TOLERANCE_S: f64 = 1e-9;

/// How the nose-wheel steering actuator fails (docs/model.md §8.1 \[T\]).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum SteeringFailureMode {
    /// Jam in place: the angle is frozen where it is at the failure time (the thesis's case).
    JamInPlace,
    /// Jam at a given angle: the wheel is stuck at `angle_rad` from the failure time on (the
    /// actuator's projection puts it there at once: an instantaneous jump, e.g. a linkage
    /// failure; use [`Self::JamInPlace`] to freeze it where it is).
    JamAt {
        /// The stuck angle, rad (positive = right); must lie within the steering travel.
        angle_rad: f64,
    },
    /// Runaway / hard-over: the motor drives at `rate_rad_s` (signed; its magnitude is bounded
    /// by the actuator's rate limit) to the stop in that direction.
    Runaway {
        /// Runaway rate, rad/s (positive = toward the right stop).
        rate_rad_s: f64,
    },
    /// Free castering: the motor is declutched and the wheel trails freely.
    FreeCaster,
}

impl SteeringFailureMode {
    /// Checks the mode's own data is finite.
    pub fn validate(&self) -> Result<(), ControlError> {
        match *self {
            Self::JamAt { angle_rad } => crate::limits::FAILURE_JAM_ANGLE_RAD.check(angle_rad),
            Self::Runaway { rate_rad_s } => {
                crate::limits::FAILURE_RUNAWAY_RATE_RAD_S.check(rate_rad_s)
            }
            Self::JamInPlace | Self::FreeCaster => Ok(()),
        }
    }
}

/// When and how the steering actuator fails.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FailureSchedule {
    /// Failure time t_f, s (same clock as `Measurements::time_s`). Default 5.0 s \[E\]
    /// (docs/model.md §8.1: the constant gust is at its plateau).
    pub time_s: f64,
    /// Failure mode. Default jam in place \[T\].
    pub mode: SteeringFailureMode,
}

impl FailureSchedule {
    /// The thesis's failure: jam in place at t_f = 5.0 s (docs/model.md §8.1 \[T\]\[E\]).
    ///
    /// ```
    /// use rollout_control::{ActuatorMode, FailureSchedule};
    /// let f = FailureSchedule::reference_jam();
    /// assert_eq!(f.actuator_mode(4.9, 0.03), ActuatorMode::Normal);
    /// assert_eq!(f.actuator_mode(5.0, 0.03), ActuatorMode::Jammed { angle_rad: 0.03 });
    /// ```
    pub fn reference_jam() -> Self {
        Self {
            time_s: 5.0,
            mode: SteeringFailureMode::JamInPlace,
        }
    }

    /// Checks the failure time is finite and non-negative and the mode's data finite.
    pub fn validate(&self) -> Result<(), ControlError> {
        crate::limits::FAILURE_TIME_S.check(self.time_s)?;
        self.mode.validate()
    }

    /// True once `time_s` has reached the failure time (within [`EVENT_TIME_TOLERANCE_S`]).
    pub fn has_failed(&self, time_s: f64) -> bool {
        time_s >= self.time_s - EVENT_TIME_TOLERANCE_S
    }

    /// The actuator mode at `time_s`: [`ActuatorMode::Normal`] before the failure, the failed
    /// mode from the failure time on. `angle_at_failure_rad` is the actuator angle the vehicle
    /// recorded at the failure time (used by [`SteeringFailureMode::JamInPlace`]).
    pub fn actuator_mode(&self, time_s: f64, angle_at_failure_rad: f64) -> ActuatorMode {
        if !self.has_failed(time_s) {
            return ActuatorMode::Normal;
        }
        match self.mode {
            SteeringFailureMode::JamInPlace => ActuatorMode::Jammed {
                angle_rad: angle_at_failure_rad,
            },
            SteeringFailureMode::JamAt { angle_rad } => ActuatorMode::Jammed { angle_rad },
            SteeringFailureMode::Runaway { rate_rad_s } => ActuatorMode::Runaway { rate_rad_s },
            SteeringFailureMode::FreeCaster => ActuatorMode::FreeCaster,
        }
    }
}

/// How the stand-by differential brakes take over from a failed steering actuator.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub enum Reconfiguration {
    /// The thesis's setting: the stand-by axis becomes active a fixed latency t_l after the
    /// scheduled failure time (detection and activation lumped together).
    FixedLatency {
        /// Detection + activation latency t_l, s, ≥ 0. Thesis values {0, 0.15, 0.25, 0.5, 1.0} \[T\].
        latency_s: f64,
    },
    /// A detection monitor: the measured steering angle is compared with the angle an on-board
    /// model of the healthy actuator predicts from the issued commands; a fault is declared once
    /// the mismatch has stayed above `threshold_rad` for `confirm_s`, and the stand-by axis
    /// becomes active `switch_delay_s` later.
    Monitor {
        /// Mismatch threshold, rad, > 0. Suggested 1° \[E\].
        threshold_rad: f64,
        /// Confirmation time, s, ≥ 0. Suggested 0.05 s \[E\].
        confirm_s: f64,
        /// Switching delay after the declaration, s, ≥ 0. Suggested 0.1 s \[E\].
        switch_delay_s: f64,
    },
}

impl Reconfiguration {
    /// Fixed latency `latency_s` (the thesis's setting).
    ///
    /// ```
    /// use rollout_control::Reconfiguration;
    /// let r = Reconfiguration::fixed_latency(0.25);
    /// assert!(r.validate().is_ok());
    /// assert!(Reconfiguration::fixed_latency(-0.1).validate().is_err());
    /// ```
    pub fn fixed_latency(latency_s: f64) -> Self {
        Self::FixedLatency { latency_s }
    }

    /// A monitor with the suggested settings: threshold 1°, confirmation 0.05 s, switching
    /// delay 0.1 s \[E\] (the model-based comparison does not false-alarm on rate-limited slews).
    ///
    /// ```
    /// use rollout_control::Reconfiguration;
    /// assert!(Reconfiguration::reference_monitor().validate().is_ok());
    /// ```
    pub fn reference_monitor() -> Self {
        Self::Monitor {
            threshold_rad: 1f64.to_radians(),
            confirm_s: 0.05,
            switch_delay_s: 0.1,
        }
    }

    /// Checks: latency, confirmation and delay finite and ≥ 0; threshold finite and > 0.
    pub fn validate(&self) -> Result<(), ControlError> {
        match *self {
            Self::FixedLatency { latency_s } => crate::limits::STANDBY_LATENCY_S.check(latency_s),
            Self::Monitor {
                threshold_rad,
                confirm_s,
                switch_delay_s,
            } => {
                crate::limits::STANDBY_THRESHOLD_RAD.check(threshold_rad)?;
                crate::limits::STANDBY_CONFIRM_S.check(confirm_s)?;
                crate::limits::STANDBY_SWITCH_DELAY_S.check(switch_delay_s)
            }
        }
    }
}

/// The controller's reconfiguration mode, reported with every command.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControlMode {
    /// The configured axes are active; no fault known.
    Nominal,
    /// Monitor only: the mismatch is above the threshold and the confirmation timer runs.
    Confirming,
    /// A steering fault is known (fixed latency: the failure time has passed; monitor: the fault
    /// is declared) and the switch to the stand-by axis is pending.
    Switching,
    /// The stand-by differential brakes are active and the steering axis is dropped.
    StandbyActive,
}

/// The thesis's failure, [`FailureSchedule::reference_jam`] (so a scenario file names only the fields it changes).
impl Default for FailureSchedule {
    fn default() -> Self {
        Self::reference_jam()
    }
}
