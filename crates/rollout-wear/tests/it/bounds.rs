//! Physical bounds of the tread model under the conditions that broke it in the jet life: a
//! locked main wheel of a dispersed steering-failure landing (1,982 cm³ worn in one landing, a
//! layer at 1.8e51 K), whose RK4 stages handed the tread wheel-centre speeds of 10⁵–10⁷ m/s.

use approx::assert_relative_eq;
use rollout_wear::{
    rates, stored_heat_j, ContactSample, TreadModel, TreadParams, TreadState, WearError,
    MAX_SPEED_M_S,
};

use crate::common::{AMBIENT_K, ZERO_C_K};

/// Gent's relation written out from docs/model.md §10 [Pa].
fn gent_pa(shore: f64) -> f64 {
    0.0981 * (56.0 + 7.62336 * shore) / (0.137505 * (254.0 - 2.54 * shore)) * 1e6
}

/// Shore A law of docs/model.md §10 for the reference tread, S = 62 − 0.1·(T − 23 °C).
fn shore_a(temperature_c: f64) -> f64 {
    62.0 - 0.1 * (temperature_c - 23.0)
}

/// Decomposition temperature of the tread rubber, 400 °C (thermogravimetry of tire rubber:
/// NR mass-loss peak ≈ 380 °C, SBR/BR 440–460 °C, Williams & Besler, Fuel 74, 1995).
const DECOMPOSITION_C: f64 = 400.0;

/// The locked right main wheel of the dispersed steering-failure landing (life run, seed 1,
/// `dry-constant-gust-failure-dispersed-3`, t = 8.594 s): Fz = 36.6 kN, ground speed 34 m/s,
/// Fx = 27.7 kN, so μ = 0.757 (the dry Pacejka curve at λ = 1, docs/model.md §6.1).
const LOCK_LOAD_N: f64 = 36_600.0;
const LOCK_SPEED_M_S: f64 = 34.0;
const LOCK_MU: f64 = 0.757;

#[test]
fn locked_skid_to_rest_wears_at_most_the_archard_volume_at_the_hottest_admissible_hardness() {
    // The wheel locks at the touchdown speed V0 = 50 m/s (docs/model.md §3) under the load of the
    // life run's locked wheel and stays locked to rest under a constant deceleration of
    // 3 m/s² (≈ 0.3 g, hard braking): it slides s = V0²/(2a) = 416.7 m in 16.7 s. Archard with
    // the hardness never below H(T_dec) bounds the worn volume by k_w·Fz·s/H(T_dec); the
    // rubber never harder than at ambient bounds it from below by k_w·Fz·s/H(T_a).
    //
    // Twice: with the default T_dec = 400 °C, where the worn-off hot rubber carries enough
    // heat away to keep this skid's layer below the limit, and with a compound decomposing at
    // 300 °C, where the layer reaches the limit and is pinned there.
    for (t_dec_c, pinned) in [(DECOMPOSITION_C, false), (300.0, true)] {
        let mut p = TreadParams::reference_main();
        p.decomposition_temp_k = t_dec_c + ZERO_C_K;
        let v0 = 50.0;
        let decel = 3.0;
        let duration = v0 / decel;
        let distance = v0 * v0 / (2.0 * decel);
        let n = 16_000;
        let dt = duration / n as f64;
        let mut m = TreadModel::new(p.clone(), AMBIENT_K).unwrap();
        let stored0 = stored_heat_j(&p, m.state());
        for i in 0..n {
            let v = v0 * (1.0 - (i as f64 + 0.5) / n as f64);
            let c = ContactSample::braking(LOCK_LOAD_N, v, 1.0, LOCK_MU, AMBIENT_K);
            m.advance(&c, dt).unwrap();
        }
        let s = *m.state();
        assert_relative_eq!(s.sliding_distance_m, distance, max_relative = 1e-6);

        let h_min = gent_pa(shore_a(t_dec_c)); // 400 °C: S = 24.3, 0.895 MPa
        let h_cold = gent_pa(shore_a(AMBIENT_K - ZERO_C_K));
        let upper = p.wear_coefficient * LOCK_LOAD_N * distance / h_min;
        let lower = p.wear_coefficient * LOCK_LOAD_N * distance / h_cold;
        assert!(
            s.worn_volume_m3 <= upper * (1.0 + 1e-9),
            "T_dec {t_dec_c} °C: worn {:.2} cm³ above the Archard bound {:.2} cm³",
            s.worn_volume_m3 * 1e6,
            upper * 1e6
        );
        assert!(s.worn_volume_m3 >= lower);
        // One skid cannot wear through the tread (critical volume 1,256 cm³): at k_w = 2.2e-5
        // and 400 °C, 2.2e-5·36,600 N·416.7 m/0.895 MPa = 375 cm³ at most.
        assert!(upper < 0.5 * p.critical_volume_m3());

        // The layer never exceeds the decomposition temperature; with the 300 °C compound
        // the skid is long enough to reach it.
        let peak_c = m.peaks().surface_k - ZERO_C_K;
        assert!(peak_c <= t_dec_c + 0.5, "peak {peak_c} °C");
        if pinned {
            assert!(peak_c > t_dec_c - 10.0, "peak {peak_c} °C");
        }

        // Locked throughout: all the wear is flat spot over the footprint Fz/p.
        let footprint = LOCK_LOAD_N / p.inflation_pressure_pa;
        assert_relative_eq!(
            s.flat_spot_depth_m,
            s.worn_volume_m3 / footprint,
            max_relative = 1e-6
        );

        // Energy: what the pinned layer does not store leaves with the decomposition products.
        let balance = s.heat_into_tire_j - s.convected_heat_j - s.ablated_heat_j;
        let stored = stored_heat_j(&p, &s) - stored0;
        assert!((stored - balance).abs() <= 1e-6 * s.heat_into_tire_j);
    }
}

