//! Wheel spin dynamics with a stiction-safe treatment of the stopped (locked) wheel.
//!
//! docs/model.md §7.3: `J·ω̇ = Fx·Re − T_b·sgn(ω) − M_roll`. With the ground torque
//! `G = −Fx·Re` (a braking ground force, `Fx < 0`, spins the wheel up) and the resisting
//! torque `C = T_b + M_roll` (brake capacity plus rolling moment, both magnitudes ≥ 0), the
//! wheel only ever rolls forwards (`ω ≥ 0`) and
//!
//! ```text
//! ω > 0 :  J·ω̇ = G − C                   (rolling: the brake and rolling moment act in full)
//! ω ≤ 0 :  J·ω̇ = max(0, G − C)           (stopped: held while G ≤ C, breaks away when G > C)
//! ```
//!
//! followed, after every integration step, by [`project_wheel_speed`] (`ω ← max(0, ω)`).
//!
//! Why this cannot reverse or chatter:
//! - at `ω ≤ 0` the acceleration is never negative, so no stage of an RK4 step evaluated at a
//!   stopped (or overshot) wheel drives it backwards, and the projection removes the at most
//!   one-step overshoot of a wheel that reaches zero while rolling;
//! - while `G ≤ C` both branches give `ω̇ ≤ 0`: the speed decreases monotonically, reaches 0
//!   (exactly, through the projection) and stays there with `ω̇ = 0` — no sign function
//!   switches back and forth around zero;
//! - while `G > C` both branches give `ω̇ > 0`: the wheel breaks away and spins up.
//!
//! The only discontinuity is the jump of `ω̇` from `(G − C)/J < 0` to `0` at `ω = 0` — a
//! sticking (Filippov sliding) mode, not an oscillation. It is a pure function of its inputs,
//! so it is safe inside the RK4 derivative; no hold band or hidden state is needed.

use crate::error::BrakeError;
use serde::{Deserialize, Serialize};

/// Main wheel + tire + rotor spin inertia, kg·m² (1.2, docs/model.md §7.2 \[S\]\[E\]).
pub const MAIN_WHEEL_INERTIA_KG_M2: f64 = 1.2;
/// Main tire effective rolling radius Re, m (0.25, docs/model.md §7.2 \[S\]\[E\]).
pub const MAIN_WHEEL_ROLLING_RADIUS_M: f64 = 0.25;
/// Nose wheel + tire spin inertia, kg·m² (0.3, docs/model.md §7.2 \[S\]\[E\]).
pub const NOSE_WHEEL_INERTIA_KG_M2: f64 = 0.3;
/// Nose tire effective rolling radius Re, m (0.185, docs/model.md §7.2 \[S\]\[E\]).
pub const NOSE_WHEEL_ROLLING_RADIUS_M: f64 = 0.185;

/// Spin parameters of one wheel.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WheelParams {
    /// Spin inertia of wheel, tire and brake rotor J, kg·m² (main 1.2, nose 0.3 \[S\]\[E\]).
    pub inertia_kg_m2: f64,
    /// Effective rolling radius Re, m (main 0.25, nose 0.185 \[S\]\[E\]).
    pub rolling_radius_m: f64,
}

impl WheelParams {
    /// The main wheel of the reference aircraft (22x5.75-12 class, docs/model.md §7.2).
    ///
    /// ```
    /// use rollout_brakes::{wheel_acceleration, WheelParams};
    /// let w = WheelParams::reference_main();
    /// assert!(w.validate().is_ok());
    /// // A locked wheel with 4 kN·m of brake against 3 kN·m of ground torque stays locked.
    /// assert_eq!(wheel_acceleration(&w, 0.0, 3000.0, 4000.0, 0.0), 0.0);
    /// ```
    pub fn reference_main() -> Self {
        Self {
            inertia_kg_m2: MAIN_WHEEL_INERTIA_KG_M2,
            rolling_radius_m: MAIN_WHEEL_ROLLING_RADIUS_M,
        }
    }

    /// The nose wheel of the reference aircraft (16x4.4 class, docs/model.md §7.2).
    pub fn reference_nose() -> Self {
        Self {
            inertia_kg_m2: NOSE_WHEEL_INERTIA_KG_M2,
            rolling_radius_m: NOSE_WHEEL_ROLLING_RADIUS_M,
        }
    }

    /// Checks every field; the first offending one is returned.
    pub fn validate(&self) -> Result<(), BrakeError> {
        crate::limits::INERTIA_KG_M2.check(self.inertia_kg_m2)?;
        crate::limits::ROLLING_RADIUS_M.check(self.rolling_radius_m)
    }
}

/// Spin acceleration ω̇ of a wheel, rad/s² (pure; usable inside an RK4 derivative).
///
/// - `omega_rad_s`: spin rate ω (≥ 0 after [`project_wheel_speed`]; RK4 stages may pass a
///   slightly negative value, treated as stopped).
/// - `ground_torque_nm`: `G = −Fx·Re`, positive when the ground force spins the wheel up
///   (braking slip).
/// - `brake_torque_capacity_nm`: [`crate::brake_torque_nm`] of the current pressure (≥ 0;
///   negative values are treated as 0).
/// - `rolling_moment_nm`: rolling-resistance moment magnitude `c_rr·Fz·Re` (≥ 0; negative
///   values are treated as 0).
///
/// See the module docs for the formulation and why it neither reverses nor chatters.
pub fn wheel_acceleration(
    p: &WheelParams,
    omega_rad_s: f64,
    ground_torque_nm: f64,
    brake_torque_capacity_nm: f64,
    rolling_moment_nm: f64,
) -> f64 {
    let resisting = brake_torque_capacity_nm.max(0.0) + rolling_moment_nm.max(0.0);
    let net = ground_torque_nm - resisting;
    if omega_rad_s > 0.0 {
        net / p.inertia_kg_m2
    } else {
        net.max(0.0) / p.inertia_kg_m2
    }
}

/// The torque the brake actually exerts on the wheel, N·m (≥ 0): its full capacity on a
/// rolling wheel, and on a stopped wheel only what holds it (`min(capacity, max(0, G −
/// M_roll))`). Useful for reaction torques and for brake-work bookkeeping (`T·ω` is the
/// brake power; it is zero on a held wheel).
pub fn applied_brake_torque_nm(
    omega_rad_s: f64,
    ground_torque_nm: f64,
    brake_torque_capacity_nm: f64,
    rolling_moment_nm: f64,
) -> f64 {
    let capacity = brake_torque_capacity_nm.max(0.0);
    if omega_rad_s > 0.0 {
        capacity
    } else {
        (ground_torque_nm - rolling_moment_nm.max(0.0))
            .max(0.0)
            .min(capacity)
    }
}

/// The wheel speed after an integration step: `max(0, ω)` (a braked wheel never spins
/// backwards; the aircraft rolls forwards only). NaN is passed through so that a numerical
/// blow-up stays visible to the caller.
pub fn project_wheel_speed(omega_rad_s: f64) -> f64 {
    if omega_rad_s < 0.0 {
        0.0
    } else {
        omega_rad_s
    }
}

/// The reference main wheel, [`WheelParams::reference_main`] (so a scenario file names only the fields it changes).
impl Default for WheelParams {
    fn default() -> Self {
        Self::reference_main()
    }
}
