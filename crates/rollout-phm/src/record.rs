//! Landing records: the per-landing aircraft signals the on-board PHM model reads.
//!
//! A record is what an aircraft's data recorder could deliver for one landing: ground speed,
//! and per tire its wheel speed, brake pressure and normal-load estimate, all sampled at one
//! fixed interval, plus the runway condition reported for the landing; optionally the
//! directional signals (heading, GNSS ground velocity, yaw rate, lateral acceleration,
//! nose-wheel angle), each at its own rate ([`DirectionalChannels`]), and each tire's position
//! on the airframe ([`TirePosition`]), from which the PHM model estimates the slip angles. It is
//! a plain serde type so it can be filled from real flight data as well as from the simulator.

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
    /// Directional signals for the lateral-slip channel (`None`: no lateral slip is estimated,
    /// the tires are taken as rolling straight).
    #[serde(default)]
    pub directional: Option<DirectionalChannels>,
    /// Outside air temperature of the landing (air data computer), °C, −60–60 (`None`: the
    /// thermal model's default, ISA 15 °C).
    #[serde(default)]
    pub outside_air_temperature_c: Option<f64>,
}

/// A signal sampled at its own fixed interval from the record's t = 0 (sample `i` at
/// `i · interval_s`). Read between samples by linear interpolation, held constant beyond its
/// first and last sample.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SampledSignal {
    /// Sample interval, s (> 0).
    pub interval_s: f64,
    /// The samples (at least one, finite).
    pub values: Vec<f64>,
}

impl SampledSignal {
    /// The signal at time `t_s`: linear interpolation between samples, held at the ends
    /// (the PHM model processes a landing after it, so it may interpolate).
    ///
    /// ```
    /// let s = rollout_phm::SampledSignal { interval_s: 0.1, values: vec![0.0, 1.0] };
    /// assert!((s.at(0.025) - 0.25).abs() < 1e-12);
    /// assert_eq!(s.at(5.0), 1.0);
    /// ```
    pub fn at(&self, t_s: f64) -> f64 {
        let n = self.values.len();
        if n == 0 {
            return f64::NAN;
        }
        let h = (t_s / self.interval_s).max(0.0);
        let i = h.floor() as usize;
        if i + 1 >= n {
            return self.values[n - 1];
        }
        let f = h - i as f64;
        self.values[i] + f * (self.values[i + 1] - self.values[i])
    }

    fn validate(&self, signal: &'static str) -> Result<(), PhmError> {
        crate::error::check_positive("directional.interval_s", self.interval_s)?;
        if self.values.is_empty() {
            return Err(PhmError::EmptySignal { signal });
        }
        match self.values.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            Some((index, value)) => Err(PhmError::InvalidSignal {
                signal,
                index,
                value: *value,
            }),
            None => Ok(()),
        }
    }
}

/// The directional signals of a landing, each at its own rate (axes: the runway frame of the
/// heading reference, x along heading 0, y to the right; body axes x forward, y right; angles
/// positive nose right).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DirectionalChannels {
    /// Heading ψ relative to the runway axis (inertial/AHRS heading minus the runway's), rad.
    pub heading_rad: SampledSignal,
    /// GNSS ground velocity along the runway axis, m/s.
    pub gnss_velocity_x_m_s: SampledSignal,
    /// GNSS ground velocity across the runway axis (right positive), m/s.
    pub gnss_velocity_y_m_s: SampledSignal,
    /// Yaw rate r (body z gyro), rad/s.
    pub yaw_rate_rad_s: SampledSignal,
    /// Lateral acceleration (body y accelerometer, specific force), m/s².
    pub lateral_acceleration_m_s2: SampledSignal,
    /// Nose-wheel steering angle δ (positive turns the nose right), rad.
    pub nose_wheel_angle_rad: SampledSignal,
}

impl DirectionalChannels {
    /// Checks every signal: positive interval, at least one sample, finite samples.
    pub fn validate(&self) -> Result<(), PhmError> {
        self.heading_rad.validate("heading_rad")?;
        self.gnss_velocity_x_m_s.validate("gnss_velocity_x_m_s")?;
        self.gnss_velocity_y_m_s.validate("gnss_velocity_y_m_s")?;
        self.yaw_rate_rad_s.validate("yaw_rate_rad_s")?;
        self.lateral_acceleration_m_s2
            .validate("lateral_acceleration_m_s2")?;
        self.nose_wheel_angle_rad.validate("nose_wheel_angle_rad")
    }
}

/// Where a tire's wheel centre is on the airframe, body axes from the CG, and whether the
/// nose-wheel steering turns it — the gear geometry the lateral-slip channel needs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TirePosition {
    /// Ahead of the CG, m (main gear of the reference aircraft −0.740 \[D\], nose +4.19 \[T\]).
    pub x_m: f64,
    /// To the right of the CG, m (main gear ±1.255 \[T\], nose 0).
    pub y_m: f64,
    /// The wheel turns with the nose-wheel angle.
    pub steered: bool,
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
    /// Position of the wheel on the airframe (`None`: no lateral-slip estimate for this tire).
    #[serde(default)]
    pub position: Option<TirePosition>,
}

/// Minimum number of samples of a record (one trapezoidal interval).
pub const MIN_RECORD_SAMPLES: usize = 2;

/// Largest |coordinate| of a tire position, m \[E\] (a sanity bound: no aircraft whose gear is
/// further than 100 m from its CG).
pub const POSITION_LIMIT_M: f64 = 100.0;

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
            if let Some(p) = tire.position {
                crate::error::check_range(
                    "position.x_m",
                    p.x_m,
                    -POSITION_LIMIT_M,
                    POSITION_LIMIT_M,
                )?;
                crate::error::check_range(
                    "position.y_m",
                    p.y_m,
                    -POSITION_LIMIT_M,
                    POSITION_LIMIT_M,
                )?;
            }
        }
        if let Some(t) = self.outside_air_temperature_c {
            crate::error::check_range("outside_air_temperature_c", t, -60.0, 60.0)?;
        }
        if let Some(d) = &self.directional {
            d.validate()?;
        }
        Ok(())
    }
}
