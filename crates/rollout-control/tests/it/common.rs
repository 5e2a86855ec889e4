//! Shared helpers of the integration tests: an RK4 actuator integrator like the simulator's,
//! and the exact zero-order-hold update of the yaw plant `Izz·ψ̈ = N`.

use rollout_control::{
    project_steering, steering_derivative, ActuatorMode, SteeringActuatorParams,
    SteeringActuatorState,
};

/// The simulator's reference integration step, s (docs/model.md §3).
pub const SIM_STEP_S: f64 = 1e-4;

/// One RK4 step of the steering actuator of size `h` followed by the projection, exactly as a
/// vehicle simulator would integrate it.
pub fn rk4_steering(
    p: &SteeringActuatorParams,
    s: SteeringActuatorState,
    command_rad: f64,
    mode: ActuatorMode,
    caster_rad: f64,
    h: f64,
) -> SteeringActuatorState {
    let f = |x: &SteeringActuatorState| steering_derivative(p, x, command_rad, mode, caster_rad);
    let k1 = f(&s);
    let k2 = f(&(s + k1 * (0.5 * h)));
    let k3 = f(&(s + k2 * (0.5 * h)));
    let k4 = f(&(s + k3 * h));
    project_steering(p, s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0), mode)
}

/// Yaw plant state (heading, yaw rate).
#[derive(Clone, Copy, Debug)]
pub struct YawPlant {
    pub psi_rad: f64,
    pub r_rad_s: f64,
}

impl YawPlant {
    /// Exact solution of `Izz·ψ̈ = N` over `dt` with `N` held constant (zero-order hold).
    pub fn step(&mut self, izz: f64, moment_nm: f64, dt: f64) {
        let acc = moment_nm / izz;
        self.psi_rad += self.r_rad_s * dt + 0.5 * acc * dt * dt;
        self.r_rad_s += acc * dt;
    }
}

/// Standard second-order unit step response (ζ < 1), the analytic oracle.
pub fn second_order_step(zeta: f64, wn: f64, t: f64) -> f64 {
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    1.0 - (-zeta * wn * t).exp()
        * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin())
}

/// 2 % settling time of the analytic second-order step response, found by scanning the closed
/// form on a 1e-5 s grid (the last time the response is outside the ±2 % band).
pub fn analytic_settling_time(zeta: f64, wn: f64) -> f64 {
    let mut last = 0.0;
    let horizon = 20.0 / (zeta * wn);
    let n = (horizon / 1e-5) as usize;
    for i in 0..n {
        let t = i as f64 * 1e-5;
        if (1.0 - second_order_step(zeta, wn, t)).abs() > 0.02 {
            last = t;
        }
    }
    last
}
