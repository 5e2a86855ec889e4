//! Time integration, kept apart from the models so another mode can be added beside the
//! reference without touching it.
//!
//! The reference is the classical fixed-step 4th-order Runge–Kutta method (docs/model.md §3,
//! h = 1e-4 s \[T\]): k1 = f(t, y), k2 = f(t + h/2, y + h/2·k1), k3 = f(t + h/2, y + h/2·k2),
//! k4 = f(t + h, y + h·k3), y' = y + h/6·(k1 + 2·k2 + 2·k3 + k4). The operations are always
//! done in this order, so a run is bit-for-bit reproducible. Any `Copy` state with
//! `Add` and `Mul<f64>` that implements [`OdeState`] (an empty `impl` will do) can be
//! integrated.

use crate::error::ScenarioError;
use core::ops::{Add, Mul};
use serde::{Deserialize, Serialize};

/// Reference integration step, s \[T\].
pub const REFERENCE_STEP_S: f64 = 1e-4;
/// Default controller sampling rate, Hz \[T\]\[E\] (docs/model.md §8: 1 kHz).
pub const CONTROLLER_RATE_HZ: f64 = 1000.0;

/// A state an integrator can advance: `state + derivative·h`.
///
/// The provided methods are the linear combinations the integrators form, written with the
/// state's `Add` and `Mul<f64>`; `impl OdeState for MyState {}` is all a state needs. A large
/// state may override them with fused element-wise forms (the simulator's own state does, see
/// `AircraftState`): an override must do the same operations in the same order on every
/// element, so that a run stays bit-for-bit the one the operator forms give.
///
/// ```
/// use rollout_sim::OdeState;
/// let y = 1.0_f64;
/// assert_eq!(y.plus_scaled(&2.0, 0.5), 2.0);
/// assert_eq!(y.plus_sum_scaled(&2.0, &4.0, 0.5), 4.0);
/// assert_eq!(y.plus_rk4(&1.0, &1.0, &1.0, &1.0, 0.5), 4.0);
/// ```
pub trait OdeState: Copy + Add<Output = Self> + Mul<f64, Output = Self> {
    /// `self + k·c`.
    #[inline]
    fn plus_scaled(&self, k: &Self, c: f64) -> Self {
        *self + *k * c
    }

    /// `self + (a + b)·c`.
    #[inline]
    fn plus_sum_scaled(&self, a: &Self, b: &Self, c: f64) -> Self {
        *self + (*a + *b) * c
    }

    /// `self + (k1 + 2·k2 + 2·k3 + k4)·c`, the sum taken left to right.
    #[inline]
    fn plus_rk4(&self, k1: &Self, k2: &Self, k3: &Self, k4: &Self, c: f64) -> Self {
        *self + (*k1 + *k2 * 2.0 + *k3 * 2.0 + *k4) * c
    }

    /// `*self = y + k·c`, in place ([`rk4_step_in_place`]'s stages). An override may leave
    /// untouched the elements `y` does not use (a fixed-capacity state's spare slots, which
    /// `y` never changes): the buffer started as a copy of the state.
    #[inline]
    fn set_plus_scaled(&mut self, y: &Self, k: &Self, c: f64) {
        *self = y.plus_scaled(k, c);
    }

    /// `*self = y + (a + b)·c`, in place, as [`OdeState::set_plus_scaled`] (the fast mode's
    /// sub-steps).
    #[inline]
    fn set_plus_sum_scaled(&mut self, y: &Self, a: &Self, b: &Self, c: f64) {
        *self = y.plus_sum_scaled(a, b, c);
    }

    /// `*self = y + (k1 + 2·k2 + 2·k3 + k4)·c`, in place, as [`OdeState::set_plus_scaled`].
    #[inline]
    fn set_plus_rk4(&mut self, y: &Self, k1: &Self, k2: &Self, k3: &Self, k4: &Self, c: f64) {
        *self = y.plus_rk4(k1, k2, k3, k4, c);
    }
}

impl OdeState for f64 {}

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum IntegrationMethod {
    /// Classical fixed-step RK4, the reference \[T\].
    Rk4,
    /// The fast mode (`crate::fast`, docs/integration.md): explicit Heun–Euler 2(1) pair with
    /// error-controlled sub-steps inside each controller period; `step_s` is not used.
    Fast,
}

