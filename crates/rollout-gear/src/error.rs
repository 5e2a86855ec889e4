//! Typed errors of the landing-gear crate: every variant names the parameter and its bound.

/// A landing-gear parameter or drop-test input is not acceptable.
///
/// `name` is the parameter's path in the parameter structs (e.g. `strut.gas_volume_m3`), so
/// the message points at the field to fix.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GearError {
    /// A value lies outside its closed allowed range `[min, max]`.
    #[error("{name} = {value} is out of range: allowed [{min}, {max}]", value = num(.value), min = num(.min), max = num(.max))]
    OutOfRange {
        /// Parameter path.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// Smallest allowed value.
        min: f64,
        /// Largest allowed value.
        max: f64,
    },
    /// A value that must be strictly positive (areas, pressures, volumes, stiffnesses, masses).
    #[error("{name} = {value} must be positive (> 0) and finite", value = num(.value))]
    NotPositive {
        /// Parameter path.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// A value that must be zero or positive (damping coefficients, sink rate).
    #[error("{name} = {value} must be non-negative (>= 0) and finite", value = num(.value))]
    Negative {
        /// Parameter path.
        name: &'static str,
        /// The rejected value.
        value: f64,
    },
    /// The gas volume collapses before full stroke: V0 must exceed A_a·s_max.
    #[error("strut.gas_volume_m3 = {gas_volume_m3} must exceed air_area_m2 * max_stroke_m = \
         {swept_volume_m3} (the gas would be compressed to zero volume before full stroke)", gas_volume_m3 = num(.gas_volume_m3), swept_volume_m3 = num(.swept_volume_m3))]
    GasVolumeCollapses {
        /// The rejected gas volume V0, m³.
        gas_volume_m3: f64,
        /// The volume swept by the air piston over the full stroke, A_a·s_max, m³.
        swept_volume_m3: f64,
    },
    /// The strut is longer than the leg: the axle would pass the attachment at full stroke.
    #[error("extended_length_m = {extended_length_m} must exceed strut.max_stroke_m = {max_stroke_m}", extended_length_m = num(.extended_length_m), max_stroke_m = num(.max_stroke_m))]
    LegShorterThanStroke {
        /// The rejected extended length, m.
        extended_length_m: f64,
        /// The strut's maximum stroke, m.
        max_stroke_m: f64,
    },
    /// A drop-test integration produced a non-finite value (numerical blow-up).
    #[error("the drop-test integration diverged at t = {time_s} s (non-finite state)", time_s = num(.time_s))]
    Diverged {
        /// Simulated time of the first non-finite state, s.
        time_s: f64,
    },
}

/// Checks `value > 0` and finite.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<(), GearError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(GearError::NotPositive { name, value })
    }
}

/// Checks `value >= 0` and finite.
pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<(), GearError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(GearError::Negative { name, value })
    }
}

/// Checks `min <= value <= max` (NaN fails).
pub(crate) fn in_range(
    name: &'static str,
    value: f64,
    min: f64,
    max: f64,
) -> Result<(), GearError> {
    if value >= min && value <= max {
        Ok(())
    } else {
        Err(GearError::OutOfRange {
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
