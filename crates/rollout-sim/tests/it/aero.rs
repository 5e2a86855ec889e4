//! Aerodynamics against hand calculations of docs/model.md §5.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use rollout_sim::{aero_forces, AircraftParams, Environment, LiftDragPressure, Vec3};

const RHO: f64 = 1.225;
const S: f64 = 21.5;
const B: f64 = 10.4;
const CBAR: f64 = 2.14;

#[test]
fn calm_air_gives_lift_drag_and_pitch_only() {
    let a = AircraftParams::business_jet_a();
    let v = 50.0;
    let q = 0.5 * RHO * v * v; // 1531.25 Pa
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::new(v, 0.0, 0.0),
        Vec3::ZERO,
        Vec3::ZERO,
        0.0,
    );
    assert_relative_eq!(out.force_body_n.x, -q * S * 0.157, max_relative = 1e-12);
    assert_relative_eq!(out.force_body_n.z, -q * S * 0.61, max_relative = 1e-12);
    assert_relative_eq!(
        out.moment_body_nm.y,
        q * S * CBAR * -0.048,
        max_relative = 1e-12
    );
    assert_abs_diff_eq!(out.force_body_n.y, 0.0, epsilon = 1e-12);
    assert_abs_diff_eq!(out.moment_body_nm.z, 0.0, epsilon = 1e-12);
    assert_abs_diff_eq!(out.sideslip_rad(), 0.0, epsilon = 1e-12);
}

#[test]
fn gust_from_the_left_pushes_right_and_yaws_nose_left() {
    let a = AircraftParams::business_jet_a();
    let (u, w) = (40.0, 15.24);
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::new(u, 0.0, 0.0),
        Vec3::new(0.0, w, 0.0),
        Vec3::ZERO,
        0.0,
    );
    let va = (u * u + w * w).sqrt();
    let q = 0.5 * RHO * va * va;
    let sin_beta = -w / va;
    assert_relative_eq!(out.sideslip_rad(), sin_beta.asin(), max_relative = 1e-12);
    assert_relative_eq!(
        out.force_body_n.y,
        q * S * -0.626 * sin_beta,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        out.moment_body_nm.z,
        q * S * B * 0.1434 * sin_beta,
        max_relative = 1e-12
    );
    assert!(out.force_body_n.y > 0.0 && out.moment_body_nm.z < 0.0);
    // docs/model.md §5: lift and drag multiply the total dynamic pressure, so the crosswind
    // adds lift (and drag), acting in the plane of symmetry.
    assert_relative_eq!(out.force_body_n.x, -q * S * 0.157, max_relative = 1e-12);
    assert_relative_eq!(out.force_body_n.z, -q * S * 0.61, max_relative = 1e-12);
    assert_relative_eq!(
        out.moment_body_nm.y,
        q * S * CBAR * -0.048,
        max_relative = 1e-12
    );
}

#[test]
fn symmetric_plane_option_keeps_lift_and_drag_to_the_in_plane_flow() {
    // The documented option: q_l = ½ρ(Va,x² + Va,z²); with the wind purely lateral that is the
    // ½ρu² of the forward speed alone.
    let mut a = AircraftParams::business_jet_a();
    a.aero.lift_drag_pressure = LiftDragPressure::SymmetricPlane;
    let (u, w) = (40.0, 15.24);
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::new(u, 0.0, 0.0),
        Vec3::new(0.0, w, 0.0),
        Vec3::ZERO,
        0.0,
    );
    let q_l = 0.5 * RHO * u * u;
    assert_relative_eq!(out.force_body_n.x, -q_l * S * 0.157, max_relative = 1e-12);
    assert_relative_eq!(out.force_body_n.z, -q_l * S * 0.61, max_relative = 1e-12);
    assert_relative_eq!(
        out.moment_body_nm.y,
        q_l * S * CBAR * -0.048,
        max_relative = 1e-12
    );
    // The lateral-directional terms use the total pressure under either option.
    let va2 = u * u + w * w;
    assert_relative_eq!(
        out.force_body_n.y,
        0.5 * RHO * va2 * S * -0.626 * (-w / va2.sqrt()),
        max_relative = 1e-12
    );
}

#[test]
fn total_pressure_lift_and_drag_follow_the_in_plane_direction() {
    // A descending airframe (Va,z ≠ 0) in a crosswind: the magnitudes are q·S·C with the total
    // q, the directions those of the in-plane relative wind (drag along −(Va,x, Va,z), lift
    // perpendicular to it), worked by hand.
    let a = AircraftParams::business_jet_a();
    let (u, w, vz) = (45.0, 10.0, 2.0);
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::new(u, 0.0, vz),
        Vec3::new(0.0, w, 0.0),
        Vec3::ZERO,
        0.0,
    );
    let q = 0.5 * RHO * (u * u + w * w + vz * vz);
    let vl = (u * u + vz * vz).sqrt();
    let (ex, ez) = (u / vl, vz / vl);
    let drag = q * S * 0.157;
    let lift = q * S * 0.61;
    assert_relative_eq!(
        out.force_body_n.x,
        -drag * ex + lift * ez,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        out.force_body_n.z,
        -drag * ez - lift * ex,
        max_relative = 1e-12
    );
    // A pure cross-flow has no in-plane direction: no lift or drag, still finite.
    let cross = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::ZERO,
        Vec3::new(0.0, w, 0.0),
        Vec3::ZERO,
        0.0,
    );
    assert_eq!((cross.force_body_n.x, cross.force_body_n.z), (0.0, 0.0));
    assert!(cross.force_body_n.y.is_finite() && cross.force_body_n.y > 0.0);
}

#[test]
fn rudder_and_damping_terms() {
    let a = AircraftParams::business_jet_a();
    let v = 30.0;
    let dr = 5f64.to_radians();
    let (p, r) = (0.1, -0.05);
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::new(v, 0.0, 0.0),
        Vec3::ZERO,
        Vec3::new(p, 0.0, r),
        dr,
    );
    let q = 0.5 * RHO * v * v;
    let n = q * S * B * (-0.0698 * dr + -0.13 * r * B / (2.0 * v));
    let l = q * S * B * (0.0175 * dr + -0.81 * p * B / (2.0 * v));
    assert_relative_eq!(out.moment_body_nm.z, n, max_relative = 1e-12);
    assert_relative_eq!(out.moment_body_nm.x, l, max_relative = 1e-12);
    assert_relative_eq!(
        out.rudder_yaw_moment_nm,
        q * S * B * -0.0698 * dr,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        out.force_body_n.y,
        q * S * 0.1574 * dr,
        max_relative = 1e-12
    );
}

#[test]
fn finite_at_zero_airspeed() {
    let a = AircraftParams::business_jet_a();
    let out = aero_forces(
        &a,
        &Environment::sea_level(),
        Vec3::ZERO,
        Vec3::ZERO,
        Vec3::new(0.3, 0.2, 0.1),
        0.1,
    );
    assert_eq!(out.force_body_n, Vec3::ZERO);
    assert_eq!(out.moment_body_nm, Vec3::ZERO);
}
