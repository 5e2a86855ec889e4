//! Drop tests: dissipation, damping sign, stroke limits, no tire tension, efficiency, and the
//! energy bookkeeping against independently computed energies.

use crate::G;
use proptest::prelude::*;
use rollout_gear::{
    drop_test, DropSample, DropTestConfig, DropTestResult, GearError, GearLegParams,
    MAIN_STATIC_LOAD_N, NOSE_STATIC_LOAD_N,
};

/// Documented end-stop penetration tolerance, m: a stop at k = 2e8 N/m penetrates 0.5 mm per
/// 100 kN, and no drop here loads a stop beyond 200 kN.
const STOP_TOLERANCE_M: f64 = 1e-3;

/// Energy stored in the leg computed from the sample by the test's own formulas:
/// gas p0·V0·(r^(n−1) − 1)/(n − 1) (p0·V0·ln r at n = 1), r = V0/(V0 − A·s) (strokes inside
/// [0, s_max] within the stop tolerance), stops ½·k·p², tire ½·k_t·δ² for δ > 0.
fn stored_energy(p: &GearLegParams, s: &DropSample) -> f64 {
    let st = &p.strut;
    let stroke = s.stroke_m.min(st.max_stroke_m);
    let r = st.gas_volume_m3 / (st.gas_volume_m3 - st.air_area_m2 * stroke);
    let n = st.polytropic_index;
    let gas = if (n - 1.0).abs() < 1e-12 {
        st.precharge_pressure_pa * st.gas_volume_m3 * r.ln()
    } else {
        st.precharge_pressure_pa * st.gas_volume_m3 * (r.powf(n - 1.0) - 1.0) / (n - 1.0)
    };
    // Beyond s_max: tangent continuation of the gas force (sub-millimetre region).
    let beyond = (s.stroke_m - st.max_stroke_m).max(0.0);
    let f_max = st.precharge_pressure_pa * st.air_area_m2 * r.powf(n);
    let slope = n * st.air_area_m2 * f_max / (st.gas_volume_m3 - st.air_area_m2 * st.max_stroke_m);
    let gas = gas + f_max * beyond + 0.5 * slope * beyond * beyond;
    let pen = if s.stroke_m < 0.0 { s.stroke_m } else { beyond };
    let stops = 0.5 * st.stop_stiffness_n_m * pen * pen;
    let d = s.tire_deflection_m.max(0.0);
    gas + stops + 0.5 * p.tire.stiffness_n_m * d * d
}

/// Kinetic + potential energy (gravity and the constant lift on the sprung mass), J.
fn mechanical_energy(p: &GearLegParams, c: &DropTestConfig, s: &DropSample) -> f64 {
    let m = c.sprung_mass_kg;
    let mu = p.unsprung_mass_kg;
    let lift = c.lift_ratio * (m + mu) * G;
    0.5 * m * s.sprung_velocity_m_s.powi(2)
        + 0.5 * mu * s.axle_velocity_m_s.powi(2)
        + (m * G - lift) * s.sprung_height_m
        + mu * G * s.axle_height_m
}

fn dissipated(s: &DropSample) -> f64 {
    s.orifice_energy_j + s.friction_energy_j + s.tire_damping_energy_j + s.end_stop_energy_j
}

/// Asserts the sample-by-sample physics every drop must satisfy.
fn assert_drop_physics(p: &GearLegParams, r: &DropTestResult) {
    for s in &r.samples {
        assert!(s.tire_load_n >= 0.0, "tire tension at t = {}", s.time_s);
        assert!(
            s.orifice_force_n * s.stroke_rate_m_s >= 0.0,
            "orifice at t = {}",
            s.time_s
        );
        assert!(
            s.friction_force_n * s.stroke_rate_m_s >= 0.0,
            "friction at t = {}",
            s.time_s
        );
        assert!(s.stroke_m >= -STOP_TOLERANCE_M);
        assert!(s.stroke_m <= p.strut.max_stroke_m + STOP_TOLERANCE_M);
    }
    let sum = &r.summary;
    assert!(sum.min_stroke_m >= -STOP_TOLERANCE_M);
    assert!(sum.max_stroke_m <= p.strut.max_stroke_m + STOP_TOLERANCE_M);
}

