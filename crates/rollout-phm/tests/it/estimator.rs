//! PHM estimator against analytic friction-work and Archard integrals on synthetic records.

use approx::assert_relative_eq;
use rollout_phm::{
    DirectionalChannels, LandingRecord, PhmModel, PhmParams, RunwayCondition, SampledSignal,
    TireChannel, TirePosition,
};

/// The thesis longitudinal Magic-Formula curve, written out again from docs/model.md §6.1 so the
/// test does not reuse the crate's implementation.
fn mf(b: f64, c: f64, d: f64, e: f64, x: f64) -> f64 {
    d * (c * (b * x - e * (b * x - (b * x).atan())).atan()).sin()
}
fn mu_dry(x: f64) -> f64 {
    mf(6.5, 1.346, 0.86, -4.0, x)
}
fn mu_wet(x: f64) -> f64 {
    mf(10.5, 1.323, 0.43, -1.2, x)
}

/// Composite Simpson rule with `n` (even) intervals: an independent quadrature in λ.
fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let inner: f64 = (1..n)
        .map(|i| f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 })
        .sum();
    (f(a) + inner + f(b)) * h / 3.0
}

const RE_M: f64 = 0.25;

fn record(
    runway: RunwayCondition,
    dt: f64,
    v: Vec<f64>,
    omega: Vec<f64>,
    load: Vec<f64>,
    pressure: Vec<f64>,
) -> LandingRecord {
    LandingRecord {
        runway,
        sample_interval_s: dt,
        ground_speed_m_s: v,
        tires: vec![TireChannel {
            name: "main-left".into(),
            rolling_radius_m: RE_M,
            wheel_speed_rad_s: omega,
            brake_pressure_pa: pressure,
            normal_load_n: load,
            position: None,
        }],
        directional: None,
        outside_air_temperature_c: None,
    }
}

fn wear_factor() -> f64 {
    let p = PhmParams::reference();
    p.wear_coefficient / p.reference_hardness_pa
}

#[test]
fn spec_check_values_of_the_reduced_curve() {
    // docs/model.md §6.1 [D]: dry μ(0.05) = 0.393, μ(1) = 0.757; wet μ(0.05) = 0.274.
    let p = PhmParams::reference();
    assert_relative_eq!(p.dry_curve.mu(0.05), 0.393, epsilon = 5e-4);
    assert_relative_eq!(p.dry_curve.mu(1.0), 0.757, epsilon = 5e-4);
    assert_relative_eq!(p.wet_curve.mu(0.05), 0.274, epsilon = 5e-4);
    // Odd in slip.
    assert_relative_eq!(p.dry_curve.mu(-0.1), -p.dry_curve.mu(0.1), epsilon = 1e-15);
}

#[test]
fn constant_slip_and_load_give_mu_fz_slip_v_t() {
    // 2 s at V = 50 m/s, λ = 0.05 (ω·Re = 47.5 m/s), Fz = 18 kN, 1 ms samples, brakes on.
    let (v, slip, fz, dt, n) = (50.0, 0.05, 18_000.0, 1e-3, 2001);
    let t = (n - 1) as f64 * dt;
    for (runway, mu) in [
        (RunwayCondition::Dry, mu_dry(slip)),
        (RunwayCondition::Wet, mu_wet(slip)),
    ] {
        let rec = record(
            runway,
            dt,
            vec![v; n],
            vec![v * (1.0 - slip) / RE_M; n],
            vec![fz; n],
            vec![5e6; n],
        );
        let est = PhmModel::reference().estimate(&rec).unwrap();
        let tire = est.tire("main-left").unwrap();
        // W = μ(λ)·Fz·λ·V·t (dry: 0.393 · 18 kN · 2.5 m/s · 2 s ≈ 35.4 kJ).
        assert_relative_eq!(
            tire.friction_work_j,
            mu * fz * slip * v * t,
            max_relative = 1e-12
        );
        assert_relative_eq!(
            tire.braked_friction_work_j,
            tire.friction_work_j,
            max_relative = 1e-12
        );
        // Archard: ΔV = (k/H)·Fz·λ·V·t; sliding distance λ·V·t = 5 m.
        assert_relative_eq!(
            tire.frozen_hardness_worn_volume_m3,
            wear_factor() * fz * slip * v * t,
            max_relative = 1e-12
        );
        assert_relative_eq!(tire.sliding_distance_m, 5.0, max_relative = 1e-12);
        assert_relative_eq!(tire.locked_time_s, 0.0);
    }
}

