//! Heat generation: friction power, the Blok partition and its integral.

use approx::assert_relative_eq;
use rollout_wear::{heat_partition, ContactSample, TreadModel, TreadParams};

use crate::common::{blok_partition, mf_dry, spin_up, AMBIENT_K, MAIN_LOAD_N};

#[test]
fn equal_contact_times_give_the_concrete_partition_of_about_0_3() {
    // docs/model.md §10: ≈ 0.3 on concrete at equal contact times. Hand calculation:
    // e_t = sqrt(0.24·1150·1900) = 724.2, e_r = sqrt(1.4·2300·880) = 1683.3,
    // η = 724.2/(724.2 + 1683.3) = 0.3008.
    let p = TreadParams::reference_main();
    assert_relative_eq!(heat_partition(&p, 0.0), 0.3008, max_relative = 1e-3);
    assert_relative_eq!(p.equal_time_partition(), 0.3008, max_relative = 1e-3);
}

#[test]
fn partition_falls_as_the_wheel_stops_turning() {
    // The runway takes most of the heat while the tread barely turns (docs/model.md §10).
    let p = TreadParams::reference_main();
    let mut last = f64::INFINITY;
    for i in 0..=20 {
        let lambda = -0.5 + 1.5 * f64::from(i) / 20.0;
        let eta = heat_partition(&p, lambda);
        assert!(eta < last, "η({lambda}) = {eta} not below {last}");
        assert!(eta > 0.0 && eta < 1.0);
        last = eta;
    }
    // Locked: η = 1/(1 + 2.3244·sqrt(401)) = 0.0210.
    assert_relative_eq!(heat_partition(&p, 1.0), 0.0210, max_relative = 5e-3);
}

#[test]
fn heat_into_tire_is_partition_times_friction_work_at_constant_slip() {
    // 2 s at Fz = 19 kN, V = 30 m/s, λ = 0.1, μ = 0.5: W = μ·Fz·λ·V·t = 57,000 J.
    let p = TreadParams::reference_main();
    let mut m = TreadModel::new(p.clone(), AMBIENT_K).unwrap();
    let c = ContactSample::braking(MAIN_LOAD_N, 30.0, 0.1, 0.5, AMBIENT_K);
    for _ in 0..200 {
        m.advance(&c, 0.01).unwrap();
    }
    let s = m.state();
    assert_relative_eq!(s.friction_work_j, 57_000.0, max_relative = 1e-9);
    let eta = blok_partition(&p, 0.1);
    assert_relative_eq!(s.heat_into_tire_j, eta * 57_000.0, max_relative = 0.01);
}

#[test]
fn heat_into_tire_is_partition_times_friction_power_integrated_over_a_spin_up() {
    // λ sweeps 1 → 0, so η varies; the oracle integrates η(λ)·|Fx·Vsx| by trapezoids with the
    // Blok formula written out in the test.
    let p = TreadParams::reference_main();
    let run = spin_up(&p, mf_dry, MAIN_LOAD_N, 50.0, 0.2, 1e-5);
    assert_relative_eq!(
        run.state.heat_into_tire_j,
        run.oracle_heat_j,
        max_relative = 0.01
    );
    assert!(run.state.heat_into_tire_j < 0.31 * run.state.friction_work_j);
}

#[test]
fn lateral_slip_heats_like_longitudinal_slip() {
    // Q̇ = |Fx·Vsx| + |Fy·Vsy|: a pure side slip of 3 m/s at Fy = −6 kN gives 18 kW.
    let p = TreadParams::reference_main();
    let mut c = ContactSample::airborne(AMBIENT_K);
    c.load_n = 15_000.0;
    c.rolling_speed_m_s = 40.0;
    c.slip_velocity_y_m_s = 3.0;
    c.force_y_n = -6_000.0;
    let e = rollout_wear::evaluate(&p, &rollout_wear::TreadState::initial(AMBIENT_K), &c);
    assert_relative_eq!(e.friction_power_w, 18_000.0, max_relative = 1e-12);
    assert_relative_eq!(e.heat_into_tire_w, 0.3008 * 18_000.0, max_relative = 1e-3);
}
