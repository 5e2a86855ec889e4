//! Typed errors of `rollout-wear`: bad parameters and bad contact samples, with their data.

use thiserror::Error;

/// Why a parameter set, a state or a contact sample was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum WearError {
    /// A value lies outside its physically meaningful range `[min, max]`.
    #[error("`{name}` = {value} is out of range [{min}, {max}]")]
    OutOfRange {
        /// Name of the parameter or sample field.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A value is NaN or infinite.
    #[error("`{name}` = {value} is not finite")]
    NotFinite {
        /// Name of the parameter or sample field.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
}

/// Checks that `value` is finite and inside `[min, max]`.
pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), WearError> {
    if !value.is_finite() {
        return Err(WearError::NotFinite { name, value });
    }
    if value < min || value > max {
        return Err(WearError::OutOfRange {
            name,
            value,
            min,
            max,
        });
    }
    Ok(())
}

/// Checks that `value` is finite (any sign).
pub(crate) fn check_finite(name: &'static str, value: f64) -> Result<(), WearError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(WearError::NotFinite { name, value })
    }
}
