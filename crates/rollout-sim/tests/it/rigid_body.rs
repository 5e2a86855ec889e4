//! Rigid-body equations: torque-free motion conserves energy and angular momentum; the
//! Euler kinematics agree with finite differences of the rotation matrix.

use approx::assert_relative_eq;
use rollout_sim::{
    rigid_body_derivative, rk4_step, Attitude, MassProperties, RigidBodyState, Vec3,
};

fn mass() -> MassProperties {
    MassProperties::new(4536.0, 95.0, 35_926.5, 33_940.7, 67_085.5, 3_418.17)
}

#[test]
fn torque_free_rotation_conserves_energy_and_angular_momentum() {
    let mp = mass();
    let mut s = RigidBodyState {
        rates_body_rad_s: Vec3::new(0.3, 0.1, -0.2),
        ..Default::default()
    };
    let momentum = |s: &RigidBodyState| {
        let w = s.rates_body_rad_s;
        let hb = Vec3::new(
            mp.ixx_kg_m2 * w.x - mp.ixz_kg_m2 * w.z,
            mp.iyy_kg_m2 * w.y,
            mp.izz_kg_m2 * w.z - mp.ixz_kg_m2 * w.x,
        );
        Attitude::new(s.euler_rad).body_to_runway(hb)
    };
    let (e0, h0) = (mp.kinetic_energy_j(&s), momentum(&s));
    let h = 1e-3;
    for k in 0..2000 {
        s = rk4_step(k as f64 * h, s, h, |_, y: &RigidBodyState| {
            let att = Attitude::new(y.euler_rad);
            (
                rigid_body_derivative(&mp, y, &att, Vec3::ZERO, Vec3::ZERO),
                (),
            )
        })
        .0;
    }
    assert_relative_eq!(mp.kinetic_energy_j(&s), e0, max_relative = 1e-8);
    let h1 = momentum(&s);
    assert!((h1 - h0).norm() < 1e-6 * h0.norm());
}

#[test]
fn euler_rates_match_finite_differences_of_the_rotation() {
    // Ṙ = R·[ω]×: compare R(e + ė·dt) with R(e)·(I + [ω]× dt).
    let e = Vec3::new(0.05, -0.03, 0.4);
    let w = Vec3::new(0.02, -0.01, 0.07);
    let dt = 1e-6;
    let att = Attitude::new(e);
    let e2 = e + att.euler_rates(w) * dt;
    let att2 = Attitude::new(e2);
    for axis in [
        Vec3::new(1.0, 0.0, 0.0),
        Vec3::new(0.0, 1.0, 0.0),
        Vec3::new(0.0, 0.0, 1.0),
    ] {
        let expected = att.body_to_runway(axis + w.cross(axis) * dt);
        let got = att2.body_to_runway(axis);
        assert!((expected - got).norm() < 1e-10, "{expected:?} vs {got:?}");
    }
}

#[test]
fn rotation_is_orthonormal_and_inverse_is_transpose() {
    let att = Attitude::new(Vec3::new(0.1, 0.2, -1.3));
    let v = Vec3::new(1.0, -2.0, 0.5);
    let back = att.runway_to_body(att.body_to_runway(v));
    assert!((back - v).norm() < 1e-14);
    assert_relative_eq!(att.body_to_runway(v).norm(), v.norm(), max_relative = 1e-14);
}
