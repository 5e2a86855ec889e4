//! Property tests over random contact-sample sequences.

use proptest::prelude::*;
use rollout_wear::{stored_heat_j, ContactSample, TreadModel, TreadParams};

/// One random sample and its hold time.
fn sample() -> impl Strategy<Value = (ContactSample, f64)> {
    (
        (
            0.0..40_000.0_f64,
            0.0..0.05_f64,
            0.0..80.0_f64,
            -0.3..1.0_f64,
        ),
        (0.0..1.0_f64, -0.3..0.3_f64, 0.0..0.8_f64, 250.0..320.0_f64),
        (1e-4..0.05_f64, any::<bool>()),
    )
        .prop_map(
            |((load, defl, v, lambda), (mu, alpha, mu_y, amb), (dt, airborne))| {
                let load = if airborne { 0.0 } else { load };
                let mut c = ContactSample::braking(load, v, lambda, mu, amb);
                c.deflection_m = defl;
                c.slip_velocity_y_m_s = v * f64::tan(alpha);
                c.force_y_n = -mu_y * load * alpha.signum();
                (c, dt)
            },
        )
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn wear_grows_temperatures_stay_bounded_and_energy_balances(
        initial_k in 250.0..320.0_f64,
        history in prop::collection::vec(sample(), 1..40),
    ) {
        let p = TreadParams::reference_main();
        let mut m = TreadModel::new(p.clone(), initial_k).unwrap();
        let stored0 = stored_heat_j(&p, m.state());
        let mut coldest = initial_k;
        let mut prev = *m.state();
        for (c, dt) in &history {
            coldest = coldest.min(c.ambient_k);
            let s = *m.advance(c, *dt).unwrap();
            prop_assert!(s.is_finite());
            prop_assert!(s.worn_volume_m3 >= 0.0 && s.worn_volume_m3 >= prev.worn_volume_m3);
            prop_assert!(s.flat_spot_depth_m >= prev.flat_spot_depth_m);
            prop_assert!(s.surface_temp_k >= coldest - 1e-9, "T_s {} < {}", s.surface_temp_k, coldest);
            prop_assert!(s.bulk_temp_k >= coldest - 1e-9, "T_b {} < {}", s.bulk_temp_k, coldest);
            // Heat in is a fraction of the friction work; both accumulate.
            prop_assert!(s.heat_into_tire_j >= prev.heat_into_tire_j);
            prop_assert!(s.heat_into_tire_j <= s.friction_work_j * (1.0 + 1e-12) + 1e-12);
            // Bookkeeping: stored heat changed by heat in − convection − heat carried by debris (to RK4 truncation;
            // a missing term would show at the percent level).
            let stored = stored_heat_j(&p, &s);
            let balance = s.heat_into_tire_j - s.convected_heat_j - s.ablated_heat_j;
            let scale = 1.0 + s.heat_into_tire_j + s.convected_heat_j.abs() + s.ablated_heat_j.abs();
            prop_assert!(((stored - stored0) - balance).abs() <= 1e-6 * scale,
                "stored change {} vs balance {}", stored - stored0, balance);
            prev = s;
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    /// The heated-area law (1 − λ)^n evaluated through square roots for n = 1/4 and 1/2 (and
    /// as is for n = 1) agrees with the general power `powf` to a few ulps.
    #[test]
    fn heated_fraction_target_square_root_forms_match_powf(
        lambda in 0.0..1.0_f64,
        n_index in 0usize..3,
    ) {
        let n = [0.25, 0.5, 1.0][n_index];
        let mut p = TreadParams::reference_main();
        p.heated_area_exponent = n;
        let oracle = (1.0 - lambda).powf(n);
        let got = rollout_wear::heated_fraction_target(&p, lambda);
        prop_assert!((got - oracle).abs() <= 4.0 * f64::EPSILON * oracle, "λ {lambda} n {n}: {got} vs {oracle}");
    }
}
