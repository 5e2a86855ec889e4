//! Typed errors of the tire crate: out-of-range or non-finite inputs and parameters.

/// An input or parameter value that the tire models do not accept.
///
/// Every variant carries the parameter's name and the offending value, and the allowed range
/// where there is one, so a caller can report `load_n = -5 is outside [0, inf]` without
/// parsing text.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TireError {
    /// A value outside its allowed closed range `[min, max]`.
    #[error("{name} = {value} is outside the allowed range [{min}, {max}]")]
    OutOfRange {
        /// Name of the input or parameter (with its unit suffix, e.g. `load_n`).
        name: &'static str,
        /// The value given.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A value that must be finite but is NaN or infinite.
    #[error("{name} = {value} must be a finite number")]
    NotFinite {
        /// Name of the input or parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
}

/// Checks that `value` is finite and within `[min, max]`.
pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), TireError> {
    if !value.is_finite() {
        return Err(TireError::NotFinite { name, value });
    }
    if value < min || value > max {
        return Err(TireError::OutOfRange {
            name,
            value,
            min,
            max,
        });
    }
    Ok(())
}
