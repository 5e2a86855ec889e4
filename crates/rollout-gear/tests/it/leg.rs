//! Gear-leg presets, static equilibrium (analytic and by dynamic settling), tire spring and
//! gear walk.

use crate::{analytic_stroke, G};
use approx::assert_relative_eq;
use core::ops::{Add, Mul};
use proptest::prelude::*;
use rollout_gear::{
    leg_derivative, GearLegParams, GearLegState, GearWalkParams, LegKinematics, StrutParams,
    TireSpringParams, MAIN_STATIC_LOAD_N, NOSE_STATIC_LOAD_N,
};

/// A rigid sprung mass on one leg under gravity (test-local model and RK4, independent of the
/// crate's drop rig).
#[derive(Clone, Copy, Debug, Default)]
struct Rig {
    height_m: f64,
    velocity_m_s: f64,
    leg: GearLegState,
}

impl Add for Rig {
    type Output = Self;
    fn add(self, r: Self) -> Self {
        Self {
            height_m: self.height_m + r.height_m,
            velocity_m_s: self.velocity_m_s + r.velocity_m_s,
            leg: self.leg + r.leg,
        }
    }
}

impl Mul<f64> for Rig {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        Self {
            height_m: self.height_m * k,
            velocity_m_s: self.velocity_m_s * k,
            leg: self.leg * k,
        }
    }
}

fn kin(r: &Rig) -> LegKinematics {
    LegKinematics {
        attachment_height_m: r.height_m,
        attachment_velocity_m_s: r.velocity_m_s,
        longitudinal_force_n: 0.0,
    }
}

/// Settles a mass `mass_kg` on the leg from first contact at rest (strut extended), RK4 at
/// `h` for `duration_s`; returns the final rig state.
fn settle(p: &GearLegParams, mass_kg: f64, h: f64, duration_s: f64) -> Rig {
    let f = |r: &Rig| {
        let out = leg_derivative(p, &r.leg, &kin(r), G);
        Rig {
            height_m: r.velocity_m_s,
            velocity_m_s: (out.strut_force_n - mass_kg * G) / mass_kg,
            leg: out.derivative,
        }
    };
    let mut r = Rig {
        height_m: p.tire.unloaded_radius_m + p.extended_length_m,
        velocity_m_s: 0.0,
        leg: GearLegState {
            axle_height_m: p.tire.unloaded_radius_m,
            ..Default::default()
        },
    };
    for _ in 0..(duration_s / h).round() as usize {
        let k1 = f(&r);
        let k2 = f(&(r + k1 * (0.5 * h)));
        let k3 = f(&(r + k2 * (0.5 * h)));
        let k4 = f(&(r + k3 * h));
        r = r + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    }
    r
}

#[test]
fn presets_static_equilibrium_is_the_analytic_inversion() {
    for (p, load, k_t) in [
        (GearLegParams::reference_main(), MAIN_STATIC_LOAD_N, 0.80e6),
        (GearLegParams::reference_nose(), NOSE_STATIC_LOAD_N, 0.35e6),
    ] {
        let eq = p.static_equilibrium(load);
        let s = &p.strut;
        // The strut carries the wheel load minus the unsprung weight.
        let f = load - p.unsprung_mass_kg * G;
        assert_relative_eq!(eq.strut_force_n, f, max_relative = 1e-12);
        let expected = analytic_stroke(
            s.precharge_pressure_pa,
            s.air_area_m2,
            s.gas_volume_m3,
            s.polytropic_index,
            f,
        );
        assert!(
            (eq.stroke_m - expected).abs() < 1e-12,
            "{} vs {expected}",
            eq.stroke_m
        );
        // Preset sanity: static:extended pressure ratio near Currey's 4:1 sizing guideline.
        let ratio = f / (s.precharge_pressure_pa * s.air_area_m2);
        assert!((3.5..4.5).contains(&ratio), "pressure ratio {ratio}");
        assert_relative_eq!(eq.tire_deflection_m, load / k_t, max_relative = 1e-12);
        // Air pressure = strut force / piston area at rest.
        assert_relative_eq!(eq.air_pressure_pa, f / s.air_area_m2, max_relative = 1e-9);
        // Heights: axle = R − δ, attachment = axle + L_ext − s.
        let axle = p.tire.unloaded_radius_m - load / k_t;
        assert_relative_eq!(eq.axle_height_m, axle, max_relative = 1e-12);
        assert_relative_eq!(
            eq.attachment_height_m,
            axle + p.extended_length_m - expected,
            max_relative = 1e-12
        );
    }
}

