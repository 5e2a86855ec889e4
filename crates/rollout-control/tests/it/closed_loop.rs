//! Closed-loop checks of the loop design on the yaw plant `Izz·ψ̈ = N` with the reference
//! aircraft's Izz = 67,085.5 kg·m² (docs/model.md §2), sampled at the controller's 1 kHz with a
//! zero-order hold (the plant is integrated exactly over each sample).
//!
//! Sampling: the hold delays the command by T/2 = 0.5 ms on average, a phase loss of
//! ωn·T/2 = 1e-3 rad at ωn = 2 rad/s — it changes the effective damping by ~1e-3, negligible
//! against the 10 % tolerance of these tests.

use approx::assert_abs_diff_eq;
use rollout_control::{
    ControllerParams, DirectionalController, EnabledAxes, LoopDesign, Measurements,
    REFERENCE_IZZ_KG_M2,
};

use crate::common::{analytic_settling_time, YawPlant};

/// Hand calculation of the reference gains from ωn = 2 rad/s, ζ = 0.8, Izz = 67,085.5 kg·m²,
/// p = 0.5 rad/s, V = 50 m/s:
/// kp = 67,085.5·4 = 268,342; kd = 2·0.8·2·67,085.5 = 214,673.6;
/// a = 3.2 − 0.5 = 2.7; b = 2.7²/(4·0.64) = 2.84765625;
/// ky = 2.84765625·0.5/4/50 = 7.119140625e-3; kv = ((2.84765625 + 1.35)/4 − 1)/50 = 9.8828125e-4.
#[test]
fn reference_gains_match_hand_calculation() {
    let p = ControllerParams::reference();
    assert_abs_diff_eq!(p.heading.kp_nm_per_rad, 268_342.0, epsilon = 1e-6);
    assert_abs_diff_eq!(p.heading.kd_nm_s_per_rad, 214_673.6, epsilon = 1e-6);
    assert_abs_diff_eq!(p.path.ky_rad_per_m, 7.119140625e-3, epsilon = 1e-15);
    assert_abs_diff_eq!(p.path.kv_rad_s_per_m, 9.8828125e-4, epsilon = 1e-15);
    assert_abs_diff_eq!(
        p.heading.yaw_moment_limit_nm,
        24_279.0 + 22_388.0,
        epsilon = 1e-9
    );
}

/// The path pole p = 0.5 rad/s is a root of the closed-loop characteristic polynomial
/// s³ + 2ζωn·s² + ωn²(1 + V·kv)·s + V·ωn²·ky of the kinematic model ẏ = V·ψ.
#[test]
fn path_pole_is_a_root_of_the_characteristic_polynomial() {
    let d = LoopDesign::reference();
    let p = ControllerParams::reference();
    let (wn, z, v) = (2.0, 0.8, 50.0);
    let s = -d.path_pole_rad_s;
    let poly = s * s * s
        + 2.0 * z * wn * s * s
        + wn * wn * (1.0 + v * p.path.kv_rad_s_per_m) * s
        + v * wn * wn * p.path.ky_rad_per_m;
    assert_abs_diff_eq!(poly, 0.0, epsilon = 1e-12);
}

fn measurements(t: f64, plant: &YawPlant, y: f64, ydot: f64) -> Measurements {
    Measurements {
        time_s: t,
        lateral_offset_m: y,
        lateral_velocity_m_s: ydot,
        heading_rad: plant.psi_rad,
        yaw_rate_rad_s: plant.r_rad_s,
        ground_speed_m_s: 50.0,
        airspeed_m_s: 50.0,
        steering_angle_rad: 0.0,
    }
}