/// Exponential spin-up: ω(t)·Re = V·(1 − e^(−t/τ)), i.e. λ(t) = e^(−t/τ), at constant V and Fz.
/// Substituting λ = e^(−t/τ), dt = −τ·dλ/λ:
///   W = ∫₀ᵀ μ(λ)·Fz·λ·V dt = Fz·V·τ·∫_{λ(T)}^{1} μ(λ) dλ,
///   ΔV = (k/H)·∫₀ᵀ Fz·λ·V dt = (k/H)·Fz·V·τ·(1 − e^(−T/τ)).
fn spin_up(dt: f64) -> (LandingRecord, f64, f64, f64) {
    let (v, fz, tau, t_end) = (55.0, 15_000.0, 0.01, 0.2);
    let n = (t_end / dt).round() as usize + 1;
    let omega = (0..n)
        .map(|i| v * (1.0 - (-(i as f64 * dt) / tau).exp()) / RE_M)
        .collect();
    let rec = record(
        RunwayCondition::Dry,
        dt,
        vec![v; n],
        omega,
        vec![fz; n],
        vec![],
    );
    let lambda_end = (-t_end / tau).exp();
    let work = fz * v * tau * simpson(mu_dry, lambda_end, 1.0, 20_000);
    let worn = wear_factor() * fz * v * tau * (1.0 - lambda_end);
    // Spin-up ends at λ = 0.02 (reference threshold): t = τ·ln 50.
    let spin_up_work = fz * v * tau * simpson(mu_dry, 0.02, 1.0, 20_000);
    (rec, work, worn, spin_up_work)
}

#[test]
fn exponential_spin_up_matches_the_analytic_friction_work() {
    let (rec, work, worn, spin_up_work) = spin_up(1e-4);
    let est = PhmModel::reference().estimate(&rec).unwrap();
    let tire = &est.tires[0];
    // ≈ 15 kN · 55 m/s · 0.01 s · ∫μ dλ ≈ 6 kJ; trapezoid error O((dt/τ)²) ≈ 1e-4.
    assert_relative_eq!(tire.friction_work_j, work, max_relative = 2e-4);
    assert_relative_eq!(
        tire.frozen_hardness_worn_volume_m3,
        worn,
        max_relative = 2e-4
    );
    assert_relative_eq!(
        tire.spin_up_friction_work_j,
        spin_up_work,
        max_relative = 2e-3
    );
    assert_relative_eq!(tire.braked_friction_work_j, 0.0);
}

#[test]
fn one_khz_sampling_resolves_a_10_ms_spin_up_within_one_percent() {
    let (rec, work, worn, _) = spin_up(1e-3);
    let est = PhmModel::reference().estimate(&rec).unwrap();
    assert_relative_eq!(est.tires[0].friction_work_j, work, max_relative = 1e-2);
    assert_relative_eq!(
        est.tires[0].frozen_hardness_worn_volume_m3,
        worn,
        max_relative = 1e-2
    );
}

#[test]
fn locked_wheel_after_spin_up_counts_locked_time_and_full_sliding_wear() {
    // 0.1 s rolling freely, then 0.5 s locked (ω = 0) at V = 30 m/s, Fz = 12 kN, 1 ms samples.
    let (v, fz, dt) = (30.0, 12_000.0, 1e-3);
    let (n_roll, n_lock) = (100, 500);
    let n = n_roll + n_lock + 1;
    let omega: Vec<f64> = (0..n)
        .map(|i| if i <= n_roll { v / RE_M } else { 0.0 })
        .collect();
    let rec = record(
        RunwayCondition::Dry,
        dt,
        vec![v; n],
        omega,
        vec![fz; n],
        vec![0.0; n],
    );
    let tire = PhmModel::reference().estimate(&rec).unwrap().tires[0].clone();
    let locked_s = n_lock as f64 * dt;
    // The lock starts with a one-sample step: the trapezoid puts half an interval on each side.
    let step = 0.5 * dt;
    assert_relative_eq!(tire.locked_time_s, locked_s - step, max_relative = 1e-12);
    // Locked: λ = 1, μ(1) = 0.757 (docs/model.md §6.1), sliding speed V.
    assert_relative_eq!(
        tire.friction_work_j,
        mu_dry(1.0) * fz * v * (locked_s - step),
        max_relative = 1e-12
    );
    assert_relative_eq!(
        tire.frozen_hardness_worn_volume_m3,
        wear_factor() * fz * v * (locked_s - step),
        max_relative = 1e-12
    );
}

#[test]
fn unloaded_or_too_slow_samples_contribute_nothing() {
    // Airborne (Fz = 0) with a stopped wheel, then on the ground at 0.5 m/s (below 1 m/s).
    let n = 200;
    let v: Vec<f64> = (0..n).map(|i| if i < 100 { 60.0 } else { 0.5 }).collect();
    let load: Vec<f64> = (0..n)
        .map(|i| if i < 100 { 0.0 } else { 18_000.0 })
        .collect();
    let rec = record(RunwayCondition::Wet, 1e-3, v, vec![0.0; n], load, vec![]);
    let tire = PhmModel::reference().estimate(&rec).unwrap().tires[0].clone();
    assert_relative_eq!(tire.friction_work_j, 0.0);
    assert_relative_eq!(tire.worn_volume_m3, 0.0);
}

