//! One contact sample: what the caller knows about the tire's contact at an instant.

use crate::error::{check_finite, check_range, WearError};

/// Lowest ambient temperature accepted by [`ContactSample::validate`] \[K\] (−100 °C).
pub const AMBIENT_MIN_K: f64 = 173.15;
/// Highest ambient temperature accepted by [`ContactSample::validate`] \[K\] (+100 °C).
pub const AMBIENT_MAX_K: f64 = 373.15;
/// Largest admissible speed of a contact, wheel-centre or slip \[m/s\]. Default 150 \[E\]:
/// above any ground speed a tire sees (business-jet landings ≤ 80 m/s, aircraft-tire speed
/// ratings ≤ ≈ 250 mph = 112 m/s). [`ContactSample::validate`] rejects faster samples and
/// [`crate::rates`] clamps the speeds of a sample to ±this value: a caller's RK4 stage of a
/// stiff vehicle transient can hand over wheel-centre speeds of 10⁵–10⁷ m/s (seen at a wheel
/// lock in the simulator, docs/wear.md §4 "Admissible samples"), and the tread model must stay
/// bounded on them.
pub const MAX_SPEED_M_S: f64 = 150.0;

/// The contact of one tire at one instant, in the wheel frame (docs/architecture.md).
///
/// The model does not know where it comes from: the simulator fills it from its tire forces
/// and wheel kinematics, a test from a synthetic history.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactSample {
    /// Normal load Fz \[N\], ≥ 0; zero means airborne.
    pub load_n: f64,
    /// Radial tire deflection δ \[m\], ≥ 0; 0 means unknown, and the footprint then falls back
    /// to Fz/p.
    pub deflection_m: f64,
    /// Wheel-centre speed Vx along the wheel heading \[m/s\].
    pub rolling_speed_m_s: f64,
    /// Longitudinal slip velocity Vsx = λ·Vx \[m/s\].
    pub slip_velocity_x_m_s: f64,
    /// Lateral slip velocity Vsy = Vx·tanα \[m/s\].
    pub slip_velocity_y_m_s: f64,
    /// Longitudinal tire force Fx, wheel frame \[N\] (braking < 0).
    pub force_x_n: f64,
    /// Lateral tire force Fy, wheel frame \[N\].
    pub force_y_n: f64,
    /// Slip ratio λ = (Vx − ω·Re)/Vx \[-\] (1 locked, 0 free rolling, < 0 driving).
    pub slip_ratio: f64,
    /// Ambient (air) temperature \[K\].
    pub ambient_k: f64,
}

impl ContactSample {
    /// A wheel off the ground at ambient temperature `ambient_k`: no load, no slip, no force.
    ///
    /// ```
    /// use rollout_wear::ContactSample;
    /// let c = ContactSample::airborne(288.15);
    /// c.validate().unwrap();
    /// assert!(c.load_n.abs() < 1e-30);
    /// ```
    pub fn airborne(ambient_k: f64) -> Self {
        Self {
            load_n: 0.0,
            deflection_m: 0.0,
            rolling_speed_m_s: 0.0,
            slip_velocity_x_m_s: 0.0,
            slip_velocity_y_m_s: 0.0,
            force_x_n: 0.0,
            force_y_n: 0.0,
            slip_ratio: 0.0,
            ambient_k,
        }
    }

    /// A straight braking (or spin-up) sample: load `load_n`, ground speed `speed_m_s`, slip
    /// ratio `slip_ratio`, friction coefficient `mu` (Fx = −μ·Fz opposing the slip), no
    /// lateral slip, deflection unknown (0).
    ///
    /// ```
    /// use rollout_wear::ContactSample;
    /// let c = ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15);
    /// assert!((c.slip_velocity_x_m_s - 2.5).abs() < 1e-12);
    /// assert!((c.force_x_n + 7_410.0).abs() < 1e-9);
    /// ```
    pub fn braking(load_n: f64, speed_m_s: f64, slip_ratio: f64, mu: f64, ambient_k: f64) -> Self {
        Self {
            load_n,
            deflection_m: 0.0,
            rolling_speed_m_s: speed_m_s,
            slip_velocity_x_m_s: slip_ratio * speed_m_s,
            slip_velocity_y_m_s: 0.0,
            force_x_n: if slip_ratio > 0.0 {
                -mu * load_n
            } else if slip_ratio < 0.0 {
                mu * load_n
            } else {
                0.0
            },
            force_y_n: 0.0,
            slip_ratio,
            ambient_k,
        }
    }

    /// Rejects non-physical samples: non-finite fields, negative load or deflection,
    /// a speed beyond ±[`MAX_SPEED_M_S`], a slip ratio above 1 (a wheel turning backwards),
    /// ambient outside −100…+100 °C.
    pub fn validate(&self) -> Result<(), WearError> {
        check_range("load_n", self.load_n, 0.0, f64::MAX)?;
        check_range("deflection_m", self.deflection_m, 0.0, f64::MAX)?;
        let v = MAX_SPEED_M_S;
        check_range("rolling_speed_m_s", self.rolling_speed_m_s, -v, v)?;
        check_range("slip_velocity_x_m_s", self.slip_velocity_x_m_s, -v, v)?;
        check_range("slip_velocity_y_m_s", self.slip_velocity_y_m_s, -v, v)?;
        check_finite("force_x_n", self.force_x_n)?;
        check_finite("force_y_n", self.force_y_n)?;
        check_range("slip_ratio", self.slip_ratio, f64::MIN, 1.0)?;
        check_range("ambient_k", self.ambient_k, AMBIENT_MIN_K, AMBIENT_MAX_K)?;
        Ok(())
    }
}
