//! Discrete notch (band-stop) filter for gear-walk suppression on the slip signal.
//!
//! Continuous prototype `H(s) = (s² + ω0²)/(s² + 2ζ·ω0·s + ω0²)` (unit gain at DC and at high
//! frequency, zero gain at ω0, −3 dB width ≈ 2ζ·ω0), discretised with the bilinear
//! (Tustin) transform pre-warped at ω0 so the notch sits exactly at ω0 for any sample time:
//!
//! ```text
//! K = ω0 / tan(ω0·dt/2),  a0 = K² + 2ζω0K + ω0²
//! b0 = b2 = (K² + ω0²)/a0,  b1 = a1 = 2(ω0² − K²)/a0,  a2 = (K² − 2ζω0K + ω0²)/a0
//! y_k = b0 x_k + b1 x_{k−1} + b2 x_{k−2} − a1 y_{k−1} − a2 y_{k−2}
//! ```
//!
//! The filter starts at rest on its first input (all delays set to it: no start transient),
//! and passes the signal through unchanged when ω0 is not below the Nyquist frequency π/dt.

use crate::error::BrakeError;
use serde::{Deserialize, Serialize};

/// Gear-walk frequency, Hz (≈ 15 Hz, docs/model.md §7.1 \[E\]).
pub const REFERENCE_GEAR_WALK_FREQUENCY_HZ: f64 = 15.0;
/// Notch denominator damping ratio ζ, – (0.2 \[E\]: −3 dB width ≈ 0.4·f0 = 6 Hz, wide enough
/// for the gear-walk frequency shifting with load, narrow enough to cost only 5° of phase at
/// the nominal antiskid crossover (20 rad/s) and 21° at the worst-case one (57 rad/s); see the design note in [`crate::antiskid`]).
pub const REFERENCE_NOTCH_DAMPING_RATIO: f64 = 0.2;

/// Parameters of the gear-walk notch.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NotchParams {
    /// Notch centre frequency f0, Hz (default 15 \[E\], the gear-walk mode).
    pub frequency_hz: f64,
    /// Denominator damping ratio ζ (width), – (default 0.2 \[E\]).
    pub damping_ratio: f64,
}

impl NotchParams {
    /// The reference gear-walk notch (15 Hz, ζ = 0.2).
    pub fn reference() -> Self {
        Self {
            frequency_hz: REFERENCE_GEAR_WALK_FREQUENCY_HZ,
            damping_ratio: REFERENCE_NOTCH_DAMPING_RATIO,
        }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), BrakeError> {
        crate::limits::NOTCH_FREQUENCY_HZ.check(self.frequency_hz)?;
        crate::limits::NOTCH_DAMPING_RATIO.check(self.damping_ratio)
    }
}

/// Biquad coefficients `[b0, b1, b2, a1, a2]`, or `None` (pass-through) at or above Nyquist.
fn coefficients(p: &NotchParams, dt_s: f64) -> Option<[f64; 5]> {
    let w0 = 2.0 * std::f64::consts::PI * p.frequency_hz;
    let half = 0.5 * w0 * dt_s;
    if !(half > 0.0 && half < 0.5 * std::f64::consts::PI * 0.999) {
        return None;
    }
    let k = w0 / half.tan();
    let z = p.damping_ratio;
    let a0 = k * k + 2.0 * z * w0 * k + w0 * w0;
    let b0 = (k * k + w0 * w0) / a0;
    let b1 = 2.0 * (w0 * w0 - k * k) / a0;
    let a2 = (k * k - 2.0 * z * w0 * k + w0 * w0) / a0;
    Some([b0, b1, b0, b1, a2])
}

/// A running notch filter (state of one signal channel).
#[derive(Clone, Debug, PartialEq)]
pub struct NotchFilter {
    params: NotchParams,
    dt_s: f64,
    coeffs: Option<[f64; 5]>,
    x: [f64; 2],
    y: [f64; 2],
    started: bool,
}

impl NotchFilter {
    /// A filter at rest.
    ///
    /// ```
    /// use rollout_brakes::notch::{NotchFilter, NotchParams};
    /// let mut f = NotchFilter::new(NotchParams::reference()).unwrap();
    /// // A constant passes unchanged (unit DC gain).
    /// let y = (0..100).map(|_| f.filter(0.05, 1e-3)).last().unwrap();
    /// assert!((y - 0.05).abs() < 1e-12);
    /// ```
    pub fn new(params: NotchParams) -> Result<Self, BrakeError> {
        params.validate()?;
        Ok(Self {
            params,
            dt_s: f64::NAN,
            coeffs: None,
            x: [0.0; 2],
            y: [0.0; 2],
            started: false,
        })
    }

    /// Filters one sample `x` taken `dt_s` after the previous one (coefficients follow `dt_s`).
    pub fn filter(&mut self, x: f64, dt_s: f64) -> f64 {
        if dt_s.to_bits() != self.dt_s.to_bits() {
            self.dt_s = dt_s;
            self.coeffs = coefficients(&self.params, dt_s);
        }
        if !self.started {
            self.x = [x; 2];
            self.y = [x; 2];
            self.started = true;
        }
        let Some([b0, b1, b2, a1, a2]) = self.coeffs else {
            self.x = [x, self.x[0]];
            self.y = [x, self.y[0]];
            return x;
        };
        let y = b0 * x + b1 * self.x[0] + b2 * self.x[1] - a1 * self.y[0] - a2 * self.y[1];
        self.x = [x, self.x[0]];
        self.y = [y, self.y[0]];
        y
    }

    /// Forgets the history: the next sample restarts the filter at rest on it.
    pub fn reset(&mut self) {
        self.started = false;
    }
}

/// The reference notch, [`NotchParams::reference`] (so a scenario file names only the fields it changes).
impl Default for NotchParams {
    fn default() -> Self {
        Self::reference()
    }
}
