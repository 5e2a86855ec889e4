//! Typed errors of `rollout-wear`: bad parameters and bad contact samples, with their data.

use thiserror::Error;

/// Why a parameter set, a state or a contact sample was rejected.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum WearError {
    /// A value lies outside its physically meaningful range `[min, max]`.
    #[error("`{name}` = {value} is out of range [{min}, {max}]", value = num(.value), min = num(.min), max = num(.max))]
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
    #[error("`{name}` = {value} is not finite", value = num(.value))]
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

/// A number as error messages print it: plain decimal between 1e-4 and 1e6 in magnitude,
/// scientific notation outside (`1e300`, `1e-300`, never a 301-digit decimal), `NaN`, `inf`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Readable(pub f64);

/// Magnitude from which [`Readable`] switches to scientific notation: 1e6.
pub const READABLE_SCIENTIFIC_ABOVE: f64 = 1e6;
/// Magnitude below which [`Readable`] switches to scientific notation: 1e-4.
pub const READABLE_SCIENTIFIC_BELOW: f64 = 1e-4;

impl std::fmt::Display for Readable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v.is_nan() {
            f.write_str("NaN")
        } else if v.is_infinite() {
            f.write_str(if v > 0.0 { "inf" } else { "-inf" })
        } else if v != 0.0
            && (v.abs() >= READABLE_SCIENTIFIC_ABOVE || v.abs() < READABLE_SCIENTIFIC_BELOW)
        {
            write!(f, "{v:e}")
        } else {
            write!(f, "{v}")
        }
    }
}

/// `value` wrapped for display (used by the error messages' format strings).
pub(crate) fn num(value: &f64) -> Readable {
    Readable(*value)
}
