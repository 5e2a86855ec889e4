//! Shared test fixtures: spec constants, a wheel spin-up integrated with the tread state,
//! and the synthetic "typical dry landing" contact history.

use rollout_wear::{rates, ContactSample, TreadModel, TreadParams, TreadState};

/// ISA sea-level ambient, 15 °C [K].
pub const AMBIENT_K: f64 = 288.15;
/// Celsius offset [K].
pub const ZERO_C_K: f64 = 273.15;
/// Main wheel + tire + rotor inertia J [kg·m²] (docs/model.md §7.2).
pub const MAIN_INERTIA_KG_M2: f64 = 1.2;
/// Main tire effective rolling radius Re [m] (docs/model.md §7.2).
pub const MAIN_RE_M: f64 = 0.25;
/// Touchdown speed [m/s] (docs/model.md §3).
pub const TOUCHDOWN_SPEED_M_S: f64 = 50.0;
/// Static main-wheel load, rounded [N] (docs/model.md §2: 18,909 N; brief: ≈ 19 kN).
pub const MAIN_LOAD_N: f64 = 19_000.0;

/// Pacejka longitudinal dry curve of docs/model.md §6.1 (Table 2.1): μ(λ) for λ ≥ 0.
pub fn mf_dry(lambda: f64) -> f64 {
    let (b, c, d, e) = (6.5, 1.346, 0.86, -4.0);
    let x = b * lambda;
    d * (c * (x - e * (x - x.atan())).atan()).sin()
}

/// Result of a spin-up run.
pub struct SpinUp {
    /// Tread state at the end.
    pub state: TreadState,
    /// Wheel speed at the end [rad/s].
    pub omega_rad_s: f64,
    /// Peak surface temperature [K].
    pub peak_surface_k: f64,
    /// Time from start to the peak [s].
    pub peak_time_s: f64,
    /// Time when λ first fell below 0.01 [s].
    pub spin_up_time_s: f64,
    /// Independent trapezoid integral of η(λ)·|Fx·Vsx| with η from the Blok formula written
    /// out in the test [J].
    pub oracle_heat_j: f64,
}

/// Blok partition written out from docs/model.md §10 and the rubber/concrete properties, independent
/// of the crate: η = 1/(1 + (e_r/e_t)·sqrt((1 + ε)/(1 − λ + ε))).
pub fn blok_partition(p: &TreadParams, lambda: f64) -> f64 {
    let e_t =
        (p.rubber_conductivity_w_mk * p.rubber_density_kg_m3 * p.rubber_specific_heat_j_kgk).sqrt();
    let e_r =
        (p.runway_conductivity_w_mk * p.runway_density_kg_m3 * p.runway_specific_heat_j_kgk).sqrt();
    let eps = 1.0 / p.locked_contact_time_ratio;
    1.0 / (1.0 + e_r / e_t * ((1.0 + eps) / (1.0 - lambda.clamp(-1.0, 1.0) + eps)).sqrt())
}

/// Spin-up of a wheel from rest at constant ground speed `speed` under constant load `load`:
/// J·dω/dt = −Fx·Re, Fx = −μ(λ)·Fz, λ = (V − ωRe)/V, integrated with RK4 (step `h`) jointly
/// with the tread state for `duration` seconds.
pub fn spin_up(
    p: &TreadParams,
    mu: impl Fn(f64) -> f64,
    load: f64,
    speed: f64,
    duration: f64,
    h: f64,
) -> SpinUp {
    let sample = |omega: f64| {
        let lambda = (speed - omega * MAIN_RE_M) / speed;
        ContactSample::braking(load, speed, lambda, mu(lambda), AMBIENT_K)
    };
    let deriv = |omega: f64, s: &TreadState| {
        let c = sample(omega);
        (
            -c.force_x_n * MAIN_RE_M / MAIN_INERTIA_KG_M2,
            rates(p, s, &c),
        )
    };
    let oracle_power = |omega: f64| {
        let c = sample(omega);
        blok_partition(p, c.slip_ratio) * (c.force_x_n * c.slip_velocity_x_m_s).abs()
    };
    let mut s = TreadState::initial(AMBIENT_K);
    let mut omega = 0.0_f64;
    let mut peak = (s.surface_temp_k, 0.0);
    let mut spin_up_time = f64::NAN;
    let mut oracle = 0.0;
    let n = (duration / h).round() as usize;
    for i in 0..n {
        let q0 = oracle_power(omega);
        let (a1, k1) = deriv(omega, &s);
        let (a2, k2) = deriv(omega + a1 * h / 2.0, &(s + k1 * (h / 2.0)));
        let (a3, k3) = deriv(omega + a2 * h / 2.0, &(s + k2 * (h / 2.0)));
        let (a4, k4) = deriv(omega + a3 * h, &(s + k3 * h));
        omega += (a1 + 2.0 * a2 + 2.0 * a3 + a4) * h / 6.0;
        s = s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        oracle += 0.5 * (q0 + oracle_power(omega)) * h;
        let t = (i + 1) as f64 * h;
        if s.surface_temp_k > peak.0 {
            peak = (s.surface_temp_k, t);
        }
        if spin_up_time.is_nan() && (speed - omega * MAIN_RE_M) / speed < 0.01 {
            spin_up_time = t;
        }
    }
    SpinUp {
        state: s,
        omega_rad_s: omega,
        peak_surface_k: peak.0,
        peak_time_s: peak.1,
        spin_up_time_s: spin_up_time,
        oracle_heat_j: oracle,
    }
}

/// Result of a synthetic landing.
pub struct Landing {
    /// The spin-up part.
    pub spin_up: SpinUp,
    /// Tread model at the stop.
    pub model: TreadModel,
}

/// The synthetic "typical dry landing" of docs/wear.md: spin-up from rest at 50 m/s on the
/// Pacejka dry curve under `load` (0.3 s), then 35 s of antiskid braking at λ = 0.05, μ = 0.39
/// (the dry curve at λ = 0.05: 0.393, docs/model.md §6.1), ground speed falling linearly from 50 m/s
/// to 0, sampled at 100 Hz.
pub fn typical_dry_landing(p: &TreadParams, load: f64) -> Landing {
    let spin = spin_up(p, mf_dry, load, TOUCHDOWN_SPEED_M_S, 0.3, 1e-5);
    let mut model = TreadModel::with_state(p.clone(), spin.state).expect("valid preset");
    let (duration, dt) = (35.0, 0.01);
    let n = (duration / dt) as usize;
    for i in 0..n {
        let v = TOUCHDOWN_SPEED_M_S * (1.0 - (i as f64 + 0.5) / n as f64);
        model
            .advance(&ContactSample::braking(load, v, 0.05, 0.39, AMBIENT_K), dt)
            .expect("valid sample");
    }
    Landing {
        spin_up: spin,
        model,
    }
}
