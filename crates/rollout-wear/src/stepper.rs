//! A convenience stepper for standalone users and tests: advances a tread state over a
//! sampled contact history with RK4 sub-steps, tracking peaks. The simulator does not need it
//! (it integrates [`crate::rates`] in its own RK4).

use crate::error::{check_range, WearError};
use crate::health::{PeakTracker, TireHealth};
use crate::model::rates;
use crate::params::TreadParams;
use crate::sample::ContactSample;
use crate::state::TreadState;

/// Largest RK4 sub-step the stepper takes, whatever the stability bound allows \[s\]: at
/// 0.25 ms the RK4 truncation of the stored heat stays below ~1e-8 of the heat turned over.
pub const MAX_SUBSTEP_S: f64 = 2.5e-4;

/// One classical RK4 step of length `h_s` with the sample held constant (zero-order hold).
///
/// ```
/// use rollout_wear::{rk4_step, ContactSample, TreadParams, TreadState};
/// let p = TreadParams::reference_main();
/// let c = ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15);
/// let s = rk4_step(&p, &TreadState::initial(288.15), &c, 1e-3);
/// // 1 ms of 18.5 kW of friction power.
/// assert!((s.friction_work_j - 18.525).abs() < 1e-9);
/// ```
pub fn rk4_step(p: &TreadParams, s: &TreadState, c: &ContactSample, h_s: f64) -> TreadState {
    let k1 = rates(p, s, c);
    let k2 = rates(p, &(*s + k1 * (h_s / 2.0)), c);
    let k3 = rates(p, &(*s + k2 * (h_s / 2.0)), c);
    let k4 = rates(p, &(*s + k3 * h_s), c);
    *s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h_s / 6.0)
}

/// A tread state with its parameters, clock and peak tracker, advanced sample by sample.
#[derive(Clone, Debug, PartialEq)]
pub struct TreadModel {
    params: TreadParams,
    state: TreadState,
    peaks: PeakTracker,
    time_s: f64,
}

impl TreadModel {
    /// A new, cold tread at `ambient_k` with validated parameters.
    ///
    /// ```
    /// use rollout_wear::{ContactSample, TreadModel, TreadParams};
    /// let mut m = TreadModel::new(TreadParams::reference_main(), 288.15).unwrap();
    /// let c = ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15);
    /// for _ in 0..100 {
    ///     m.advance(&c, 0.01).unwrap();
    /// }
    /// assert!((m.time_s() - 1.0).abs() < 1e-9);
    /// assert!(m.peaks().surface_k > 288.15);
    /// ```
    pub fn new(params: TreadParams, ambient_k: f64) -> Result<Self, WearError> {
        check_range(
            "ambient_k",
            ambient_k,
            crate::sample::AMBIENT_MIN_K,
            crate::sample::AMBIENT_MAX_K,
        )?;
        Self::with_state(params, TreadState::initial(ambient_k))
    }

    /// A tread starting from a given state (e.g. the worn tire of the previous landing,
    /// [`TreadState::next_landing`]).
    pub fn with_state(params: TreadParams, state: TreadState) -> Result<Self, WearError> {
        params.validate()?;
        if !state.is_finite() {
            return Err(WearError::NotFinite {
                name: "state",
                value: f64::NAN,
            });
        }
        check_range("state.worn_volume_m3", state.worn_volume_m3, 0.0, f64::MAX)?;
        check_range(
            "state.flat_spot_depth_m",
            state.flat_spot_depth_m,
            0.0,
            f64::MAX,
        )?;
        check_range("state.heated_fraction", state.heated_fraction, 0.0, 1.0)?;
        check_range("state.contact_time_s", state.contact_time_s, 0.0, f64::MAX)?;
        Ok(Self {
            peaks: PeakTracker::new(&state),
            params,
            state,
            time_s: 0.0,
        })
    }

    /// Advances by `dt_s` with `sample` held constant, in RK4 sub-steps no longer than
    /// [`MAX_SUBSTEP_S`] nor the model's stability bound; peaks are tracked at every sub-step.
    pub fn advance(&mut self, sample: &ContactSample, dt_s: f64) -> Result<&TreadState, WearError> {
        sample.validate()?;
        check_range("dt_s", dt_s, 0.0, f64::MAX)?;
        let h_max = MAX_SUBSTEP_S.min(self.params.stable_step_s(sample.rolling_speed_m_s));
        // Non-negative and finite by the checks above; the cast saturates.
        let n = (dt_s / h_max).ceil().max(1.0) as u64;
        let h = dt_s / n as f64;
        for _ in 0..n {
            self.state = rk4_step(&self.params, &self.state, sample, h);
            self.peaks.update(&self.state);
        }
        self.time_s += dt_s;
        Ok(&self.state)
    }

    /// The current state.
    pub fn state(&self) -> &TreadState {
        &self.state
    }

    /// The parameters.
    pub fn params(&self) -> &TreadParams {
        &self.params
    }

    /// Peak temperatures since the start.
    pub fn peaks(&self) -> &PeakTracker {
        &self.peaks
    }

    /// Time advanced since the start \[s\].
    pub fn time_s(&self) -> f64 {
        self.time_s
    }

    /// Health summary of the tire now.
    pub fn health(&self) -> TireHealth {
        TireHealth::new(&self.params, &self.state, &self.peaks)
    }
}
