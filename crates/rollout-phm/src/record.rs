//! Landing records: the per-landing aircraft signals the on-board PHM model reads.
//!
//! A record is what an aircraft's data recorder could deliver for one landing: ground speed,
//! and per tire its wheel speed, brake pressure and normal-load estimate, all sampled at one
//! fixed interval, plus the runway condition reported for the landing. It is a plain serde type
//! so it can be filled from real flight data as well as from the simulator.

use serde::{Deserialize, Serialize};

use crate::error::PhmError;

/// Runway surface condition reported for a landing (selects the reduced friction curve).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum RunwayCondition {
    /// Dry runway (thesis dry Magic-Formula curve).
    Dry,
    /// Wet runway (thesis wet Magic-Formula curve).
    Wet,
}

impl RunwayCondition {
    /// Lower-case name used in condition names (`dry`, `wet`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Dry => "dry",
            Self::Wet => "wet",
        }
    }
}

/// The signals of one landing, sampled at a fixed interval.
///
/// Sample `i` of every channel is taken at time `i · sample_interval_s` from the start of the
/// record; the record should start before touchdown (wheel not yet turning, load zero) so that
/// the spin-up is captured. **Sampling requirement:** the touchdown spin-up takes the wheel from
/// rest to rolling speed in a few tens of milliseconds and is a large share of a landing's
/// friction work, so the interval must resolve it: ≈ 1 ms (1 kHz) around touchdown. A coarser
/// interval (e.g. 10 ms) is fine for the braked roll but under-resolves the spin-up (the error
/// is that of the trapezoidal rule over a few samples).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LandingRecord {
    /// Runway condition of this landing.
    pub runway: RunwayCondition,
    /// Fixed sample interval of every channel, s (> 0). Needs ≈ 1e-3 s around touchdown.
    pub sample_interval_s: f64,
    /// Aircraft ground speed along the runway (e.g. from the inertial/GNSS reference), m/s, ≥ 0.
    pub ground_speed_m_s: Vec<f64>,
    /// One channel set per tire; at least one.
    pub tires: Vec<TireChannel>,
}

/// The signals of one tire: wheel speed, brake pressure and normal-load estimate.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TireChannel {
    /// Tire position name (e.g. `main-left`), echoed in the estimate.
    pub name: String,
    /// Effective rolling radius Re used to turn wheel speed into a circumferential speed, m
    /// (> 0; 0.25 m main, 0.185 m nose, docs/model.md §7.2 \[S\]\[E\]).
    pub rolling_radius_m: f64,
    /// Wheel spin rate from the wheel-speed transducer, rad/s, ≥ 0.
    pub wheel_speed_rad_s: Vec<f64>,
    /// Brake pressure, Pa, ≥ 0; may be **empty** for an unbraked wheel (nose).
    pub brake_pressure_pa: Vec<f64>,
    /// Normal load on the tire (strut-pressure estimate, or the static share gated by
    /// weight-on-wheels), N, ≥ 0.
    pub normal_load_n: Vec<f64>,
}

/// Minimum number of samples of a record (one trapezoidal interval).
pub const MIN_RECORD_SAMPLES: usize = 2;

/// Name used for the aircraft-level channels in errors.
const AIRCRAFT: &str = "aircraft";

fn check_samples(tire: &str, channel: &'static str, values: &[f64]) -> Result<(), PhmError> {
    match values
        .iter()
        .enumerate()
        .find(|(_, v)| !(v.is_finite() && **v >= 0.0))
    {
        Some((index, value)) => Err(PhmError::InvalidSample {
            tire: tire.to_owned(),
            channel,
            index,
            value: *value,
        }),
        None => Ok(()),
    }
}

fn check_length(
    tire: &str,
    channel: &'static str,
    len: usize,
    expected: usize,
) -> Result<(), PhmError> {
    if len == expected {
        Ok(())
    } else {
        Err(PhmError::LengthMismatch {
            tire: tire.to_owned(),
            channel,
            len,
            expected,
        })
    }
}

impl LandingRecord {
    /// Number of samples per channel.
    pub fn len(&self) -> usize {
        self.ground_speed_m_s.len()
    }

    /// True when the record has no sample.
    pub fn is_empty(&self) -> bool {
        self.ground_speed_m_s.is_empty()
    }

    /// Duration covered by the record, s: `(len − 1) · sample_interval_s`.
    pub fn duration_s(&self) -> f64 {
        self.len().saturating_sub(1) as f64 * self.sample_interval_s
    }

    /// Checks the record: positive finite interval, at least [`MIN_RECORD_SAMPLES`] samples,
    /// at least one tire, equal channel lengths (an empty brake channel means unbraked), finite
    /// non-negative samples and a positive rolling radius.
    pub fn validate(&self) -> Result<(), PhmError> {
        crate::error::check_positive("sample_interval_s", self.sample_interval_s)?;
        let n = self.len();
        if n < MIN_RECORD_SAMPLES {
            return Err(PhmError::TooFewSamples {
                len: n,
                min: MIN_RECORD_SAMPLES,
            });
        }
        check_samples(AIRCRAFT, "ground_speed_m_s", &self.ground_speed_m_s)?;
        if self.tires.is_empty() {
            return Err(PhmError::NoTires);
        }
        for tire in &self.tires {
            crate::error::check_positive("rolling_radius_m", tire.rolling_radius_m)?;
            let name = tire.name.as_str();
            check_length(name, "wheel_speed_rad_s", tire.wheel_speed_rad_s.len(), n)?;
            check_length(name, "normal_load_n", tire.normal_load_n.len(), n)?;
            if !tire.brake_pressure_pa.is_empty() {
                check_length(name, "brake_pressure_pa", tire.brake_pressure_pa.len(), n)?;
            }
            check_samples(name, "wheel_speed_rad_s", &tire.wheel_speed_rad_s)?;
            check_samples(name, "normal_load_n", &tire.normal_load_n)?;
            check_samples(name, "brake_pressure_pa", &tire.brake_pressure_pa)?;
        }
        Ok(())
    }
}