#[test]
fn work_is_proportional_to_load_and_independent_of_the_sample_interval_at_constant_slip() {
    let make = |dt: f64, fz: f64| {
        let n = (1.0 / dt).round() as usize + 1;
        record(
            RunwayCondition::Dry,
            dt,
            vec![40.0; n],
            vec![40.0 * 0.9 / RE_M; n],
            vec![fz; n],
            vec![],
        )
    };
    let w = |r: &LandingRecord| PhmModel::reference().estimate(r).unwrap().tires[0].friction_work_j;
    let base = w(&make(1e-3, 10_000.0));
    assert_relative_eq!(w(&make(1e-2, 10_000.0)), base, max_relative = 1e-12);
    assert_relative_eq!(w(&make(1e-3, 20_000.0)), 2.0 * base, max_relative = 1e-12);
    // 1 s at λ = 0.1, V = 40 m/s: μ(0.1)·Fz·4 m.
    assert_relative_eq!(base, mu_dry(0.1) * 10_000.0 * 4.0, max_relative = 1e-12);
}

/// A constant signal at `rate_hz` over `duration_s`.
fn constant(value: f64, rate_hz: f64, duration_s: f64) -> SampledSignal {
    SampledSignal {
        interval_s: 1.0 / rate_hz,
        values: vec![value; (duration_s * rate_hz) as usize + 1],
    }
}

/// Steady motion at ground speed `v` along track angle `track` with heading `psi`, yaw rate
/// `r`, nose-wheel angle `delta`, kinematically consistent lateral acceleration a_y = r·u
/// (steady turn: v̇ = 0). GNSS at 10 Hz, the rest at 50 Hz, record at 1 kHz.
fn directional(v: f64, track: f64, psi: f64, r: f64, delta: f64, t: f64) -> DirectionalChannels {
    let u = v * (track - psi).cos();
    DirectionalChannels {
        heading_rad: constant(psi, 50.0, t),
        gnss_velocity_x_m_s: constant(v * track.cos(), 10.0, t),
        gnss_velocity_y_m_s: constant(v * track.sin(), 10.0, t),
        yaw_rate_rad_s: constant(r, 50.0, t),
        lateral_acceleration_m_s2: constant(r * u, 50.0, t),
        nose_wheel_angle_rad: constant(delta, 50.0, t),
    }
}

/// The frozen-hardness model (no reduced thermal model): Archard with H_ref exactly.
fn frozen() -> PhmModel {
    PhmModel::new(PhmParams {
        thermal: None,
        ..PhmParams::reference()
    })
    .unwrap()
}

#[test]
fn side_slip_of_a_free_rolling_tire_wears_by_the_lateral_slip_speed() {
    // 2 s at V = 40 m/s with a drift angle β = 3° (track 3°, heading 0), no yaw rate; the
    // wheel rolls freely at the along-heading speed V·cos β. A main tire at x = −0.74 m:
    // v_sx = 0, v_sy = V·sin β = 2.093 m/s, α = β. Archard: ΔV = (k/H)·Fz·V·sin β·t; lateral
    // friction work μy(β)·Fz·V·sin β·t with the thesis lateral dry curve (docs/model.md §6.1).
    let (v, beta, fz, dt, n) = (40.0, 3.0_f64.to_radians(), 18_000.0, 1e-3, 2001);
    let t = (n - 1) as f64 * dt;
    let mut rec = record(
        RunwayCondition::Dry,
        dt,
        vec![v; n],
        vec![v * beta.cos() / RE_M; n],
        vec![fz; n],
        vec![],
    );
    rec.tires[0].position = Some(TirePosition {
        x_m: -0.74,
        y_m: -1.255,
        steered: false,
    });
    rec.directional = Some(directional(v, beta, 0.0, 0.0, 0.0, t));
    let est = frozen().estimate(&rec).unwrap();
    let tire = &est.tires[0];
    let vsy = v * beta.sin();
    assert_relative_eq!(tire.sliding_distance_m, vsy * t, max_relative = 1e-9);
    assert_relative_eq!(
        tire.worn_volume_m3,
        wear_factor() * fz * vsy * t,
        max_relative = 1e-9
    );
    assert_relative_eq!(tire.peak_slip_angle_rad, beta, max_relative = 1e-9);
    let mu_y = mf(10.3, 1.324, 0.457, -1.347, beta);
    assert_relative_eq!(
        tire.lateral_friction_work_j,
        mu_y * fz * vsy * t,
        max_relative = 1e-9
    );
    assert_relative_eq!(tire.lateral_share(), 1.0, max_relative = 1e-12);
    // Without the directional signals the longitudinal-only model sees just the difference
    // between the ground speed and the wheel speed, V·(1 − cos β): 2.6 % of the side slip.
    rec.directional = None;
    let straight = frozen().estimate(&rec).unwrap();
    assert_relative_eq!(
        straight.tires[0].worn_volume_m3,
        wear_factor() * fz * v * (1.0 - beta.cos()) * t,
        max_relative = 1e-9
    );
}

