//! The crate's typed error: which parameter is wrong, its value and the allowed range.

/// A parameter or input outside its allowed range.
///
/// Every variant carries the parameter's name (as written in the parameter struct) and the
/// offending value, so a caller can report it without parsing text.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BrakeError {
    /// `value` must lie in the closed range `[min, max]`.
    #[error("`{name}` = {value} is outside the allowed range [{min}, {max}]", value = num(.value), min = num(.min), max = num(.max))]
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
    #[error("`{name}` = {value} must be finite and strictly positive", value = num(.value))]
    NotPositive {
        /// Parameter name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// `value` must lie strictly inside the open interval `(min, max)`.
    #[error("`{name}` = {value} must lie strictly between {min} and {max}", value = num(.value), min = num(.min), max = num(.max))]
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
    #[error("the braking rig's state became non-finite at t = {time_s} s", time_s = num(.time_s))]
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
