//! The crate's typed error: which parameter is wrong, its value and the allowed range.

/// A parameter or input outside its allowed range.
///
/// Every variant carries the parameter's name (as written in the parameter struct) and the
/// offending value, so a caller can report it without parsing text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BrakeError {
    /// `value` must lie in the closed range `[min, max]`.
    #[error("`{name}` = {value} is outside the allowed range [{min}, {max}]")]
    OutOfRange {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// `value` must be finite and strictly positive.
    #[error("`{name}` = {value} must be finite and strictly positive")]
    NotPositive {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// `value` must lie strictly inside the open interval `(min, max)`.
    #[error("`{name}` = {value} must lie strictly between {min} and {max}")]
    OutOfOpenRange {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Lower bound (excluded).
        min: f64,
        /// Upper bound (excluded).
        max: f64,
    },
    /// The braking rig's state stopped being finite (e.g. a friction curve returned NaN).
    #[error("the braking rig's state became non-finite at t = {time_s} s")]
    NonFiniteState {
        /// Simulation time at which it was detected, s.
        time_s: f64,
    },
}

/// `Ok` if `value` is finite and `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), BrakeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(BrakeError::NotPositive { name, value })
    }
}
/// `Ok` if `min ≤ value ≤ max` (and `value` is not NaN).
pub(crate) fn in_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), BrakeError> {
    if value >= min && value <= max {
        Ok(())
    } else {
        Err(BrakeError::OutOfRange {
            name,
            value,
            min,
            max,
        })
    }
}

/// `Ok` if `value` is finite and `≥ 0`.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), BrakeError> {
    if value.is_finite() {
        in_range(name, value, 0.0, f64::INFINITY)
    } else {
        Err(BrakeError::OutOfRange {
            name,
            value,
            min: 0.0,
            max: f64::INFINITY,
        })
    }
}

/// `Ok` if `min < value < max`.
pub(crate) fn in_open_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), BrakeError> {
    if value > min && value < max {
        Ok(())
    } else {
        Err(BrakeError::OutOfOpenRange {
            name,
            value,
            min,
            max,
        })
    }
}
