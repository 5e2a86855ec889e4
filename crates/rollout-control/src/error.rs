//! Typed errors of `rollout-control` and the small validation helpers that produce them.

use crate::Axis;

/// Why a controller, actuator or failure configuration was rejected.
///
/// Every variant carries the offending parameter's name (its field path, e.g.
/// `"heading.kp_nm_per_rad"`) and value, so a scenario author can find the line to fix.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ControlError {
    /// A parameter is NaN or infinite.
    #[error("{name} = {value} is not finite")]
    NotFinite {
        /// Field path of the parameter.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A parameter that must be strictly positive is zero or negative.
    #[error("{name} = {value} must be strictly positive (> 0)")]
    NotPositive {
        /// Field path of the parameter.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A parameter lies outside its closed allowed range `[min, max]`.
    #[error("{name} = {value} is outside the allowed range [{min}, {max}]")]
    OutOfRange {
        /// Field path of the parameter.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A pair of limits is not ordered (`lower` must be strictly below `upper`).
    #[error("limits {name} are not ordered: lower {lower} must be below upper {upper}")]
    Unordered {
        /// Field paths of the pair, `"lower/upper"`.
        name: &'static str,
        /// The lower limit given.
        lower: f64,
        /// The upper limit given.
        upper: f64,
    },
    /// A priority order names the same axis twice (so it misses another one).
    #[error("allocation priority order lists axis {axis:?} more than once")]
    DuplicateAxis {
        /// The repeated axis.
        axis: Axis,
    },
}

/// `Ok` if `value` is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<(), ControlError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ControlError::NotFinite { name, value })
    }
}

/// `Ok` if `value` is finite and strictly positive.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), ControlError> {
    finite(name, value)?;
    if value > 0.0 {
        Ok(())
    } else {
        Err(ControlError::NotPositive { name, value })
    }
}

/// `Ok` if `value` is finite and within the closed range `[min, max]`.
pub(crate) fn in_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), ControlError> {
    finite(name, value)?;
    if (min..=max).contains(&value) {
        Ok(())
    } else {
        Err(ControlError::OutOfRange {
            name,
            value,
            min,
            max,
        })
    }
}

/// `Ok` if `value` is finite and not negative.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), ControlError> {
    in_range(name, value, 0.0, f64::INFINITY)
}

/// `Ok` if both limits are finite, `lower < upper`, and the neutral position 0 lies within
/// `[lower, upper]` (an actuator or command channel must be able to centre).
pub(crate) fn ordered_about_zero(
    name: &'static str,
    lower_name: &'static str,
    lower: f64,
    upper_name: &'static str,
    upper: f64,
) -> Result<(), ControlError> {
    finite(lower_name, lower)?;
    finite(upper_name, upper)?;
    if lower >= upper {
        return Err(ControlError::Unordered { name, lower, upper });
    }
    in_range(lower_name, lower, f64::NEG_INFINITY, 0.0)?;
    in_range(upper_name, upper, 0.0, f64::INFINITY)
}
