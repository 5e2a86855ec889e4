//! Strut forces and the static stroke against the analytic polytropic inversion.

use crate::{analytic_stroke, polytropic_force};
use approx::assert_relative_eq;
use proptest::prelude::*;
use rollout_gear::StrutParams;

/// A strut with the given gas-spring parameters, everything else from the main preset.
fn strut(p0: f64, area: f64, v0: f64, n: f64, s_max: f64) -> StrutParams {
    StrutParams {
        air_area_m2: area,
        hydraulic_area_m2: area,
        precharge_pressure_pa: p0,
        gas_volume_m3: v0,
        max_stroke_m: s_max,
        polytropic_index: n,
        ..StrutParams::reference_main()
    }
}

#[test]
fn main_strut_static_stroke_hand_calculation() {
    // Hand calculation (docs/model.md §2, §7.1): the strut carries the wheel load minus the 40 kg
    // unsprung weight, F = 18,909 − 40·9.80665 = 18,516.73 N; p0·A = 2.0e6·2.4e-3 = 4,800 N;
    // (4800/18516.73)^(1/1.1) = 0.29302; s = (6e-4/2.4e-3)·(1 − 0.29302) = 0.17674 m.
    let s = StrutParams::reference_main().static_stroke_m(18_516.734);
    assert!((s - 0.17674).abs() < 5e-5, "s = {s}");
}

#[test]
fn air_force_is_the_polytropic_law_and_precharge_at_extension() {
    let p = StrutParams::reference_nose();
    // p0·A_a = 1.7 MPa · 1.0e-3 m² = 1,700 N fully extended.
    assert_relative_eq!(p.air_force_n(0.0), 1_700.0, max_relative = 1e-12);
    for s in [0.05, 0.1, 0.15, 0.2] {
        let expected = polytropic_force(1.7e6, 1.0e-3, 2.5e-4, 1.1, s);
        assert_relative_eq!(p.air_force_n(s), expected, max_relative = 1e-12);
        assert_relative_eq!(
            p.air_pressure_pa(s),
            expected / 1.0e-3,
            max_relative = 1e-12
        );
    }
}

#[test]
fn air_energy_is_the_integral_of_the_air_force() {
    // Independent oracle: Simpson's rule on F_air over [0, s], for n = 1 (logarithmic
    // closed form) and n = 1.3.
    for n in [1.0, 1.3] {
        let p = strut(2.0e6, 2.4e-3, 6.0e-4, n, 0.22);
        let s_end = 0.21;
        let steps = 2_000;
        let h = s_end / steps as f64;
        let mut sum = p.air_force_n(0.0) + p.air_force_n(s_end);
        for i in 1..steps {
            let w = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += w * p.air_force_n(i as f64 * h);
        }
        let simpson = sum * h / 3.0;
        assert_relative_eq!(p.air_energy_j(s_end), simpson, max_relative = 1e-9);
    }
}

#[test]
fn orifice_force_matches_spec_sizing_note() {
    // docs/model.md §7.1: K = ρ·A_h³/(2·(Cd·A_n)²) = 850·(2.4e-3)³/(2·(0.7·4e-5)²) = 7,494 N·s²/m²;
    // at 2.5 m/s: 46.8 kN, i.e. 2.5× the 18.5 kN static strut load ("≈ 2–2.5×").
    let p = StrutParams::reference_main();
    let f = p.forces(0.1, 2.5).orifice_n;
    let k = 850.0 * 2.4e-3_f64.powi(3) / (2.0 * (0.7 * 4.0e-5_f64).powi(2));
    assert_relative_eq!(f, k * 6.25, max_relative = 1e-12);
    assert!(
        (2.0..=2.6).contains(&(f / 18_516.7)),
        "ratio {}",
        f / 18_516.7
    );
}

#[test]
fn rebound_orifice_is_used_only_in_extension() {
    let mut p = StrutParams::reference_main();
    p.rebound_orifice_area_m2 = Some(2.0e-5);
    let comp = p.forces(0.1, 1.0).orifice_n;
    let reb = p.forces(0.1, -1.0).orifice_n;
    // Half the area → four times the coefficient (K ∝ 1/A_n²).
    assert_relative_eq!(-reb, 4.0 * comp, max_relative = 1e-12);
}

