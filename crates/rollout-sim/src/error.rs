//! Error types: scenario errors (parse and validation, naming the field path) and run errors.

use thiserror::Error;

/// A scenario that cannot be used: a RON syntax or type error, or a value out of range.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ScenarioError {
    /// The RON text could not be parsed into a scenario (syntax error, unknown field, wrong
    /// type); `message` names the field where serde knows it.
    #[error("scenario line {line}, column {column}: {message}")]
    Parse {
        /// 1-based line of the error in the RON text.
        line: usize,
        /// 1-based column of the error in the RON text.
        column: usize,
        /// What is wrong (from the RON parser).
        message: String,
    },
    /// A numeric field is outside its allowed range.
    #[error("{path} = {value} is out of range (allowed {min} to {max})")]
    OutOfRange {
        /// Field path in the scenario, e.g. `gust.amplitude_m_s`.
        path: String,
        /// The rejected value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A field is inconsistent with another one, or a component crate rejected its parameters.
    #[error("{path}: {message}")]
    Invalid {
        /// Field path in the scenario, e.g. `integrator.controller_rate_hz`.
        path: String,
        /// What is wrong.
        message: String,
    },
}

impl ScenarioError {
    /// An [`OutOfRange`](Self::OutOfRange) error.
    pub fn out_of_range(path: impl Into<String>, value: f64, min: f64, max: f64) -> Self {
        Self::OutOfRange {
            path: path.into(),
            value,
            min,
            max,
        }
    }

    /// An [`Invalid`](Self::Invalid) error.
    pub fn invalid(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self::Invalid {
            path: path.into(),
            message: message.into(),
        }
    }

    /// The field path the error is about (`None` for a parse error, whose message names it).
    pub fn path(&self) -> Option<&str> {
        match self {
            Self::Parse { .. } => None,
            Self::OutOfRange { path, .. } | Self::Invalid { path, .. } => Some(path),
        }
    }
}

/// Checks `min ≤ value ≤ max` (and finiteness), naming the field path on failure.
pub(crate) fn check_range(path: &str, value: f64, min: f64, max: f64) -> Result<(), ScenarioError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(ScenarioError::out_of_range(path, value, min, max))
    }
}

/// Checks `min < value ≤ max` (strictly positive style lower bound).
pub(crate) fn check_range_open_min(
    path: &str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), ScenarioError> {
    if value.is_finite() && value > min && value <= max {
        Ok(())
    } else {
        Err(ScenarioError::out_of_range(path, value, min, max))
    }
}

/// A simulation that could not be completed.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SimError {
    /// The scenario is invalid (checked before anything is simulated).
    #[error("invalid scenario: {0}")]
    Scenario(#[from] ScenarioError),
    /// The state became non-finite (numerical blow-up).
    #[error("numerical blow-up at t = {time_s:.4} s: the {subsystem} state is not finite")]
    NonFinite {
        /// Simulated time of the first non-finite state, s.
        time_s: f64,
        /// Which part of the state: `rigid body`, `nose gear leg`, `left main wheel`, ...
        subsystem: &'static str,
    },
    /// The energy audit did not close: the mechanical energy lost differs from the work
    /// ledger (dissipations, aerodynamic and thrust work) by more than the allowed fraction
    /// of the initial energy (docs/model.md §9.1: 1 %). The run is not a result.
    #[error(
        "energy audit failed at t = {time_s:.4} s: the energy books do not close, residual {residual_j:.1} J \
         is {:.2} % of the initial energy {initial_energy_j:.1} J (allowed {:.2} %)",
        100.0 * residual_j.abs() / initial_energy_j.abs().max(f64::MIN_POSITIVE),
        100.0 * allowed_fraction
    )]
    EnergyAudit {
        /// Simulated time at which the residual first exceeded the limit, s.
        time_s: f64,
        /// Energy-balance residual (see `Work::residual_j`), J.
        residual_j: f64,
        /// Mechanical energy at touchdown, J.
        initial_energy_j: f64,
        /// The allowed |residual| as a fraction of the initial energy.
        allowed_fraction: f64,
    },
}

impl SimError {
    /// The subsystem the error is about: the state part for a blow-up, `energy audit` for the
    /// audit, `scenario` for an invalid scenario.
    pub fn subsystem(&self) -> &'static str {
        match self {
            Self::Scenario(_) => "scenario",
            Self::NonFinite { subsystem, .. } => subsystem,
            Self::EnergyAudit { .. } => "energy audit",
        }
    }

    /// Simulated time of the failure, s (`None` for an invalid scenario).
    pub fn time_s(&self) -> Option<f64> {
        match self {
            Self::Scenario(_) => None,
            Self::NonFinite { time_s, .. } | Self::EnergyAudit { time_s, .. } => Some(*time_s),
        }
    }
}