#[test]
fn static_state_is_at_rest_under_its_load() {
    for (p, load) in [
        (GearLegParams::reference_main(), MAIN_STATIC_LOAD_N),
        (GearLegParams::reference_nose(), NOSE_STATIC_LOAD_N),
    ] {
        let eq = p.static_equilibrium(load);
        let state = p.static_state(load, eq.attachment_height_m);
        let k = LegKinematics {
            attachment_height_m: eq.attachment_height_m,
            ..Default::default()
        };
        let out = leg_derivative(&p, &state, &k, G);
        // Newton on the unsprung mass: F_t − F_s − m_u·g = 0 (residual below 1 mN).
        assert!(out.derivative.axle_velocity_m_s.abs() * p.unsprung_mass_kg < 1e-3);
        assert!((out.tire_normal_load_n - load).abs() < 1e-6);
        assert!((out.strut_force_n - (load - p.unsprung_mass_kg * G)).abs() < 1e-6);
        assert!(out.orifice_power_w.abs() < 1e-12 && out.friction_power_w.abs() < 1e-12);
    }
}

#[test]
fn hanging_leg_rests_on_the_extension_stop() {
    let p = GearLegParams::reference_main();
    let state = p.static_state(0.0, 2.0);
    let s = p.stroke_m(2.0, state.axle_height_m);
    // The stop holds the precharge p0·A = 4,800 N plus the 40 kg unsprung weight.
    let expected = -(4_800.0 + 40.0 * G) / p.strut.stop_stiffness_n_m;
    assert!((s - expected).abs() < 1e-8, "s = {s}");
    assert!(s > -1e-4, "penetration stays below 0.1 mm");
}

#[test]
fn reference_geometry_matches_model_md() {
    let main = GearLegParams::reference_main();
    let nose = GearLegParams::reference_nose();
    for p in [&main, &nose] {
        // CG 1.40 m up with struts extended and tires touching: R + L_ext + z_att = 1.40 m
        // (z down from the CG).
        let cg = p.tire.unloaded_radius_m + p.extended_length_m + p.attachment_body_m[2];
        assert!((cg - 1.40).abs() < 1e-12);
        assert!(p.extended_length_m > p.strut.max_stroke_m);
    }
    assert!((main.tire.unloaded_radius_m - 0.559 / 2.0).abs() < 1e-15);
    assert!((nose.tire.unloaded_radius_m - 0.406 / 2.0).abs() < 1e-15);
    assert!((main.attachment_body_m[0] + 0.740).abs() < 1e-12);
    assert!((main.attachment_body_m[1] - 1.255).abs() < 1e-12);
    assert!((nose.attachment_body_m[0] - 4.19).abs() < 1e-12);
    assert!((main.mirrored().attachment_body_m[1] + 1.255).abs() < 1e-12);
    // Static moment balance about the CG (docs/model.md §2): 2·18,909·0.740 ≈ 6,679·4.19.
    let main_moment = 2.0 * MAIN_STATIC_LOAD_N * 0.740;
    let nose_moment = NOSE_STATIC_LOAD_N * 4.19;
    assert!((main_moment / nose_moment - 1.0).abs() < 1e-3);
    // Standing in static equilibrium the aircraft stays within 0.2° of level.
    let hm = main
        .static_equilibrium(MAIN_STATIC_LOAD_N)
        .attachment_height_m;
    let hn = nose
        .static_equilibrium(NOSE_STATIC_LOAD_N)
        .attachment_height_m;
    let pitch_deg = ((hn - hm) / (4.19 + 0.740)).atan().to_degrees();
    assert!(pitch_deg.abs() < 0.2, "pitch {pitch_deg}°");
}

#[test]
fn rigid_mass_settles_at_the_analytic_stroke() {
    // A mass whose weight is the main strut's static force, released at first contact at rest:
    // after the transient (lightly damped at small amplitude: the orifice force is quadratic
    // in the rate) it stands at the analytic stroke.
    let p = GearLegParams::reference_main();
    let f = MAIN_STATIC_LOAD_N - p.unsprung_mass_kg * G;
    let r = settle(&p, f / G, 1e-4, 7.0);
    let out = leg_derivative(&p, &r.leg, &kin(&r), G);
    let s = &p.strut;
    let expected = analytic_stroke(
        s.precharge_pressure_pa,
        s.air_area_m2,
        s.gas_volume_m3,
        s.polytropic_index,
        f,
    );
    assert!(
        r.velocity_m_s.abs() < 1e-4,
        "still moving: {}",
        r.velocity_m_s
    );
    assert!(
        (out.stroke_m - expected).abs() < 1e-4,
        "{} vs {expected}",
        out.stroke_m
    );
    assert!((out.tire_normal_load_n - MAIN_STATIC_LOAD_N).abs() < 5.0);
}

#[test]
fn tire_pushes_only() {
    let t = TireSpringParams::reference_main();
    // In the air: nothing, whatever the rate.
    assert_eq!(t.force(-0.01, 3.0).load_n.to_bits(), 0.0_f64.to_bits());
    // Unloading faster than the spring: the damper would pull; the tire gives 0.
    assert_eq!(t.force(0.001, -2.0).load_n.to_bits(), 0.0_f64.to_bits());
    // Loading: k·δ + c·δ̇ = 0.8e6·0.01 + 2e3·0.5 = 9,000 N.
    assert_relative_eq!(t.force(0.01, 0.5).load_n, 9_000.0, max_relative = 1e-12);
    assert_relative_eq!(
        t.force(0.01, 0.5).damping_power_w,
        2e3 * 0.25,
        max_relative = 1e-12
    );
}

