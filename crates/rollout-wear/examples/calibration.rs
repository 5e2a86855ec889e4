//! Prints the calibration figures of docs/wear.md: touchdown spin-up peaks against load and
//! speed, the synthetic typical dry landing, and a locked-wheel skid.
//!
//! Run with `cargo run --release -p rollout-wear --example calibration`.

use rollout_wear::{rates, ContactSample, TreadModel, TreadParams, TreadState};

/// ISA sea-level ambient \[K\].
const AMBIENT_K: f64 = 288.15;
/// Celsius offset \[K\].
const ZERO_C_K: f64 = 273.15;

/// Pacejka longitudinal dry curve (docs/model.md §6.1, Table 2.1).
fn mf_dry(lambda: f64) -> f64 {
    let (b, c, d, e) = (6.5, 1.346, 0.86, -4.0);
    let x = b * lambda;
    d * (c * (x - e * (x - x.atan())).atan()).sin()
}

/// Spin-up from rest at constant speed; returns (end state, peak surface K, time of peak s).
fn spin_up(p: &TreadParams, j: f64, re: f64, load: f64, v: f64) -> (TreadState, f64, f64) {
    let h = 1e-5;
    let mut s = TreadState::initial(AMBIENT_K);
    let mut omega = 0.0_f64;
    let mut peak = (s.surface_temp_k, 0.0);
    let f = |omega: f64, s: &TreadState| {
        let lambda = (v - omega * re) / v;
        let c = ContactSample::braking(load, v, lambda, mf_dry(lambda), AMBIENT_K);
        (-c.force_x_n * re / j, rates(p, s, &c))
    };
    for i in 0..30_000 {
        let (a1, k1) = f(omega, &s);
        let (a2, k2) = f(omega + a1 * h / 2.0, &(s + k1 * (h / 2.0)));
        let (a3, k3) = f(omega + a2 * h / 2.0, &(s + k2 * (h / 2.0)));
        let (a4, k4) = f(omega + a3 * h, &(s + k3 * h));
        omega += (a1 + 2.0 * a2 + 2.0 * a3 + a4) * h / 6.0;
        s = s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        if s.surface_temp_k > peak.0 {
            peak = (s.surface_temp_k, (i + 1) as f64 * h);
        }
    }
    (s, peak.0, peak.1)
}

fn main() {
    let main_tire = TreadParams::reference_main();
    println!("touchdown spin-up, main tire (J 1.2 kg·m², Re 0.25 m, Pacejka dry):");
    println!("  load_N  speed_m_s  W_J     heat_in_J  peak_C  t_peak_ms");
    for (load, v) in [
        (19_000.0, 50.0),
        (14_000.0, 50.0),
        (9_500.0, 50.0),
        (5_000.0, 50.0),
        (19_000.0, 40.0),
        (19_000.0, 60.0),
    ] {
        let (s, peak, t) = spin_up(&main_tire, 1.2, 0.25, load, v);
        println!(
            "  {load:6.0}  {v:9.0}  {:6.0}  {:9.0}  {:6.1}  {:9.1}",
            s.friction_work_j,
            s.heat_into_tire_j,
            peak - ZERO_C_K,
            t * 1e3
        );
    }
    let nose = TreadParams::reference_nose();
    let (s, peak, _) = spin_up(&nose, 0.3, 0.185, 6_679.0, 50.0);
    println!(
        "nose tire (J 0.3, Re 0.185, 6,679 N, 50 m/s): W {:.0} J, heat in {:.0} J, peak {:.1} °C",
        s.friction_work_j,
        s.heat_into_tire_j,
        peak - ZERO_C_K
    );

    println!("typical dry landing (spin-up + 35 s at λ 0.05, μ 0.39, 50 → 0 m/s, 100 Hz):");
    for load in [19_000.0, 14_000.0] {
        let (s0, peak, _) = spin_up(&main_tire, 1.2, 0.25, load, 50.0);
        let mut m = TreadModel::with_state(main_tire.clone(), s0).expect("valid preset");
        let n = 3_500;
        for i in 0..n {
            let v = 50.0 * (1.0 - (i as f64 + 0.5) / f64::from(n));
            m.advance(
                &ContactSample::braking(load, v, 0.05, 0.39, AMBIENT_K),
                0.01,
            )
            .expect("valid sample");
        }
        let s = m.state();
        println!(
            "  {load:.0} N: worn {:.2} cm³ (spin-up {:.2}), slid {:.1} m, friction work {:.0} kJ, \
             heat in {:.0} kJ, peak {:.0} °C (braking phase max {:.0} °C), end T_s {:.0} °C \
             T_b {:.0} °C, {:.0} landings per tread",
            s.worn_volume_m3 * 1e6,
            s0.worn_volume_m3 * 1e6,
            s.sliding_distance_m,
            s.friction_work_j / 1e3,
            s.heat_into_tire_j / 1e3,
            peak - ZERO_C_K,
            m.peaks().surface_k - ZERO_C_K,
            s.surface_temp_k - ZERO_C_K,
            s.bulk_temp_k - ZERO_C_K,
            main_tire.critical_volume_m3() / s.worn_volume_m3
        );
    }

    let mut m = TreadModel::new(main_tire.clone(), AMBIENT_K).expect("valid preset");
    let mut c = ContactSample::braking(19_000.0, 40.0, 1.0, mf_dry(1.0), AMBIENT_K);
    c.deflection_m = 0.0236;
    for _ in 0..100 {
        m.advance(&c, 0.01).expect("valid sample");
    }
    let s = m.state();
    println!(
        "locked skid 1 s at 40 m/s, 19 kN: worn {:.2} cm³, flat spot {:.3} mm, peak {:.0} °C",
        s.worn_volume_m3 * 1e6,
        s.flat_spot_depth_m * 1e3,
        m.peaks().surface_k - ZERO_C_K
    );
}