/// Integrator and sampling settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IntegratorSettings {
    /// Method: `Rk4` (the reference) or `Fast`. Default `Rk4` \[T\].
    pub method: IntegrationMethod,
    /// Fixed step h, s. Default 1e-4 \[T\]. Allowed 1e-6–1e-3; the controller period must be
    /// a whole number of steps.
    pub step_s: f64,
    /// Sampling rate of the discrete controllers (directional control and antiskid), Hz.
    /// Default 1,000 \[T\]\[E\]. Allowed 10–100,000. Outputs are held (zero-order hold) between
    /// samples, across the RK4 stages.
    pub controller_rate_hz: f64,
}

impl Default for IntegratorSettings {
    fn default() -> Self {
        Self {
            method: IntegrationMethod::Rk4,
            step_s: REFERENCE_STEP_S,
            controller_rate_hz: CONTROLLER_RATE_HZ,
        }
    }
}

/// How many integration steps make one period of `rate_hz`, if it is a whole number (to
/// 1e-6 relative).
pub fn steps_per_period(step_s: f64, rate_hz: f64) -> Option<u64> {
    let n = 1.0 / (rate_hz * step_s);
    let k = n.round();
    if k >= 1.0 && (n - k).abs() <= 1e-6 * k {
        Some(k as u64)
    } else {
        None
    }
}

impl IntegratorSettings {
    /// The step of the run loop, s: where states are sampled, metrics taken, samples
    /// recorded and the stop detected — `step_s` in the reference mode, one controller
    /// period in the fast mode (which sub-steps inside it). A recorder rate must divide it.
    ///
    /// ```
    /// use rollout_sim::{IntegrationMethod, IntegratorSettings};
    /// let mut s = IntegratorSettings::default();
    /// assert!((s.loop_step_s() - 1e-4).abs() < 1e-15);
    /// s.method = IntegrationMethod::Fast;
    /// assert!((s.loop_step_s() - 1e-3).abs() < 1e-15);
    /// ```
    pub fn loop_step_s(&self) -> f64 {
        match self.method {
            IntegrationMethod::Rk4 => self.step_s,
            IntegrationMethod::Fast => 1.0 / self.controller_rate_hz,
        }
    }

    /// Checks the ranges and that the controller period is a whole number of steps.
    pub fn validate(&self, path: &str) -> Result<(), ScenarioError> {
        crate::limits::INTEGRATOR_STEP_S.check(path, self.step_s)?;
        crate::limits::CONTROLLER_RATE_HZ.check(path, self.controller_rate_hz)?;
        if steps_per_period(self.step_s, self.controller_rate_hz).is_none() {
            return Err(ScenarioError::invalid(
                format!("{path}.controller_rate_hz"),
                format!(
                    "the controller period 1/{} s must be a whole number of integration steps of {} s",
                    crate::error::Readable(self.controller_rate_hz),
                    crate::error::Readable(self.step_s)
                ),
            ));
        }
        Ok(())
    }
}

/// One classical RK4 step of `y' = f(t, y)` from `(t, y)` with step `h`.
///
/// `f` returns the derivative and an output of the model at that stage; the output of the
/// first stage (at `t`, `y`) is returned with the new state, so a recorder gets the model's
/// outputs at every step without an extra evaluation.
///
/// ```
/// use rollout_sim::rk4_step;
/// // y' = −y from y(0) = 1: one step of 0.1 against exp(−0.1)
/// let (y, _) = rk4_step(0.0, 1.0_f64, 0.1, |_, y: &f64| (-*y, ()));
/// assert!((y - (-0.1f64).exp()).abs() < 1e-6);
/// ```
#[inline]
pub fn rk4_step<S: OdeState, O>(
    t: f64,
    y: S,
    h: f64,
    mut f: impl FnMut(f64, &S) -> (S, O),
) -> (S, O) {
    let half = 0.5 * h;
    let (k1, out) = f(t, &y);
    let (k2, _) = f(t + half, &y.plus_scaled(&k1, half));
    let (k3, _) = f(t + half, &y.plus_scaled(&k2, half));
    let (k4, _) = f(t + h, &y.plus_scaled(&k3, h));
    let next = y.plus_rk4(&k1, &k2, &k3, &k4, h / 6.0);
    (next, out)
}