#[test]
fn gear_walk_oscillates_at_its_natural_frequency() {
    // Free fore-aft oscillation of the axle: damped frequency f·√(1 − ζ²), with 15 Hz and
    // ζ = 0.05 → 14.981 Hz; measured from zero crossings over 0.5 s.
    let mut p = GearLegParams::reference_main();
    p.gear_walk = Some(GearWalkParams::reference());
    let eq = p.static_equilibrium(MAIN_STATIC_LOAD_N);
    let mut state = p.static_state(MAIN_STATIC_LOAD_N, eq.attachment_height_m);
    state.walk_m = 1e-3;
    let k = LegKinematics {
        attachment_height_m: eq.attachment_height_m,
        ..Default::default()
    };
    let h = 1e-4;
    let f = |s: &GearLegState| leg_derivative(&p, s, &k, G).derivative;
    let mut crossings = Vec::new();
    let mut history = Vec::new();
    let mut t = 0.0;
    while t < 0.5 {
        let k1 = f(&state);
        let k2 = f(&(state + k1 * (0.5 * h)));
        let k3 = f(&(state + k2 * (0.5 * h)));
        let k4 = f(&(state + k3 * h));
        let next = state + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        if state.walk_m > 0.0 && next.walk_m <= 0.0 {
            // Linear interpolation of the downward zero crossing.
            crossings.push(t + h * state.walk_m / (state.walk_m - next.walk_m));
        }
        state = next;
        t += h;
        history.push((t, state.walk_m));
    }
    let periods = (crossings.len() - 1) as f64;
    let freq = periods / (crossings[crossings.len() - 1] - crossings[0]);
    let expected = 15.0 * (1.0 - 0.05_f64 * 0.05).sqrt();
    assert!(
        (freq - expected).abs() < 0.01,
        "freq {freq} expected {expected}"
    );
    // Released from rest at x0, the extrema sit at ω_d·t = kπ with |x| = x0·exp(−ζ·ω·t):
    // check the largest excursion of the last period against that envelope.
    let omega = 2.0 * std::f64::consts::PI * 15.0;
    let (t_peak, x_peak) = history.iter().filter(|(t, _)| *t > 0.5 - 1.0 / 15.0).fold(
        (0.0, 0.0_f64),
        |acc, &(t, x)| if x.abs() > acc.1.abs() { (t, x) } else { acc },
    );
    let envelope = 1e-3 * (-0.05 * omega * t_peak).exp();
    assert!(
        (x_peak.abs() / envelope - 1.0).abs() < 0.01,
        "{x_peak} vs {envelope}"
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn drawn_legs_settle_at_the_analytic_stroke(
        p0 in 1.0e6..3.0e6_f64,
        area in 1.0e-3..3.0e-3_f64,
        volume_margin in 1.3..2.0_f64,
        n in 1.0..=1.4_f64,
        stroke_fraction in 0.4..0.75_f64,
    ) {
        let s_max = 0.22;
        let v0 = volume_margin * area * s_max;
        let mut p = GearLegParams::reference_main();
        p.strut = StrutParams {
            air_area_m2: area,
            hydraulic_area_m2: area,
            precharge_pressure_pa: p0,
            gas_volume_m3: v0,
            max_stroke_m: s_max,
            polytropic_index: n,
            ..StrutParams::reference_main()
        };
        prop_assert!(p.validate().is_ok());
        let f = crate::polytropic_force(p0, area, v0, n, stroke_fraction * s_max);
        let expected = analytic_stroke(p0, area, v0, n, f);
        // The analytic equilibrium of the leg API.
        let eq = p.static_equilibrium(f + p.unsprung_mass_kg * G);
        prop_assert!((eq.stroke_m - expected).abs() < 1e-9);
        // And the dynamics come to rest there.
        let r = settle(&p, f / G, 1e-4, 6.0);
        let out = leg_derivative(&p, &r.leg, &kin(&r), G);
        prop_assert!(r.velocity_m_s.abs() < 1e-3, "still moving {}", r.velocity_m_s);
        prop_assert!((out.stroke_m - expected).abs() < 1e-3, "{} vs {}", out.stroke_m, expected);
    }

    #[test]
    fn tire_load_is_never_negative(
        deflection in -0.05..0.1_f64,
        rate in -20.0..20.0_f64,
    ) {
        for t in [TireSpringParams::reference_main(), TireSpringParams::reference_nose()] {
            let f = t.force(deflection, rate);
            prop_assert!(f.load_n >= 0.0 && f.damping_power_w >= 0.0);
            if deflection <= 0.0 {
                prop_assert!(f.load_n == 0.0);
            }
        }
    }
}
