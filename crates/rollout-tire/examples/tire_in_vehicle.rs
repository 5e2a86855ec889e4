//! Example: `rollout-tire` embedded alone in someone else's vehicle model — a single-track
//! (bicycle) vehicle braking in a steady turn, with the tire models swapped through the
//! `TireModel` trait, including a user-written model checked by the conformance suite.
//!
//! Run with `cargo run --release -p rollout-tire --example tire_in_vehicle`. Only `rollout_tire` is used: no
//! other `rollout-*` crate, no simulator.

use rollout_tire::{
    conformance, ContactInput, Dugoff, MagicFormula, Surface, TireForces, TireModel,
};

/// Vehicle mass, kg (a light van).
const MASS_KG: f64 = 2_000.0;
/// Yaw moment of inertia, kg·m².
const YAW_INERTIA_KG_M2: f64 = 3_200.0;
/// CG to front axle, m.
const CG_TO_FRONT_M: f64 = 1.3;
/// CG to rear axle, m.
const CG_TO_REAR_M: f64 = 1.5;
/// CG height, m (longitudinal load transfer under braking).
const CG_HEIGHT_M: f64 = 0.6;
/// Standard gravity, m/s².
const G_M_S2: f64 = 9.80665;
/// Initial speed, m/s.
const START_SPEED_M_S: f64 = 25.0;
/// Front-wheel steering angle of the turns, rad (0.5° to the right: 0.19 g of kinematic
/// lateral acceleration V²δ/L at 25 m/s, below the 0.46 peak of the dry lateral curve).
const STEER_RAD: f64 = 0.0087;
/// Slip ratio an ideal antiskid holds on both axles when stopping straight, [-].
const STOP_SLIP: f64 = 0.05;
/// Slip ratios held when braking in the turn (front-biased brake balance), [-].
const TURN_BRAKE_SLIP: (f64, f64) = (0.05, 0.02);
/// Duration of the turns, s (long enough for the yaw response to settle).
const TURN_DURATION_S: f64 = 3.0;
/// Integration step, s (semi-implicit Euler).
const DT_S: f64 = 1e-3;
/// The stop ends below this speed, m/s.
const STOP_SPEED_M_S: f64 = 1.0;

/// A user's own model: a brush-like linear law saturating at μ·Fz along the slip direction.
struct SaturatedLinear {
    /// Slip stiffness per unit load, [1/unit slip] (same for λ and α in rad).
    stiffness_per_load: f64,
}

impl TireModel for SaturatedLinear {
    fn forces(&self, input: &ContactInput) -> TireForces {
        let fz = input.load_n.max(0.0);
        let (sx, sy) = (input.slip_ratio, input.slip_angle_rad.tan());
        let linear = self.stiffness_per_load * fz * sx.hypot(sy);
        let limit = input.surface.friction.max(0.0) * fz;
        let scale = if linear > limit { limit / linear } else { 1.0 };
        TireForces {
            fx_n: -self.stiffness_per_load * fz * sx * scale,
            fy_n: -self.stiffness_per_load * fz * sy * scale,
            mz_nm: 0.0,
            rolling_resistance_n: 0.015 * fz,
        }
    }
    fn peak_friction(&self, surface: Surface) -> f64 {
        surface.friction.max(0.0)
    }
    fn name(&self) -> &str {
        "user: saturated linear"
    }
}

/// A manoeuvre: steering angle, (front, rear) slip ratios held, and a time limit.
struct Manoeuvre {
    steer_rad: f64,
    slip: (f64, f64),
    duration_s: f64,
}

/// State at the end of a manoeuvre.
struct End {
    distance_m: f64,
    lateral_acceleration_g: f64,
    yaw_rate_rad_s: f64,
    speed_m_s: f64,
}

