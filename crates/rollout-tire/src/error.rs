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
    #[error("{name} = {value} is outside the allowed range [{min}, {max}]", value = num(.value), min = num(.min), max = num(.max))]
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
    #[error("{name} = {value} must be a finite number", value = num(.value))]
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