#[test]
fn main_gear_design_drop_absorbs_within_the_stroke() {
    // Design drop: at 3 m/s the main gear stays inside its stroke with an efficiency
    // in 0.6–0.95 (typical oleo 0.7–0.9, Currey ch. 5).
    let p = GearLegParams::reference_main();
    let c = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 3.0);
    let r = drop_test(&p, &c).unwrap();
    assert_drop_physics(&p, &r);
    let s = &r.summary;
    assert!(
        s.max_stroke_m < p.strut.max_stroke_m,
        "bottomed: {}",
        s.max_stroke_m
    );
    assert!(s.min_stroke_m > -STOP_TOLERANCE_M);
    assert!(
        (0.6..=0.95).contains(&s.efficiency),
        "efficiency {}",
        s.efficiency
    );
    assert!(s.rebound_speed_m_s < 3.0, "rebound {}", s.rebound_speed_m_s);
    // Energy floor: the sprung mass's kinetic energy ½·M·v² (lift = weight cancels gravity
    // on it) must be absorbed; the peak load times the total travel bounds it from above.
    let ke = 0.5 * c.sprung_mass_kg * 9.0;
    let travel = s.max_stroke_m + s.max_tire_deflection_m;
    assert!(s.peak_tire_load_n * travel > ke);
    // Load factor = peak tire load / (M·g), as defined.
    assert!((s.load_factor - s.peak_tire_load_n / (c.sprung_mass_kg * G)).abs() < 1e-12);
}

#[test]
fn nose_gear_drop_at_two_metres_per_second_stays_inside_its_stroke() {
    let p = GearLegParams::reference_nose();
    let c = DropTestConfig::for_static_load(NOSE_STATIC_LOAD_N, 2.0);
    let r = drop_test(&p, &c).unwrap();
    assert_drop_physics(&p, &r);
    assert!(r.summary.max_stroke_m < p.strut.max_stroke_m);
    assert!(r.summary.rebound_speed_m_s < 2.0);
}

#[test]
fn free_drop_onto_the_bottom_stop_stays_within_the_penetration_tolerance() {
    // No lift: the main gear bottoms at 3 m/s; the stop holds it within the tolerance and the
    // energy still balances.
    let p = GearLegParams::reference_main();
    let mut c = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 3.0);
    c.lift_ratio = 0.0;
    let r = drop_test(&p, &c).unwrap();
    assert_drop_physics(&p, &r);
    assert!(
        r.summary.max_stroke_m > p.strut.max_stroke_m,
        "expected to reach the stop"
    );
    assert!(r.samples.iter().any(|s| s.end_stop_force_n > 0.0));
    let first = &r.samples[0];
    let last = r.samples.last().unwrap();
    let lost = mechanical_energy(&p, &c, first) - mechanical_energy(&p, &c, last);
    let gain = stored_energy(&p, last) - stored_energy(&p, first);
    assert!((lost - dissipated(last) - gain).abs() < 0.01 * lost);
}

#[test]
fn pure_air_spring_efficiency_is_the_polytropic_curve_fill() {
    // With no damping anywhere, the peak strut force is the air force at the maximum stroke,
    // so the efficiency is the fill of the polytropic curve, E_air(s)/(F_air(s)·s).
    let mut p = GearLegParams::reference_main();
    p.strut.orifice_area_m2 = 1.0; // K ≈ 1e-11 N·s²/m²: no orifice damping
    p.strut.seal_friction_coefficient = 0.0;
    p.tire.damping_n_s_m = 0.0;
    let c = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 1.5);
    let r = drop_test(&p, &c).unwrap();
    let s = r.summary.max_stroke_m;
    let st = &p.strut;
    let ratio = st.gas_volume_m3 / (st.gas_volume_m3 - st.air_area_m2 * s);
    let n = st.polytropic_index;
    let p0v0 = st.precharge_pressure_pa * st.gas_volume_m3;
    let energy = p0v0 * (ratio.powf(n - 1.0) - 1.0) / (n - 1.0);
    let force = st.precharge_pressure_pa * st.air_area_m2 * ratio.powf(n);
    let expected = energy / (force * s);
    assert!(s < st.max_stroke_m);
    assert!(
        (r.summary.efficiency - expected).abs() < 2e-3,
        "{} vs {expected}",
        r.summary.efficiency
    );
    // Undamped: the sprung mass rebounds at (almost) its impact speed.
    assert!(r.summary.rebound_speed_m_s > 0.98 * 1.5);
}

