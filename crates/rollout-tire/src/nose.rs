//! The nose-gear cornering law: tanh saturation with a Magic-Formula load-dependent cornering
//! stiffness (docs/model.md §6.2).
//!
//! Fy = −μ·Fz·tanh(Cα(Fz)·α/(μ·Fz)), Cα(Fz) = −p1·Fz0·sin(p3·atan(Fz/(p2·Fz0))) \[T\], the MF 6.x
//! cornering-stiffness form with p1 = pKy1, p2 = pKy2, p3 = pKy4 \[S\]; μ is the runway friction
//! coefficient. The nose wheel is unbraked: Fx = 0 and only rolling resistance acts along x.
//!
//! With p3 = 2.5 the fitted stiffness peaks at 5.45 kN and falls to zero at
//! p2·Fz0·tan(π/p3) = 23.1 kN, beyond which it would turn negative (a side force pushing the
//! wheel further into the slip) — an extrapolation artefact of the fit, not tire physics. The
//! stiffness is therefore held at its value at `load_limit_n` above that load
//! (default 15.12 kN, twice the 7.56 kN rated load of the 16x4.4 nose tire \[S\]\[E\]).

use crate::contact::DEFAULT_ROLLING_RESISTANCE;
use crate::error::check_range;
use crate::{ContactInput, Surface, TireError, TireForces, TireModel};
use serde::{Deserialize, Serialize};

/// Rated load of the 16x4.4 nose tire, N: 7,560 \[S\] (docs/model.md §7.2).
pub const NOSE_TIRE_RATED_LOAD_N: f64 = 7_560.0;

/// Default load above which the nose cornering stiffness is held constant, N: twice the rated
/// load, 15,120 N \[E\] (fits of this form are trusted to about twice the rated load).
pub const NOSE_STIFFNESS_LOAD_LIMIT_N: f64 = 2.0 * NOSE_TIRE_RATED_LOAD_N;

/// The load-dependent cornering stiffness Cα(Fz) = −p1·Fz0·sin(p3·atan(Fz/(p2·Fz0))).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CorneringStiffness {
    /// p1 (MF pKy1), peak stiffness per unit reference load, [1/rad]; default −5.614 \[T\];
    /// allowed [−50, 0].
    pub p1: f64,
    /// p2 (MF pKy2), load of the stiffness peak in units of Fz0, [-]; default 0.909 \[T\];
    /// allowed [0.01, 10].
    pub p2: f64,
    /// p3 (MF pKy4), curvature of the load dependence, [-]; default 2.5 \[T\]; allowed [0.1, 10].
    pub p3: f64,
    /// Fz0, the reference (nominal) load, N; default 8,251 \[T\]; allowed [1, 1e7].
    pub reference_load_n: f64,
    /// Load above which Cα is held constant, N; default 15,120 \[E\]
    /// ([`NOSE_STIFFNESS_LOAD_LIMIT_N`]); allowed from 0 up to the load where Cα reaches zero.
    pub load_limit_n: f64,
}

impl CorneringStiffness {
    /// The thesis's nose-tire stiffness: p1 −5.614, p2 0.909, p3 2.5, Fz0 8,251 N \[T\].
    ///
    /// ```
    /// use rollout_tire::CorneringStiffness;
    /// let k = CorneringStiffness::thesis_nose_gear();
    /// assert!((k.at_load(6_679.0) - 44_900.0).abs() < 100.0); // 44.9 kN/rad \[D\]
    /// ```
    pub fn thesis_nose_gear() -> Self {
        Self {
            p1: -5.614,
            p2: 0.909,
            p3: 2.5,
            reference_load_n: 8_251.0,
            load_limit_n: NOSE_STIFFNESS_LOAD_LIMIT_N,
        }
    }