/// Single-track vehicle from `START_SPEED_M_S`, until the time limit or `STOP_SPEED_M_S`.
/// Body axes: x forward, y right, yaw positive nose right.
fn simulate(front: &dyn TireModel, rear: &dyn TireModel, surface: Surface, m: &Manoeuvre) -> End {
    let wheelbase = CG_TO_FRONT_M + CG_TO_REAR_M;
    let (mut vx, mut vy, mut r) = (START_SPEED_M_S, 0.0_f64, 0.0_f64);
    let (mut t, mut distance, mut ax, mut ay) = (0.0, 0.0, 0.0, 0.0);
    while vx > STOP_SPEED_M_S && t < m.duration_s {
        // Axle loads: static split plus the load transfer of the last step's deceleration.
        let transfer = MASS_KG * (-ax) * CG_HEIGHT_M / wheelbase;
        let fz_front = MASS_KG * G_M_S2 * CG_TO_REAR_M / wheelbase + transfer;
        let fz_rear = MASS_KG * G_M_S2 * CG_TO_FRONT_M / wheelbase - transfer;
        // Slip angles: α = atan2(Vy, |Vx|) − δ at each axle.
        let alpha_front = (vy + CG_TO_FRONT_M * r).atan2(vx) - m.steer_rad;
        let alpha_rear = (vy - CG_TO_REAR_M * r).atan2(vx);
        let contact = |load_n, slip_ratio, slip_angle_rad| ContactInput {
            load_n,
            slip_ratio,
            slip_angle_rad,
            speed_m_s: vx,
            surface,
        };
        let ff = front.forces(&contact(fz_front, m.slip.0, alpha_front));
        let fr = rear.forces(&contact(fz_rear, m.slip.1, alpha_rear));
        // Wheel frame → body frame (front wheel steered by δ); rolling resistance opposes Vx.
        let (s, c) = m.steer_rad.sin_cos();
        let front_y = ff.fx_n * s + ff.fy_n * c;
        let fx =
            ff.fx_n * c - ff.fy_n * s + fr.fx_n - ff.rolling_resistance_n - fr.rolling_resistance_n;
        ax = fx / MASS_KG;
        ay = (front_y + fr.fy_n) / MASS_KG;
        let yaw_moment = CG_TO_FRONT_M * front_y - CG_TO_REAR_M * fr.fy_n;
        vx += (ax + r * vy) * DT_S;
        vy += (ay - r * vx) * DT_S;
        r += yaw_moment / YAW_INERTIA_KG_M2 * DT_S;
        distance += vx * DT_S;
        t += DT_S;
    }
    End {
        distance_m: distance,
        lateral_acceleration_g: ay / G_M_S2,
        yaw_rate_rad_s: r,
        speed_m_s: vx,
    }
}

/// A label and the (front, rear) axle models.
type Axles = (&'static str, Box<dyn TireModel>, Box<dyn TireModel>);

fn main() {
    let user = SaturatedLinear {
        stiffness_per_load: 7.0,
    };
    // Anyone's model can run the same conformance suite as the built-in ones.
    match conformance::check(&user) {
        Ok(()) => println!("conformance: '{}' passes", user.name()),
        Err(e) => println!("conformance: '{}' fails: {e}", user.name()),
    }

    // (label, front axle model, rear axle model), swapped through `Box<dyn TireModel>`.
    let setups: Vec<Axles> = vec![
        (
            "Magic Formula / Magic Formula",
            Box::new(MagicFormula::thesis_main_gear()),
            Box::new(MagicFormula::thesis_main_gear()),
        ),
        (
            "Dugoff / Dugoff",
            Box::new(Dugoff::thesis_main_gear()),
            Box::new(Dugoff::thesis_main_gear()),
        ),
        (
            "user model / user model",
            Box::new(user),
            Box::new(SaturatedLinear {
                stiffness_per_load: 7.0,
            }),
        ),
    ];
    let stop = Manoeuvre {
        steer_rad: 0.0,
        slip: (STOP_SLIP, STOP_SLIP),
        duration_s: f64::INFINITY,
    };
    let turn = Manoeuvre {
        steer_rad: STEER_RAD,
        slip: (0.0, 0.0),
        duration_s: TURN_DURATION_S,
    };
    let braking_turn = Manoeuvre {
        slip: TURN_BRAKE_SLIP,
        ..turn
    };
    println!(
        "single-track vehicle, {MASS_KG} kg, from {START_SPEED_M_S} m/s; turns: {:.1}° steer for {TURN_DURATION_S} s",
        STEER_RAD.to_degrees()
    );
    println!(
        "{:<30} {:>4} {:>11} {:>13} {:>13} {:>15} {:>9}",
        "tires (front / rear)",
        "road",
        "stop dist m",
        "turn ay g",
        "turn r rad/s",
        "brake-turn ay g",
        "speed m/s"
    );
    for (label, front, rear) in &setups {
        for surface in [Surface::dry(), Surface::wet()] {
            let (f, r) = (front.as_ref(), rear.as_ref());
            let s = simulate(f, r, surface, &stop);
            let t = simulate(f, r, surface, &turn);
            let b = simulate(f, r, surface, &braking_turn);
            println!(
                "{label:<30} {:>4} {:>11.1} {:>13.3} {:>13.4} {:>15.3} {:>9.1}",
                surface.condition.as_str(),
                s.distance_m,
                t.lateral_acceleration_g,
                t.yaw_rate_rad_s,
                b.lateral_acceleration_g,
                b.speed_m_s,
            );
        }
    }
    println!(
        "(reference: kinematic yaw rate Vδ/L = {:.4} rad/s at {START_SPEED_M_S} m/s; the braking \
         turn holds λ = {:?} front, rear)",
        START_SPEED_M_S * STEER_RAD / (CG_TO_FRONT_M + CG_TO_REAR_M),
        TURN_BRAKE_SLIP
    );
}
