//! Plausibility on synthetic landings (calibration in docs/wear.md).

use rollout_wear::TreadParams;

use crate::common::{
    mf_dry, spin_up, typical_dry_landing, MAIN_LOAD_N, TOUCHDOWN_SPEED_M_S, ZERO_C_K,
};

#[test]
fn typical_dry_landing_wears_a_few_cubic_centimetres_within_the_archard_bracket() {
    let p = TreadParams::reference_main();
    let landing = typical_dry_landing(&p, MAIN_LOAD_N);
    let s = landing.model.state();
    let worn_cm3 = s.worn_volume_m3 * 1e6;
    // docs/model.md §10: 1–10 cm³ per main tire and landing.
    assert!((1.0..=10.0).contains(&worn_cm3), "worn {worn_cm3} cm³");
    // Braking slides λ·∫V dt = 0.05·875 m = 43.75 m, plus the spin-up's ≈ 1–2 m.
    let slid = s.sliding_distance_m;
    assert!((43.75..47.0).contains(&slid), "slid {slid} m");
    // Archard k_w·Fz·s/H with H between its values at the hottest reported touchdown peak,
    // 300 °C (S = 62 − 0.1·277 = 34.3), and at ambient, 15 °C (S = 62.8) — the tread is never
    // colder than the air nor, here, hotter than the spin-up peak.
    let gent =
        |shore: f64| 0.0981 * (56.0 + 7.62336 * shore) / (0.137505 * (254.0 - 2.54 * shore)) * 1e6;
    let per_m = p.wear_coefficient * MAIN_LOAD_N;
    let lower = per_m * slid / gent(62.8);
    let upper = per_m * slid / gent(34.3);
    assert!(
        (lower..=upper).contains(&s.worn_volume_m3),
        "worn {worn_cm3} cm³ outside [{}, {}]",
        lower * 1e6,
        upper * 1e6
    );
    // The 250–400 landings per tread of docs/model.md §10 is a service figure over a mix of
    // landings: k_w is calibrated to it in the coupled simulator's C7 mix (docs/wear.md §5),
    // where the touchdown loads and roll-outs are the aircraft's. This synthetic landing
    // (static load throughout, 875 m of braking) is harsher than the simulator's dry calm
    // landing (554 m, lift-relieved touchdown): a tread lasts 125–1,256 landings of it,
    // what the 1–10 cm³ band above says.
}

#[test]
fn touchdown_peak_surface_temperature_is_in_the_reported_range() {
    // Reported peaks 127 °C (F-16) to 300 °C (B747); plausibility band 80–300 °C.
    let p = TreadParams::reference_main();
    let landing = typical_dry_landing(&p, MAIN_LOAD_N);
    let peak_c = landing.spin_up.peak_surface_k - ZERO_C_K;
    assert!((80.0..=300.0).contains(&peak_c), "peak {peak_c} °C");
    // The spin-up gives the peak of the landing, within its first 0.1 s.
    assert!(landing.spin_up.peak_time_s < 0.1);
    assert!(landing.model.peaks().surface_k < landing.spin_up.peak_surface_k);
}

#[test]
fn touchdown_peak_stays_in_range_for_lighter_touchdown_loads() {
    // A lighter touchdown spins the wheel up more slowly (same ½Jω² of heat source), so the
    // heated layer has time to grow: cooler, but still above 80 °C down to half the static load.
    let p = TreadParams::reference_main();
    let mut last = f64::INFINITY;
    for load in [19_000.0, 14_000.0, 9_500.0] {
        let run = spin_up(&p, mf_dry, load, TOUCHDOWN_SPEED_M_S, 0.3, 1e-5);
        let peak_c = run.peak_surface_k - ZERO_C_K;
        assert!(
            (80.0..=300.0).contains(&peak_c),
            "load {load}: peak {peak_c} °C"
        );
        assert!(peak_c < last);
        last = peak_c;
    }
}

#[test]
fn nose_tire_spin_up_is_plausible() {
    // Nose: J = 0.3 kg·m², Re = 0.185 m; ½·0.3·(50/0.185)² = 10.96 kJ, static load 6,679 N.
    let p = TreadParams::reference_nose();
    p.validate().unwrap();
    let mut s = rollout_wear::TreadState::initial(crate::common::AMBIENT_K);
    let (j, re, v, load, h) = (0.3, 0.185, 50.0, 6_679.0, 1e-5);
    let mut omega = 0.0_f64;
    let mut peak = s.surface_temp_k;
    for _ in 0..30_000 {
        let lambda = (v - omega * re) / v;
        let c = rollout_wear::ContactSample::braking(
            load,
            v,
            lambda,
            mf_dry(lambda),
            crate::common::AMBIENT_K,
        );
        // Explicit Euler on the wheel is enough at h = 10 µs; the tread uses RK4.
        omega += -c.force_x_n * re / j * h;
        s = rollout_wear::rk4_step(&p, &s, &c, h);
        peak = peak.max(s.surface_temp_k);
    }
    assert!(
        (s.friction_work_j - 10_960.0).abs() < 0.02 * 10_960.0,
        "W = {}",
        s.friction_work_j
    );
    let peak_c = peak - ZERO_C_K;
    assert!((80.0..=300.0).contains(&peak_c), "nose peak {peak_c} °C");
}