    /// Cα at normal load `load_n` (clamped to `[0, load_limit_n]`), N/rad.
    #[inline]
    pub fn at_load(&self, load_n: f64) -> f64 {
        let fz = load_n.clamp(0.0, self.load_limit_n.max(0.0));
        -self.p1
            * self.reference_load_n
            * (self.p3 * crate::math::atan_nonneg(fz / (self.p2 * self.reference_load_n))).sin()
    }

    /// The load where the unclamped fit reaches zero stiffness, N: p2·Fz0·tan(π/p3) if p3 > 2,
    /// otherwise infinite (the fit stays positive).
    pub fn zero_stiffness_load_n(&self) -> f64 {
        if self.p3 > 2.0 {
            self.p2 * self.reference_load_n * (std::f64::consts::PI / self.p3).tan()
        } else {
            f64::INFINITY
        }
    }

    /// Checks every coefficient against its allowed range.
    pub fn validate(&self) -> Result<(), TireError> {
        use crate::limits::{NOSE_LOAD_LIMIT_N, NOSE_P1, NOSE_P2, NOSE_P3, NOSE_REFERENCE_LOAD_N};
        NOSE_P1.check(self.p1)?;
        NOSE_P2.check(self.p2)?;
        NOSE_P3.check(self.p3)?;
        NOSE_REFERENCE_LOAD_N.check(self.reference_load_n)?;
        NOSE_LOAD_LIMIT_N.check(self.load_limit_n)?;
        let max = self.zero_stiffness_load_n();
        if max.is_finite() {
            check_range(
                NOSE_LOAD_LIMIT_N.field,
                self.load_limit_n,
                NOSE_LOAD_LIMIT_N.min,
                max,
            )?;
        }
        Ok(())
    }
}

/// The nose-gear cornering model (the default nose-wheel model).
///
/// ```
/// use rollout_tire::{ContactInput, NoseCornering, Surface, TireModel};
/// let nose = NoseCornering::thesis_nose_gear();
/// let f = nose.forces(&ContactInput { load_n: 6_679.0, slip_ratio: 0.0, slip_angle_rad: 0.01,
///                                     speed_m_s: 40.0, surface: Surface::dry() });
/// assert!(f.fy_n < 0.0 && f.fx_n == 0.0);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoseCornering {
    /// The load-dependent cornering stiffness.
    pub stiffness: CorneringStiffness,
    /// Rolling-resistance coefficient c_rr, [-]; default 0.02 \[E\]; allowed
    /// `[0, MAX_ROLLING_RESISTANCE]`.
    pub rolling_resistance: f64,
}

impl NoseCornering {
    /// The thesis's nose tire (docs/model.md §6.2) with c_rr 0.02 \[E\].
    ///
    /// ```
    /// use rollout_tire::NoseCornering;
    /// assert!(NoseCornering::thesis_nose_gear().validate().is_ok());
    /// ```
    pub fn thesis_nose_gear() -> Self {
        Self {
            stiffness: CorneringStiffness::thesis_nose_gear(),
            rolling_resistance: DEFAULT_ROLLING_RESISTANCE,
        }
    }

    /// Checks the stiffness coefficients and the rolling-resistance coefficient.
    pub fn validate(&self) -> Result<(), TireError> {
        self.stiffness.validate()?;
        crate::limits::ROLLING_RESISTANCE.check(self.rolling_resistance)
    }
}

impl TireModel for NoseCornering {
    fn forces(&self, input: &ContactInput) -> TireForces {
        let Some(c) = input.clamped() else {
            return TireForces::NAN;
        };
        let limit = c.friction * c.load_n;
        let fy_n = if limit > 0.0 {
            -limit * crate::math::tanh(self.stiffness.at_load(c.load_n) * c.slip_angle_rad / limit)
        } else {
            0.0
        };
        TireForces {
            fx_n: 0.0,
            fy_n,
            mz_nm: 0.0,
            rolling_resistance_n: self.rolling_resistance * c.load_n,
        }
    }

    fn peak_friction(&self, surface: Surface) -> f64 {
        surface.friction.max(0.0)
    }

    fn name(&self) -> &str {
        "nose cornering"
    }
}