#[test]
fn yaw_rate_gives_the_gear_arm_lateral_speed_and_steering_turns_the_nose_wheel() {
    // Straight track along the runway at 30 m/s, heading 0, yaw rate r = 0.05 rad/s. Wheel
    // centre (x, y): v_y = r·x, v_x = V − r·y (rigid-body kinematics, v = v_cg + ω × r_p).
    // Main tire at x = −0.74: |v_sy| = 0.037 m/s; a steered nose tire at x = 4.19 turned by
    // δ = atan(r·x/V) rolls without side slip (the wheel points along its own velocity).
    let (v, r, fz, dt, n): (f64, f64, f64, f64, usize) = (30.0, 0.05, 10_000.0, 1e-3, 1001);
    let t = (n - 1) as f64 * dt;
    let (x_main, y_main, x_nose): (f64, f64, f64) = (-0.74, 1.255, 4.19);
    let vx_main = v - r * y_main;
    let delta = (r * x_nose / v).atan();
    let vx_nose = (v * v + (r * x_nose).powi(2)).sqrt();
    let mut rec = record(
        RunwayCondition::Dry,
        dt,
        vec![v; n],
        vec![vx_main / RE_M; n],
        vec![fz; n],
        vec![],
    );
    rec.tires[0].position = Some(TirePosition {
        x_m: x_main,
        y_m: y_main,
        steered: false,
    });
    let mut nose = rec.tires[0].clone();
    nose.name = "nose".into();
    nose.wheel_speed_rad_s = vec![vx_nose / RE_M; n];
    nose.position = Some(TirePosition {
        x_m: x_nose,
        y_m: 0.0,
        steered: true,
    });
    rec.tires.push(nose);
    rec.directional = Some(directional(v, 0.0, 0.0, r, delta, t));
    let est = frozen().estimate(&rec).unwrap();
    let main = est.tire("main-left").unwrap();
    assert_relative_eq!(
        main.sliding_distance_m,
        r * x_main.abs() * t,
        max_relative = 1e-6
    );
    let nose = est.tire("nose").unwrap();
    assert!(
        nose.sliding_distance_m < 1e-9,
        "{}",
        nose.sliding_distance_m
    );
}

#[test]
fn reduced_thermal_layer_heats_like_the_semi_infinite_solid_under_a_constant_flux() {
    // Constant braked slip λ = 0.05 at 50 m/s under 18 kN on a dry runway for 5 s:
    // P = μ(0.05)·Fz·λ·V ≈ 17.7 kW, flux into the band q = η·P/A. Without convection and with
    // a thick tread (conduction loss k/(e/2) ≈ 10 W/m²K, ≈ 1 %), the surface of a semi-infinite
    // solid under a constant flux rises by ΔT = 2·q·√t/√(π·k·ρ·c) (Carslaw & Jaeger §2.9).
    let (v, slip, fz, dt, n) = (50.0, 0.05, 18_000.0, 1e-3, 5001);
    let t = (n - 1) as f64 * dt;
    let mut params = PhmParams::reference();
    let mut thermal = params.thermal.unwrap();
    thermal.convection_w_m2k = 0.0;
    thermal.tread_thickness_m = 0.05;
    params.thermal = Some(thermal);
    let rec = record(
        RunwayCondition::Dry,
        dt,
        vec![v; n],
        vec![v * (1.0 - slip) / RE_M; n],
        vec![fz; n],
        vec![5e6; n],
    );
    let est = PhmModel::new(params).unwrap().estimate(&rec).unwrap();
    let q = 0.30 * mu_dry(slip) * fz * slip * v / (2.0 * std::f64::consts::PI * 0.2795 * 0.11);
    let effusivity = (0.24_f64 * 1_150.0 * 1_900.0).sqrt();
    let rise = 2.0 * q * t.sqrt() / (std::f64::consts::PI.sqrt() * effusivity);
    let peak = est.tires[0].peak_tread_temperature_c;
    assert_relative_eq!(peak - 15.0, rise, max_relative = 0.03);
    // A hotter tread is softer (Shore A falls 0.1 per K, Gent's modulus): more wear than the
    // frozen 23 °C hardness once the layer is well above 23 °C.
    assert!(est.tires[0].worn_volume_m3 > est.tires[0].frozen_hardness_worn_volume_m3);
}
