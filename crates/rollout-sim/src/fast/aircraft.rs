//! The aircraft side of the fast mode: the scaled error norm on the physical states of
//! [`AircraftState`], which decides where the fast mode sub-steps.

use crate::state::AircraftState;
use crate::vec3::Vec3;

/// Absolute error tolerances of the fast mode, per physical quantity \[E\]; the relative
/// tolerance [`RELATIVE_TOLERANCE`] is added to each, scaled by the state's magnitude.
/// They bound the *local* error of one sub-step; with them the summary metrics stay within
/// 0.1 % of the reference mode over the C2/C3 conditions (docs/integration.md).
mod tol {
    /// CG position, m.
    pub const POSITION_M: f64 = 1e-3;
    /// CG velocity, m/s.
    pub const VELOCITY_M_S: f64 = 1e-3;
    /// Euler angles, rad.
    pub const ANGLE_RAD: f64 = 1e-5;
    /// Body rates, rad/s.
    pub const RATE_RAD_S: f64 = 1e-4;
    /// Axle height, m.
    pub const AXLE_HEIGHT_M: f64 = 1e-5;
    /// Axle velocity, m/s.
    pub const AXLE_VELOCITY_M_S: f64 = 1e-2;
    /// Main-wheel spin, rad/s (0.1 rad/s is a slip of 5e-4 at 50 m/s).
    pub const WHEEL_SPEED_RAD_S: f64 = 0.1;
    /// Brake pressure, Pa.
    pub const PRESSURE_PA: f64 = 1e4;
    /// Actuator angles, rad.
    pub const ACTUATOR_ANGLE_RAD: f64 = 1e-5;
    /// Steering rate, rad/s.
    pub const ACTUATOR_RATE_RAD_S: f64 = 1e-3;
}

/// Relative error tolerance of the fast mode \[E\].
pub(crate) const RELATIVE_TOLERANCE: f64 = 1e-4;

/// The scaled max-norm of an error estimate `e` of a sub-step from `y0` to `y1`: the largest
/// |eᵢ|/(atolᵢ + rtol·max(|y0ᵢ|, |y1ᵢ|)) over the physical states (≤ 1 accepts the sub-step).
/// The work ledger and states without a tolerance here are not error-controlled (they are
/// carried along and integrated to second order).
pub(crate) fn aircraft_error_norm(
    e: &AircraftState,
    y0: &AircraftState,
    y1: &AircraftState,
) -> f64 {
    let mut worst: f64 = 0.0;
    let mut acc = |err: f64, a: f64, b: f64, atol: f64| {
        let r = err.abs() / (atol + RELATIVE_TOLERANCE * a.abs().max(b.abs()));
        // NaN propagates as a rejection (f64::max would drop it).
        if r.is_nan() || r > worst {
            worst = r;
        }
    };
    let v3 = |acc: &mut dyn FnMut(f64, f64, f64, f64), e: Vec3, a: Vec3, b: Vec3, atol: f64| {
        acc(e.x, a.x, b.x, atol);
        acc(e.y, a.y, b.y, atol);
        acc(e.z, a.z, b.z, atol);
    };
    let (eb, ab, bb) = (&e.body, &y0.body, &y1.body);
    v3(
        &mut acc,
        eb.position_runway_m,
        ab.position_runway_m,
        bb.position_runway_m,
        tol::POSITION_M,
    );
    v3(
        &mut acc,
        eb.velocity_runway_m_s,
        ab.velocity_runway_m_s,
        bb.velocity_runway_m_s,
        tol::VELOCITY_M_S,
    );
    v3(
        &mut acc,
        eb.euler_rad,
        ab.euler_rad,
        bb.euler_rad,
        tol::ANGLE_RAD,
    );
    v3(
        &mut acc,
        eb.rates_body_rad_s,
        ab.rates_body_rad_s,
        bb.rates_body_rad_s,
        tol::RATE_RAD_S,
    );
    for (le, la, lb) in [
        (&e.nose_leg, &y0.nose_leg, &y1.nose_leg),
        (&e.main_legs.left, &y0.main_legs.left, &y1.main_legs.left),
        (&e.main_legs.right, &y0.main_legs.right, &y1.main_legs.right),
    ] {
        acc(
            le.axle_height_m,
            la.axle_height_m,
            lb.axle_height_m,
            tol::AXLE_HEIGHT_M,
        );
        acc(
            le.axle_velocity_m_s,
            la.axle_velocity_m_s,
            lb.axle_velocity_m_s,
            tol::AXLE_VELOCITY_M_S,
        );
        acc(le.walk_m, la.walk_m, lb.walk_m, tol::AXLE_HEIGHT_M);
        acc(
            le.walk_rate_m_s,
            la.walk_rate_m_s,
            lb.walk_rate_m_s,
            tol::AXLE_VELOCITY_M_S,
        );
    }
    let (we, wa, wb) = (
        &e.wheel_speed_rad_s,
        &y0.wheel_speed_rad_s,
        &y1.wheel_speed_rad_s,
    );
    acc(we.left, wa.left, wb.left, tol::WHEEL_SPEED_RAD_S);
    acc(we.right, wa.right, wb.right, tol::WHEEL_SPEED_RAD_S);
    let (be, ba, bb) = (&e.brakes, &y0.brakes, &y1.brakes);
    acc(
        be.left.pressure_pa,
        ba.left.pressure_pa,
        bb.left.pressure_pa,
        tol::PRESSURE_PA,
    );
    acc(
        be.right.pressure_pa,
        ba.right.pressure_pa,
        bb.right.pressure_pa,
        tol::PRESSURE_PA,
    );
    acc(
        e.rudder.angle_rad,
        y0.rudder.angle_rad,
        y1.rudder.angle_rad,
        tol::ACTUATOR_ANGLE_RAD,
    );
    acc(
        e.steering.angle_rad,
        y0.steering.angle_rad,
        y1.steering.angle_rad,
        tol::ACTUATOR_ANGLE_RAD,
    );
    acc(
        e.steering.rate_rad_s,
        y0.steering.rate_rad_s,
        y1.steering.rate_rad_s,
        tol::ACTUATOR_RATE_RAD_S,
    );
    worst
}
