//! Typed errors of `rollout-phm`: every variant carries the offending data.

use thiserror::Error;

/// Everything that can be wrong with the input of the PHM model or of a prognosis.
///
/// Each variant carries the data needed to fix the input (parameter name, value, allowed range,
/// channel, sample index, condition name). Nothing in this crate panics on bad input.
#[derive(Clone, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum PhmError {
    /// A scalar parameter or argument is outside its allowed range (or not finite).
    #[error("{name} = {value} is outside the allowed range [{min}, {max}]", value = num(.value), min = num(.min), max = num(.max))]
    OutOfRange {
        /// Parameter or argument name.
        name: &'static str,
        /// Offending value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A parameter or argument that must be finite and strictly positive is not.
    #[error("{name} = {value} must be finite and > 0", value = num(.value))]
    NotPositive {
        /// Parameter or argument name.
        name: &'static str,
        /// Offending value.
        value: f64,
    },
    /// A record channel does not have one sample per ground-speed sample.
    #[error("channel `{channel}` of tire `{tire}` has {len} samples, expected {expected} (the ground-speed length)")]
    LengthMismatch {
        /// Tire name.
        tire: String,
        /// Channel name.
        channel: &'static str,
        /// Its length.
        len: usize,
        /// The ground-speed length.
        expected: usize,
    },
    /// A record sample is not finite or is negative.
    #[error("channel `{channel}` of `{tire}` sample {index} = {value}: samples must be finite and ≥ 0", value = num(.value))]
    InvalidSample {
        /// Tire name (`aircraft` for the ground speed).
        tire: String,
        /// Channel name.
        channel: &'static str,
        /// Sample index.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A sample of a directional signal (heading, GNSS velocity, yaw rate, lateral
    /// acceleration, nose-wheel angle) is not finite.
    #[error("directional signal `{signal}` sample {index} = {value}: samples must be finite")]
    InvalidSignal {
        /// Signal name.
        signal: &'static str,
        /// Sample index.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// A directional signal has no sample.
    #[error("directional signal `{signal}` has no sample")]
    EmptySignal {
        /// Signal name.
        signal: &'static str,
    },
    /// A landing record is too short to integrate over.
    #[error("a landing record needs at least {min} samples, got {len}")]
    TooFewSamples {
        /// Number of samples in the record.
        len: usize,
        /// Minimum number of samples.
        min: usize,
    },
    /// A landing record has no tire channel.
    #[error("the landing record has no tire channel")]
    NoTires,
    /// The shares of a landing-condition mix do not sum to 1.
    #[error("the mix shares sum to {sum}, expected 1 within {tolerance}", sum = num(.sum), tolerance = num(.tolerance))]
    SharesDoNotSumToOne {
        /// Sum of the shares.
        sum: f64,
        /// Allowed deviation from 1.
        tolerance: f64,
    },
    /// A share of a mix is negative or not finite.
    #[error("the share of `{condition}` is {share}; shares must be finite and ≥ 0", share = num(.share))]
    NegativeShare {
        /// Condition name.
        condition: String,
        /// Offending share.
        share: f64,
    },
    /// A landing-condition name that does not parse.
    #[error("unknown landing condition `{name}`: expected <dry|wet>-<calm|bump|constant>[-steering-failure], e.g. `dry-calm`")]
    UnknownCondition {
        /// The name given.
        name: String,
    },
    /// A condition appears twice in a mix or in a wear table.
    #[error("condition `{condition}` appears more than once in the {context}")]
    DuplicateCondition {
        /// Condition name.
        condition: String,
        /// `mix` or `wear table`.
        context: &'static str,
    },
    /// A mix names a condition for which no per-landing wear is given.
    #[error("the mix names `{condition}` but the wear table has no entry for it")]
    MissingWear {
        /// Condition name.
        condition: String,
    },
    /// A mix with no condition.
    #[error("the landing-condition mix is empty")]
    EmptyMix,
    /// A per-landing wear distribution is invalid.
    #[error("per-landing wear of `{condition}`: {field} = {value} must be finite and ≥ 0 (and samples non-empty)", value = num(.value))]
    InvalidWear {
        /// Condition name.
        condition: String,
        /// Offending field.
        field: &'static str,
        /// Offending value (NaN for an empty sample list).
        value: f64,
    },
    /// The critical (removal) volume is not a finite positive number.
    #[error("critical volume = {value} m³ must be finite and > 0", value = num(.value))]
    NonPositiveCriticalVolume {
        /// Offending value.
        value: f64,
    },
    /// The expected wear per landing of the mix is zero: the RUL would be infinite.
    #[error("the expected wear per landing of the mix is {value} m³; it must be > 0 for a finite RUL", value = num(.value))]
    NoWear {
        /// Expected wear per landing.
        value: f64,
    },
    /// A Monte Carlo landing sequence did not reach the critical volume within the horizon.
    #[error("Monte Carlo sample {sample} had not reached the critical volume after {max_landings} landings")]
    HorizonExceeded {
        /// Sample index.
        sample: usize,
        /// The landing horizon.
        max_landings: u64,
    },
    /// The predictions given to a prognostic metric are unusable.
    #[error("prognostic metric input: {reason} (prediction {index})")]
    InvalidPredictions {
        /// What is wrong.
        reason: &'static str,
        /// Index of the offending prediction (0 if the list is empty).
        index: usize,
    },
}

/// Checks that `value` is finite and in `[min, max]`.
pub(crate) fn check_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), PhmError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        Err(PhmError::OutOfRange {
            name,
            value,
            min,
            max,
        })
    }
}

/// Checks that `value` is finite and strictly positive.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<(), PhmError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(PhmError::NotPositive { name, value })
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
