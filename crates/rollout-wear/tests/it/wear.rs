//! Archard wear, hardness and their dependence on temperature and slip.

use approx::assert_relative_eq;
use rollout_wear::{evaluate, ContactSample, TreadModel, TreadParams, TreadState};

use crate::common::AMBIENT_K;

/// Gent's relation written out from docs/model.md §10 [Pa].
fn gent_pa(shore: f64) -> f64 {
    0.0981 * (56.0 + 7.62336 * shore) / (0.137505 * (254.0 - 2.54 * shore)) * 1e6
}

#[test]
fn hardness_follows_shore_a_and_gent() {
    let p = TreadParams::reference_main();
    // 23 °C: S = 62, E = 0.0981·528.65/(0.137505·96.52) MPa = 3.908 MPa.
    assert_relative_eq!(p.hardness_pa(296.15), 3.908e6, max_relative = 1e-3);
    // 100 °C: S = 62 − 0.1·77 = 54.3.
    assert_relative_eq!(p.hardness_pa(373.15), gent_pa(54.3), max_relative = 1e-12);
}

#[test]
fn hardness_falls_and_wear_rate_rises_with_temperature() {
    let p = TreadParams::reference_main();
    let c = ContactSample::braking(19_000.0, 40.0, 0.1, 0.5, AMBIENT_K);
    let mut last_h = f64::INFINITY;
    let mut last_w = 0.0;
    for i in 0..12 {
        let t = 250.0 + 25.0 * f64::from(i);
        let mut s = TreadState::initial(AMBIENT_K);
        s.surface_temp_k = t;
        let e = evaluate(&p, &s, &c);
        assert!(
            e.hardness_pa < last_h,
            "H({t}) = {} not below {last_h}",
            e.hardness_pa
        );
        assert!(e.wear_rate_m3_s > last_w, "wear rate not rising at {t} K");
        last_h = e.hardness_pa;
        last_w = e.wear_rate_m3_s;
    }
}

#[test]
fn wear_rate_rises_with_slip_ratio() {
    let p = TreadParams::reference_main();
    let s = TreadState::initial(AMBIENT_K);
    let mut last = 0.0;
    for lambda in [0.01, 0.03, 0.05, 0.1, 0.2, 0.4, 0.7, 1.0] {
        let c = ContactSample::braking(19_000.0, 40.0, lambda, 0.6, AMBIENT_K);
        let w = evaluate(&p, &s, &c).wear_rate_m3_s;
        assert!(w > last, "wear rate at λ = {lambda} not above {last}");
        last = w;
    }
}

#[test]
fn constant_slip_skid_at_constant_temperature_wears_the_archard_volume() {
    // The tread is kept at 20 °C by reporting no friction force (no heat input): the wear law
    // is then isolated. Fz = 15 kN, Vsx = 0.3·20 = 6 m/s for 5 s: s = 30 m,
    // V = k·Fn·s/H(20 °C), H from S = 62 − 0.1·(20 − 23) = 62.3.
    let p = TreadParams::reference_main();
    let ambient = 293.15;
    let mut m = TreadModel::new(p.clone(), ambient).unwrap();
    let mut c = ContactSample::braking(15_000.0, 20.0, 0.3, 0.0, ambient);
    c.force_x_n = 0.0;
    let expected_per_m = p.wear_coefficient * 15_000.0 / gent_pa(62.3);
    for _ in 0..250 {
        m.advance(&c, 0.01).unwrap();
    }
    assert_relative_eq!(m.state().sliding_distance_m, 15.0, max_relative = 1e-9);
    // Linear in distance (McCarty, NASA TN D-6963): half way, half the volume.
    assert_relative_eq!(
        m.state().worn_volume_m3,
        expected_per_m * 15.0,
        max_relative = 1e-9
    );
    for _ in 0..250 {
        m.advance(&c, 0.01).unwrap();
    }
    assert_relative_eq!(
        m.state().worn_volume_m3,
        expected_per_m * 30.0,
        max_relative = 1e-9
    );
    assert_relative_eq!(m.state().surface_temp_k, ambient, epsilon = 1e-9);
}

#[test]
fn locked_skid_wears_a_flat_spot_of_volume_over_footprint() {
    // λ = 1 at 30 m/s, Fz = 19 kN, δ = 0.0236 m: A = 2.3·sqrt(0.146·0.559)·0.0236 = 0.015507 m².
    let p = TreadParams::reference_main();
    let mut m = TreadModel::new(p, AMBIENT_K).unwrap();
    let mut c = ContactSample::braking(19_000.0, 30.0, 1.0, 0.757, AMBIENT_K);
    c.deflection_m = 0.0236;
    for _ in 0..50 {
        m.advance(&c, 0.01).unwrap();
    }
    let s = m.state();
    let area = 2.3 * (0.146_f64 * 0.559).sqrt() * 0.0236;
    assert!(s.worn_volume_m3 > 0.0);
    assert_relative_eq!(
        s.flat_spot_depth_m * area,
        s.worn_volume_m3,
        max_relative = 1e-9
    );
}

#[test]
fn rolling_below_the_lock_threshold_wears_no_flat_spot() {
    let p = TreadParams::reference_main();
    let mut m = TreadModel::new(p, AMBIENT_K).unwrap();
    let c = ContactSample::braking(19_000.0, 30.0, 0.2, 0.8, AMBIENT_K);
    for _ in 0..100 {
        m.advance(&c, 0.01).unwrap();
    }
    assert!(m.state().worn_volume_m3 > 0.0);
    assert!(m.state().flat_spot_depth_m.abs() < 1e-30);
}