/// Heading step (ψcmd = 0 with the aircraft 0.05 rad off, i.e. the step response of
/// ψ − ψ(0)): overshoot and 2 % settling time within 10 % of the analytic second-order values
/// for the design ωn, ζ (1.516 % and 1.88 s). The demand stays below its limit
/// (kp·0.05 = 13.4 kN·m < 46.7 kN·m), so the loop is linear.
#[test]
fn heading_step_meets_design_overshoot_and_settling() {
    let design = LoopDesign::reference();
    let (z, wn) = (
        design.heading_damping_ratio,
        design.heading_natural_frequency_rad_s,
    );
    let params = ControllerParams::reference();
    let dt = params.sample_time_s;
    let mut c =
        DirectionalController::new(params, EnabledAxes::steering_only(), None, None).unwrap();
    let step = 0.05;
    let mut plant = YawPlant {
        psi_rad: -step,
        r_rad_s: 0.0,
    };
    let mut peak = f64::NEG_INFINITY;
    let mut last_outside = 0.0;
    for k in 0..8000 {
        let t = k as f64 * dt;
        // normalised step response s(t) = (ψ(t) − ψ(0)) / step
        let response = (plant.psi_rad + step) / step;
        peak = peak.max(response);
        if (response - 1.0).abs() > 0.02 {
            last_outside = t;
        }
        let cmd = c.update(&measurements(t, &plant, 0.0, 0.0));
        assert!(cmd.yaw_moment_demand_nm.abs() < 46_667.0);
        plant.step(REFERENCE_IZZ_KG_M2, cmd.yaw_moment_demand_nm, dt);
    }
    let overshoot = peak - 1.0;
    let design_overshoot = (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp();
    let design_settling = analytic_settling_time(z, wn);
    eprintln!(
        "heading step: overshoot {:.4} % (design {:.4} %), 2 % settling {:.3} s (design {:.3} s)",
        100.0 * overshoot,
        100.0 * design_overshoot,
        last_outside,
        design_settling
    );
    assert_abs_diff_eq!(design_overshoot, 0.01516, epsilon = 1e-5);
    assert!(
        (overshoot / design_overshoot - 1.0).abs() < 0.10,
        "overshoot {overshoot} vs design {design_overshoot}"
    );
    assert!(
        (last_outside / design_settling - 1.0).abs() < 0.10,
        "settling {last_outside} s vs design {design_settling} s"
    );
}

/// The path loop on ẏ = V·ψ at the design speed: after the fast pair (e^(−1.35 t)) has died out
/// the lateral offset decays like e^(−p·t), p = 0.5 rad/s.
#[test]
fn path_loop_offset_decays_at_the_design_pole() {
    let params = ControllerParams::reference();
    let dt = params.sample_time_s;
    let v = 50.0;
    let mut c =
        DirectionalController::new(params, EnabledAxes::steering_only(), None, None).unwrap();
    let mut plant = YawPlant {
        psi_rad: 0.0,
        r_rad_s: 0.0,
    };
    let mut y = 1.0;
    let (mut y6, mut y9) = (0.0, 0.0);
    for k in 0..=9000 {
        let t = k as f64 * dt;
        if k == 6000 {
            y6 = y;
        }
        if k == 9000 {
            y9 = y;
            break;
        }
        let cmd = c.update(&measurements(t, &plant, y, v * plant.psi_rad));
        // the heading demand stays inside its 5° limit: the loop is linear
        assert!(cmd.heading_command_rad.abs() < 5f64.to_radians());
        let psi0 = plant.psi_rad;
        let r0 = plant.r_rad_s;
        plant.step(REFERENCE_IZZ_KG_M2, cmd.yaw_moment_demand_nm, dt);
        // y advanced with the exact integral of V·ψ over the held sample
        let acc = cmd.yaw_moment_demand_nm / REFERENCE_IZZ_KG_M2;
        y += v * (psi0 * dt + 0.5 * r0 * dt * dt + acc * dt * dt * dt / 6.0);
    }
    let rate = (y6 / y9).ln() / 3.0;
    eprintln!("path loop: tail decay rate {rate:.4} rad/s (design pole 0.5 rad/s)");
    assert!(y9 > 0.0 && y9 < y6, "no sign change, monotone tail");
    assert_abs_diff_eq!(rate, 0.5, epsilon = 0.5 * 0.02);
}