#[test]
fn end_stops_push_out_and_never_pull() {
    let p = StrutParams::reference_main();
    let k = p.stop_stiffness_n_m;
    // Past full compression, moving in: spring + damping, compressive.
    let f = p.forces(0.22 + 1e-4, 0.5);
    assert_relative_eq!(
        f.end_stop_n,
        k * 1e-4 + p.stop_damping_n_s_m * 0.5,
        max_relative = 1e-12
    );
    // Past full compression but leaving fast: the damper would pull; the stop gives 0 instead.
    let f = p.forces(0.22 + 1e-6, -5.0);
    assert_eq!(f.end_stop_n.to_bits(), 0.0_f64.to_bits());
    // Past full extension: tension (negative), never compressive.
    let f = p.forces(-1e-4, -0.1);
    assert!(f.end_stop_n < 0.0);
    let f = p.forces(-1e-6, 5.0);
    assert_eq!(f.end_stop_n.to_bits(), 0.0_f64.to_bits());
    // Between the stops: no stop force.
    assert_eq!(p.forces(0.1, 3.0).end_stop_n.to_bits(), 0.0_f64.to_bits());
}

#[test]
fn static_stroke_in_the_stops_balances_the_stop_spring() {
    let p = StrutParams::reference_main();
    // Hanging leg: strut force −392 N (unsprung weight) against the 4,800 N precharge: the
    // extension stop carries 5,192 N at k = 2e8 N/m → s ≈ −2.6e-5 m.
    let f = -40.0 * crate::G;
    let s = p.static_stroke_m(f);
    let expected = (f - 4_800.0) / p.stop_stiffness_n_m; // air force ≈ p0·A at this tiny stroke
    assert!((s - expected).abs() < 1e-8, "s = {s}, expected {expected}");
    // Overload past full compression: 10 kN above F_air(s_max) on the stop spring and the
    // air-spring tangent in parallel.
    let fmax = polytropic_force(2.0e6, 2.4e-3, 6.0e-4, 1.1, 0.22);
    let s = p.static_stroke_m(fmax + 1.0e4);
    let tangent = 1.1 * 2.4e-3 * fmax / (6.0e-4 - 2.4e-3 * 0.22);
    assert!((s - (0.22 + 1.0e4 / (p.stop_stiffness_n_m + tangent))).abs() < 1e-9);
}

proptest! {
    #[test]
    fn static_stroke_is_the_analytic_inversion(
        p0 in 0.5e6..5.0e6_f64,
        area in 5e-4..5e-3_f64,
        s_max in 0.1..0.5_f64,
        volume_margin in 1.1..4.0_f64,
        n in 1.0..=1.4_f64,
        stroke_fraction in 0.0..1.0_f64,
    ) {
        let v0 = volume_margin * area * s_max;
        let p = strut(p0, area, v0, n, s_max);
        prop_assert!(p.validate().is_ok());
        // Pick a load inside the stroke range from the polytropic law, then invert.
        let force = polytropic_force(p0, area, v0, n, stroke_fraction * s_max);
        let expected = analytic_stroke(p0, area, v0, n, force);
        let s = p.static_stroke_m(force);
        prop_assert!((s - expected).abs() < 1e-9 * s_max.max(1.0), "s {} expected {}", s, expected);
        prop_assert!((s - stroke_fraction * s_max).abs() < 1e-9);
        // And the air force at that stroke carries the load.
        prop_assert!((p.static_force_n(s) - force).abs() < 1e-9 * force);
    }

    #[test]
    fn damping_and_friction_oppose_the_stroke_rate(
        stroke in -0.01..0.23_f64,
        rate in -10.0..10.0_f64,
    ) {
        let mut p = StrutParams::reference_main();
        p.rebound_orifice_area_m2 = Some(2.5e-5);
        let f = p.forces(stroke, rate);
        prop_assert!(f.orifice_n * rate >= 0.0);
        prop_assert!(f.friction_n * rate >= 0.0);
        prop_assert!(f.orifice_power_w >= 0.0 && f.friction_power_w >= 0.0);
        prop_assert!(f.end_stop_power_w >= 0.0);
        // The friction is bounded by μ_seal·F_air.
        prop_assert!(f.friction_n.abs() <= 0.05 * f.air_n * (1.0 + 1e-12));
    }
}