/// A sample with every field given (the recorded contact of one RK4 stage).
fn stage(vx: f64, vsx: f64, vsy: f64, fx: f64, fy: f64, lambda: f64) -> ContactSample {
    ContactSample {
        load_n: LOCK_LOAD_N,
        deflection_m: 0.0,
        rolling_speed_m_s: vx,
        slip_velocity_x_m_s: vsx,
        slip_velocity_y_m_s: vsy,
        force_x_n: fx,
        force_y_n: fy,
        slip_ratio: lambda,
        ambient_k: AMBIENT_K,
    }
}

#[test]
fn rk4_stages_with_unphysical_speeds_keep_the_tread_within_its_energy_and_wear_bounds() {
    // One caller RK4 step (h = 1e-4 s) at the lock of the life run, with the stage samples the
    // simulator produced there: stage 1 physical (the wheel at 41.6 rad/s, 25° slip angle,
    // Vx = 34·cos 25° = 30.8 m/s), stages 2–4 from a stiff vehicle transient with wheel-centre
    // speeds of −2.3e5, 4.7e7 and −2.0e4 m/s. The state is the recorded one (layer at 302 °C).
    let p = TreadParams::reference_main();
    let h = 1e-4;
    let vx = LOCK_SPEED_M_S * 25f64.to_radians().cos();
    let samples = [
        stage(
            vx,
            vx - 41.6 * 0.25,
            vx * 25f64.to_radians().tan(),
            17_985.0,
            -11_392.0,
            0.66,
        ),
        stage(-234_579.5, -234_585.7, 15.4, 27_735.4, -1.6, -1.0),
        stage(46_971_551.8, 46_971_545.6, 63.8, -27_735.3, 0.0, 1.0),
        stage(-20_034.8, -20_040.4, -5.7, 27_692.3, 7.0, -1.0),
    ];
    let mut s0 = TreadState::initial(AMBIENT_K);
    s0.surface_temp_k = 575.48;
    s0.bulk_temp_k = 291.91;
    s0.heated_fraction = 0.9287;
    s0.contact_time_s = 8.5938;
    s0.worn_volume_m3 = 5.59e-6;
    let k1 = rates(&p, &s0, &samples[0]);
    let k2 = rates(&p, &(s0 + k1 * (h / 2.0)), &samples[1]);
    let k3 = rates(&p, &(s0 + k2 * (h / 2.0)), &samples[2]);
    let k4 = rates(&p, &(s0 + k3 * h), &samples[3]);
    let s = s0 + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    assert!(s.is_finite());

    // No contact slides faster than the admissible speed: per step at most
    // k_w·Fz·sqrt(2)·V_max·h/H(T_dec) of rubber, and (η ≤ 1) at most
    // max(|Fx| + |Fy|)·V_max·h of heat.
    let h_min = gent_pa(shore_a(DECOMPOSITION_C));
    let v_max = MAX_SPEED_M_S;
    let wear_bound = p.wear_coefficient * LOCK_LOAD_N * 2f64.sqrt() * v_max * h / h_min;
    let worn = s.worn_volume_m3 - s0.worn_volume_m3;
    assert!(
        worn > 0.0 && worn <= wear_bound,
        "worn {worn:e} m³ in one step"
    );
    let force = samples
        .iter()
        .map(|c| c.force_x_n.abs() + c.force_y_n.abs())
        .fold(0.0, f64::max);
    let heat = s.heat_into_tire_j - s0.heat_into_tire_j;
    assert!(heat > 0.0 && heat <= force * v_max * h);
    // The bulk cannot gain more than the heat that entered the tire plus the excess the layer
    // held, at most ρc·A_band·(t_tread/2)·(T_s − T_b) (layer no wider than the band, no deeper
    // than half the tread).
    let rho_c = p.rubber_density_kg_m3 * p.rubber_specific_heat_j_kgk;
    let band = std::f64::consts::PI * p.outside_diameter_m * p.tread_width_m;
    let c_bulk = rho_c * band * p.tread_thickness_m;
    let layer_excess =
        rho_c * band * p.tread_thickness_m / 2.0 * (s0.surface_temp_k - s0.bulk_temp_k);
    assert!((s.bulk_temp_k - s0.bulk_temp_k) * c_bulk <= heat + layer_excess);
    // The heated fraction stays a fraction, the layer below its decomposition temperature.
    assert!((0.0..=1.0).contains(&s.heated_fraction));
    assert!(s.surface_temp_k <= DECOMPOSITION_C + ZERO_C_K + 1.0);
}

#[test]
fn samples_faster_than_the_admissible_speed_are_rejected() {
    let mut c = ContactSample::braking(19_000.0, 50.0, 0.1, 0.5, AMBIENT_K);
    assert_eq!(c.validate(), Ok(()));
    c.rolling_speed_m_s = 4.7e7;
    assert!(matches!(
        c.validate(),
        Err(WearError::OutOfRange { name: "rolling_speed_m_s", value, max, .. })
            if value > 1e7 && (max - MAX_SPEED_M_S).abs() < 1e-12
    ));
    let mut c = ContactSample::braking(19_000.0, 50.0, 0.1, 0.5, AMBIENT_K);
    c.slip_velocity_y_m_s = -200.0;
    assert!(matches!(
        c.validate(),
        Err(WearError::OutOfRange {
            name: "slip_velocity_y_m_s",
            ..
        })
    ));
    let mut p = TreadParams::reference_main();
    p.decomposition_temp_k = 250.0; // below room temperature
    assert!(matches!(
        p.validate(),
        Err(WearError::OutOfRange {
            name: "decomposition_temp_k",
            ..
        })
    ));
}
