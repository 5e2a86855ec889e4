//! The trait's vocabulary: the contact state a tire model reads and the forces it returns.

use crate::error::check_range;
use crate::{Surface, TireError};

/// Largest slip-angle magnitude the models evaluate, rad: π/2 \[D\]. A wheel sliding fully
/// sideways has |α| = 90°; larger magnitudes (a steered wheel rolling backwards) are clamped
/// to it, so every model saturates there instead of wrapping around.
pub const MAX_SLIP_ANGLE_RAD: f64 = std::f64::consts::FRAC_PI_2;

/// Smallest and largest slip ratio, [-]: λ = −1 (wheel spinning at twice its free-rolling
/// speed, e.g. a spin-up overshoot) to λ = 1 (locked wheel) \[D\]. Models clamp to this range;
/// [`ContactInput::validate`] rejects values outside it.
pub const SLIP_RATIO_RANGE: (f64, f64) = (-1.0, 1.0);

/// Default rolling-resistance coefficient c_rr, [-]: 0.02 on every wheel \[E\] (docs/model.md §6.4).
pub const DEFAULT_ROLLING_RESISTANCE: f64 = 0.02;

/// The contact state of one tire, in the wheel frame (docs/model.md §1).
///
/// ```
/// use rollout_tire::{ContactInput, Surface};
/// let input = ContactInput {
///     load_n: 18_909.0,
///     slip_ratio: 0.05,
///     slip_angle_rad: 0.0,
///     speed_m_s: 50.0,
///     surface: Surface::dry(),
/// };
/// assert!(input.validate().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactInput {
    /// Normal load Fz, N (≥ 0; 0 = wheel in the air).
    pub load_n: f64,
    /// Slip ratio λ = (Vx − ω·Re)/Vx, [-], braking positive, in `[-1, 1]`.
    pub slip_ratio: f64,
    /// Slip angle α = atan2(Vy, |Vx|) − δ, rad. Any finite value is accepted; the models
    /// clamp its magnitude to [`MAX_SLIP_ANGLE_RAD`].
    pub slip_angle_rad: f64,
    /// Wheel-centre speed along the wheel heading, m/s (only Dugoff's friction reduction ε_r
    /// uses it; its magnitude is used).
    pub speed_m_s: f64,
    /// The runway surface.
    pub surface: Surface,
}

impl ContactInput {
    /// Checks the contact state: load finite and ≥ 0, slip ratio in `[-1, 1]`, slip angle and
    /// speed finite, surface friction in range.
    ///
    /// The models themselves never panic and return finite forces for every finite input
    /// (clamping it to these ranges); this check is for inputs that come from a user.
    pub fn validate(&self) -> Result<(), TireError> {
        check_range("load_n", self.load_n, 0.0, f64::INFINITY)?;
        check_range(
            "slip_ratio",
            self.slip_ratio,
            SLIP_RATIO_RANGE.0,
            SLIP_RATIO_RANGE.1,
        )?;
        check_range(
            "slip_angle_rad",
            self.slip_angle_rad,
            f64::NEG_INFINITY,
            f64::INFINITY,
        )?;
        check_range(
            "speed_m_s",
            self.speed_m_s,
            f64::NEG_INFINITY,
            f64::INFINITY,
        )?;
        self.surface.validate()
    }

    /// The input as the models evaluate it: load ≥ 0, λ in `[-1, 1]`, |α| ≤ π/2, |V|,
    /// friction ≥ 0; `None` if any field is not finite.
    pub(crate) fn clamped(&self) -> Option<Clamped> {
        let finite = self.load_n.is_finite()
            && self.slip_ratio.is_finite()
            && self.slip_angle_rad.is_finite()
            && self.speed_m_s.is_finite()
            && self.surface.friction.is_finite();
        finite.then(|| Clamped {
            load_n: self.load_n.max(0.0),
            slip_ratio: self
                .slip_ratio
                .clamp(SLIP_RATIO_RANGE.0, SLIP_RATIO_RANGE.1),
            slip_angle_rad: self
                .slip_angle_rad
                .clamp(-MAX_SLIP_ANGLE_RAD, MAX_SLIP_ANGLE_RAD),
            speed_m_s: self.speed_m_s.abs(),
            friction: self.surface.friction.max(0.0),
        })
    }
}

/// A contact input after clamping to the evaluated ranges.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Clamped {
    pub load_n: f64,
    pub slip_ratio: f64,
    pub slip_angle_rad: f64,
    pub speed_m_s: f64,
    pub friction: f64,
}

/// Direction of a contact velocity from the wheel heading, atan2(Vy, |Vx|) ∈ [−π/2, π/2] rad:
/// the slip angle α = atan2(Vy, |Vx|) − δ of a wheel steered by δ, whose centre moves at Vx
/// along and Vy across the heading it is steered from.
///
/// Evaluated with the crate's inlinable `atan` (within 2e-15 of libm's `atan2`, several times
/// cheaper): a simulator calls it once per tire and derivative evaluation.
///
/// ```
/// use rollout_tire::velocity_angle_rad;
/// assert!((velocity_angle_rad(1.0, -1.0) - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// assert!((velocity_angle_rad(-0.5, 50.0) - (-0.5f64).atan2(50.0)).abs() < 1e-17);
/// assert_eq!(velocity_angle_rad(0.0, 0.0), 0.0);
/// ```
#[inline]
pub fn velocity_angle_rad(lateral_m_s: f64, longitudinal_m_s: f64) -> f64 {
    let q = lateral_m_s.abs() / longitudinal_m_s.abs();
    if q.is_nan() {
        // 0/0 (at rest: 0, as atan2) or ∞/∞ (non-physical input): the library function.
        return lateral_m_s.atan2(longitudinal_m_s.abs());
    }
    crate::math::atan_nonneg(q).copysign(lateral_m_s)
}

/// Forces of one tire in the wheel frame (x along the wheel heading, y to the right).
///
/// Forces oppose the slip: braking slip (λ > 0) gives `fx_n < 0`; a positive slip angle gives
/// `fy_n < 0` (Fy = −μy(α)·Fz).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TireForces {
    /// Longitudinal slip force, N (braking < 0). Rolling resistance is NOT included.
    pub fx_n: f64,
    /// Lateral force, N.
    pub fy_n: f64,
    /// Aligning moment about the vertical axis, N·m (0 for models without one).
    pub mz_nm: f64,
    /// Magnitude ≥ 0 of the rolling-resistance force c_rr·Fz, N. The caller applies it, as a
    /// moment c_rr·Fz·Re on a spinning wheel or as a force opposing Vx.
    pub rolling_resistance_n: f64,
}

impl TireForces {
    /// All fields NaN: what the models return for a non-finite input, so that a numerical
    /// blow-up upstream stays visible instead of turning into a plausible zero force.
    pub const NAN: Self = Self {
        fx_n: f64::NAN,
        fy_n: f64::NAN,
        mz_nm: f64::NAN,
        rolling_resistance_n: f64::NAN,
    };

    /// Magnitude of the tangential (slip) force √(Fx² + Fy²), N.
    pub fn tangential_n(&self) -> f64 {
        self.fx_n.hypot(self.fy_n)
    }
}