/// [`rk4_step`] with the first stage and the three others evaluated by different closures:
/// `first` gives the derivative and the model's output at (t, y), `rest` the derivative alone
/// at the other stages, so a model whose outputs cost more than its derivative (recorded
/// quantities, energy terms) pays for them once per step. The same operations in the same
/// order as [`rk4_step`]: the same state, bit for bit, when `rest` returns `first`'s
/// derivative.
///
/// ```
/// use rollout_sim::{rk4_step, rk4_step_split};
/// let f = |_: f64, y: &f64| -*y;
/// let (a, _) = rk4_step(0.0, 1.0_f64, 0.1, |t, y: &f64| (f(t, y), ()));
/// let (b, out) = rk4_step_split(0.0, 1.0_f64, 0.1, |t, y: &f64| (f(t, y), "first stage"), f);
/// assert_eq!(a.to_bits(), b.to_bits());
/// assert_eq!(out, "first stage");
/// ```
#[inline]
pub fn rk4_step_split<S: OdeState, O>(
    t: f64,
    y: S,
    h: f64,
    first: impl FnOnce(f64, &S) -> (S, O),
    mut rest: impl FnMut(f64, &S) -> S,
) -> (S, O) {
    let half = 0.5 * h;
    let (k1, out) = first(t, &y);
    let k2 = rest(t + half, &y.plus_scaled(&k1, half));
    let k3 = rest(t + half, &y.plus_scaled(&k2, half));
    let k4 = rest(t + h, &y.plus_scaled(&k3, h));
    let next = y.plus_rk4(&k1, &k2, &k3, &k4, h / 6.0);
    (next, out)
}

/// The buffers of [`rk4_step_in_place`]: the four stage derivatives, the stage state and the
/// new state. Made once per run from the initial state, so that every element a state's
/// in-place combinations leave untouched (see [`OdeState::set_plus_scaled`]) holds that
/// state's value.
#[derive(Clone, Debug)]
pub struct Rk4Stages<S> {
    k: [S; 4],
    stage: S,
    next: S,
}

impl<S: OdeState> Rk4Stages<S> {
    /// Buffers for integrating from `y`.
    pub fn new(y: &S) -> Self {
        Self {
            k: [*y; 4],
            stage: *y,
            next: *y,
        }
    }

    /// The state the last step reached.
    #[inline]
    pub fn next(&self) -> &S {
        &self.next
    }

    /// The state the last step reached, to adjust in place before it is taken.
    #[inline]
    pub fn next_mut(&mut self) -> &mut S {
        &mut self.next
    }
}

/// [`rk4_step_split`] in place: `first` and `rest` write the derivative into the buffer they
/// are given (every element the state uses), the stages and the new state are formed in
/// `stages` (the new state is [`Rk4Stages::next`]), so a large state is not copied at every
/// stage. The same operations in the same order as [`rk4_step`]: the same state, bit for bit.
///
/// ```
/// use rollout_sim::{rk4_step, rk4_step_in_place, Rk4Stages};
/// let (a, _) = rk4_step(0.0, 1.0_f64, 0.1, |_, y: &f64| (-*y, ()));
/// let mut stages = Rk4Stages::new(&1.0_f64);
/// let out = rk4_step_in_place(
///     0.0,
///     &1.0_f64,
///     0.1,
///     &mut stages,
///     |_, y: &f64, d: &mut f64| {
///         *d = -*y;
///         "first stage"
///     },
///     |_, y: &f64, d: &mut f64| *d = -*y,
/// );
/// assert_eq!(a.to_bits(), stages.next().to_bits());
/// assert_eq!(out, "first stage");
/// ```
#[inline]
pub fn rk4_step_in_place<S: OdeState, O>(
    t: f64,
    y: &S,
    h: f64,
    stages: &mut Rk4Stages<S>,
    first: impl FnOnce(f64, &S, &mut S) -> O,
    mut rest: impl FnMut(f64, &S, &mut S),
) -> O {
    let half = 0.5 * h;
    let Rk4Stages { k, stage, next } = stages;
    let [k1, k2, k3, k4] = k;
    let out = first(t, y, k1);
    stage.set_plus_scaled(y, k1, half);
    rest(t + half, stage, k2);
    stage.set_plus_scaled(y, k2, half);
    rest(t + half, stage, k3);
    stage.set_plus_scaled(y, k3, h);
    rest(t + h, stage, k4);
    next.set_plus_rk4(y, k1, k2, k3, k4, h / 6.0);
    out
}
