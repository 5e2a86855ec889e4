//! Example: a user-defined tire model — a brush model with a parabolic pressure distribution
//! (Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., §3.2) — used for the main gear of the
//! full roll-out simulation, without touching any `rollout-*` crate: implement
//! `rollout::tire::TireModel`, check it with the trait's conformance suite, and pass it to
//! `rollout::sim::simulate_with_tires`.
//!
//! Run with `cargo run --release --example custom_tire_model`.

use rollout::sim::{simulate, simulate_with_tires, Scenario};
use rollout::tire::{
    conformance, ContactInput, NoseCornering, Surface, SurfaceCondition, TireForces, TireModel,
};

/// Brush stiffness per unit load, 1/unit slip: the thesis Magic Formula's initial slope
/// B·C·D = 7.52 (dry, longitudinal) so that the two models agree at small slip \[D\].
const STIFFNESS_PER_LOAD: f64 = 7.52;
/// Peak friction over runway friction: 0.86/0.8 dry, the Magic Formula's D over μ \[D\].
const PEAK_OVER_RUNWAY_DRY: f64 = 0.86 / 0.8;
/// Same on a wet runway: 0.43/0.4 \[D\].
const PEAK_OVER_RUNWAY_WET: f64 = 0.43 / 0.4;
/// Rolling-resistance coefficient, \[E\] (docs/model.md §6.4).
const ROLLING_RESISTANCE: f64 = 0.02;
/// Smallest 1 − λ used in the theoretical slip (a locked wheel slides fully) \[E\].
const MIN_ROLLING_FRACTION: f64 = 1e-9;

/// Isotropic brush model: theoretical slip σ = (λ, tan α)/(1 − λ), force magnitude
/// F = μFz·(3θσ − 3(θσ)² + (θσ)³) for θσ < 1 (θ = k/(3μ)), full sliding μFz beyond, directed
/// against the slip velocity (λ, tan α).
struct Brush;

impl Brush {
    fn peak_mu(surface: Surface) -> f64 {
        surface.friction
            * match surface.condition {
                SurfaceCondition::Dry => PEAK_OVER_RUNWAY_DRY,
                SurfaceCondition::Wet => PEAK_OVER_RUNWAY_WET,
            }
    }
}

impl TireModel for Brush {
    fn forces(&self, input: &ContactInput) -> TireForces {
        let fz = if input.load_n.is_finite() {
            input.load_n.max(0.0)
        } else {
            0.0
        };
        let lambda = if input.slip_ratio.is_finite() {
            input.slip_ratio.clamp(-1.0, 1.0)
        } else {
            0.0
        };
        let alpha = if input.slip_angle_rad.is_finite() {
            input.slip_angle_rad.clamp(-1.5, 1.5)
        } else {
            0.0
        };
        let (sx, sy) = (lambda, alpha.tan());
        let slip = (sx * sx + sy * sy).sqrt();
        let mu = Self::peak_mu(input.surface);
        if fz == 0.0 || slip == 0.0 || mu <= 0.0 {
            return TireForces {
                rolling_resistance_n: ROLLING_RESISTANCE * fz,
                ..TireForces::default()
            };
        }
        let sigma = slip / (1.0 - lambda).max(MIN_ROLLING_FRACTION);
        let x = (STIFFNESS_PER_LOAD * sigma / (3.0 * mu)).min(1.0);
        let magnitude = mu * fz * (3.0 * x - 3.0 * x * x + x * x * x);
        TireForces {
            fx_n: -magnitude * sx / slip,
            fy_n: -magnitude * sy / slip,
            mz_nm: 0.0,
            rolling_resistance_n: ROLLING_RESISTANCE * fz,
        }
    }

    fn peak_friction(&self, surface: Surface) -> f64 {
        Self::peak_mu(surface)
    }

    fn name(&self) -> &str {
        "brush (parabolic pressure)"
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // The trait's promises, checked the way the built-in models are.
    conformance::check(&Brush).map_err(|f| format!("conformance: {f:?}"))?;

    let scenario = Scenario::default_scenario();
    let reference = simulate(&scenario)?;
    let brush = simulate_with_tires(&scenario, &Brush, &NoseCornering::thesis_nose_gear())?;

    println!("default scenario, main-gear tire model:   Magic Formula   brush");
    for (name, a, b) in [
        ("path [m]", reference.summary.path_m, brush.summary.path_m),
        ("time [s]", reference.summary.time_s, brush.summary.time_s),
        (
            "max |yaw| [deg]",
            reference.summary.max_yaw_deg,
            brush.summary.max_yaw_deg,
        ),
        (
            "max |y| [m]",
            reference.summary.max_lateral_m,
            brush.summary.max_lateral_m,
        ),
        (
            "mean braking slip, left",
            reference.summary.mean_braking_slip["left"],
            brush.summary.mean_braking_slip["left"],
        ),
        (
            "brake energy [MJ]",
            reference.summary.work.brakes_j / 1e6,
            brush.summary.work.brakes_j / 1e6,
        ),
    ] {
        println!("  {name:<38} {a:>13.3} {b:>7.3}");
    }
    Ok(())
}
