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
}

/// `Ok` if `value` is finite and `> 0`.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), BrakeError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(BrakeError::NotPositive { name, value })
    }
}