#[test]
fn dissipation_integrals_match_the_recorded_force_histories() {
    // Independent check of the crate's power integrals: trapezoidal ∫F·ṡ dt of the orifice
    // force written out here (K·|ṡ|³), sampled at every step.
    let p = GearLegParams::reference_main();
    let mut c = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 2.5);
    c.duration_s = 0.5;
    c.record_interval_s = c.step_s;
    let r = drop_test(&p, &c).unwrap();
    let k = 850.0 * 2.4e-3_f64.powi(3) / (2.0 * (0.7 * 4.0e-5_f64).powi(2));
    let mut orifice = 0.0;
    for w in r.samples.windows(2) {
        let power = |s: &DropSample| k * s.stroke_rate_m_s.abs().powi(3);
        orifice += 0.5 * (power(&w[0]) + power(&w[1])) * (w[1].time_s - w[0].time_s);
    }
    let reported = r.samples.last().unwrap().orifice_energy_j;
    assert!(reported > 1_000.0);
    assert!(
        (orifice / reported - 1.0).abs() < 1e-3,
        "{orifice} vs {reported}"
    );
}

#[test]
fn bad_drop_inputs_are_rejected() {
    let p = GearLegParams::reference_main();
    let c = DropTestConfig::new(-1.0, 3.0);
    assert!(matches!(
        drop_test(&p, &c),
        Err(GearError::NotPositive {
            name: "drop.sprung_mass_kg",
            ..
        })
    ));
    let c = DropTestConfig::new(1_000.0, -3.0);
    assert!(matches!(
        drop_test(&p, &c),
        Err(GearError::Negative {
            name: "drop.sink_rate_m_s",
            ..
        })
    ));
    let mut bad = p.clone();
    bad.strut.polytropic_index = 1.5;
    assert!(matches!(
        drop_test(&bad, &DropTestConfig::new(1_000.0, 3.0)),
        Err(GearError::OutOfRange {
            name: "strut.polytropic_index",
            ..
        })
    ));
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]

    #[test]
    fn drop_energy_balances_within_one_percent(
        sink in 0.5..3.0_f64,
        mass_scale in 0.6..1.2_f64,
        lift in prop_oneof![Just(0.0), Just(0.5), Just(1.0)],
        n in 1.0..=1.4_f64,
        nose in proptest::bool::ANY,
    ) {
        let (mut p, load) = if nose {
            (GearLegParams::reference_nose(), NOSE_STATIC_LOAD_N)
        } else {
            (GearLegParams::reference_main(), MAIN_STATIC_LOAD_N)
        };
        p.strut.polytropic_index = n;
        let mut c = DropTestConfig::for_static_load(mass_scale * load, sink);
        c.lift_ratio = lift;
        c.duration_s = 0.6;
        let r = drop_test(&p, &c).unwrap();
        assert_drop_physics(&p, &r);
        // Potential + kinetic lost = orifice + friction + tire damping (+ stop damping)
        // dissipated + elastic energy gained, checked at every recorded instant.
        let first = &r.samples[0];
        for s in &r.samples {
            let lost = mechanical_energy(&p, &c, first) - mechanical_energy(&p, &c, s);
            let books = dissipated(s) + stored_energy(&p, s) - stored_energy(&p, first);
            let scale = 0.5 * c.sprung_mass_kg * sink * sink;
            prop_assert!((lost - books).abs() <= 0.01 * lost.abs().max(scale),
                "t = {}: lost {} books {}", s.time_s, lost, books);
        }
        // Some energy is gone for good. With lift = weight gravity does no net work, so the
        // rebound is slower than the impact; with less lift the fall into the stroke adds at
        // most (weight − lift)·(stroke + tire deflection) of energy.
        prop_assert!(dissipated(r.samples.last().unwrap()) > 0.0);
        let rebound = r.summary.rebound_speed_m_s;
        if lift >= 1.0 {
            prop_assert!(rebound < sink, "rebound {} sink {}", rebound, sink);
        } else {
            let total = c.sprung_mass_kg + p.unsprung_mass_kg;
            let travel = r.summary.max_stroke_m + r.summary.max_tire_deflection_m;
            let available = 0.5 * total * sink * sink + (1.0 - lift) * total * G * travel;
            prop_assert!(0.5 * c.sprung_mass_kg * rebound * rebound < available);
        }
    }
}
