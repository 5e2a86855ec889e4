//! Property tests of every model over loads 0–40 kN, λ ∈ [−1, 1], α ∈ ±90°, dry and wet.

use proptest::prelude::*;
use rollout_tire::{
    ContactInput, Dugoff, MagicFormula, NoseCornering, SlipCombination, Surface, TireModel,
    TireModelKind,
};

/// Largest load of the property tests, N (twice the static main-wheel load).
const MAX_LOAD_N: f64 = 40_000.0;
/// Tolerance on force comparisons, N.
const TOL_N: f64 = 1e-9;

fn surface() -> impl Strategy<Value = Surface> {
    prop_oneof![Just(Surface::dry()), Just(Surface::wet())]
}

fn kind() -> impl Strategy<Value = TireModelKind> {
    prop_oneof![
        Just(TireModelKind::MagicFormula),
        Just(TireModelKind::NoseCornering),
        Just(TireModelKind::Dugoff),
    ]
}

/// Slip ratios in [−1, 1], half of them in the linear range |λ| ≤ 0.1 where curvature effects
/// of the combined-slip method live.
fn slip_ratio() -> impl Strategy<Value = f64> {
    prop_oneof![-1.0..=1.0_f64, -0.1..=0.1_f64]
}

/// Slip angles in ±90°, half of them within ±5°.
fn slip_angle_deg() -> impl Strategy<Value = f64> {
    prop_oneof![-90.0..=90.0_f64, -5.0..=5.0_f64]
}

fn input(load_n: f64, slip_ratio: f64, angle_deg: f64, surface: Surface) -> ContactInput {
    ContactInput {
        load_n,
        slip_ratio,
        slip_angle_rad: angle_deg.to_radians(),
        speed_m_s: 30.0,
        surface,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2_000))]

    #[test]
    fn bounded_finite_odd_and_opposing_the_slip(
        kind in kind(), surface in surface(),
        load in 0.0..=MAX_LOAD_N, l in slip_ratio(), deg in slip_angle_deg(),
    ) {
        let model = kind.main_gear_preset();
        let i = input(load, l, deg, surface);
        let f = model.forces(&i);
        prop_assert!(f.fx_n.is_finite() && f.fy_n.is_finite() && f.mz_nm.is_finite());
        let limit = model.peak_friction(surface) * load;
        prop_assert!(f.tangential_n() <= limit * (1.0 + 1e-12) + TOL_N, "{f:?} vs {limit}");
        // Forces oppose the slip.
        prop_assert!(f.fx_n * l <= TOL_N && f.fy_n * deg <= TOL_N, "{f:?}");
        // Odd in α (Fy), even in α (Fx).
        let m = model.forces(&input(load, l, -deg, surface));
        prop_assert!((m.fy_n + f.fy_n).abs() <= TOL_N + 1e-12 * f.fy_n.abs());
        prop_assert!((m.fx_n - f.fx_n).abs() <= TOL_N + 1e-12 * f.fx_n.abs());
        // Rolling resistance c_rr·Fz, never in Fx.
        prop_assert!((f.rolling_resistance_n - 0.02 * load).abs() <= TOL_N);
    }

    #[test]
    fn magic_formula_side_force_falls_with_slip_ratio(
        surface in surface(), load in 1.0..=MAX_LOAD_N, deg in slip_angle_deg(),
        l1 in slip_ratio(), l2 in slip_ratio(),
    ) {
        // |Fy| non-increasing in |λ| at fixed α (docs/model.md §6.1).
        let mf = MagicFormula::thesis_main_gear();
        let (small, large) = if l1.abs() <= l2.abs() { (l1, l2) } else { (l2, l1) };
        let a = mf.forces(&input(load, small, deg, surface)).fy_n.abs();
        let b = mf.forces(&input(load, large, deg, surface)).fy_n.abs();
        prop_assert!(b <= a * (1.0 + 1e-12) + TOL_N, "|Fy|({large}) = {b} > |Fy|({small}) = {a}");
    }

    #[test]
    fn magic_formula_braking_force_falls_with_slip_angle(
        surface in surface(), load in 1.0..=MAX_LOAD_N, l in slip_ratio(),
        d1 in slip_angle_deg(), d2 in slip_angle_deg(),
    ) {
        // |Fx| non-increasing in |α| at fixed λ (docs/model.md §6.1).
        let mf = MagicFormula::thesis_main_gear();
        let (small, large) = if d1.abs() <= d2.abs() { (d1, d2) } else { (d2, d1) };
        let a = mf.forces(&input(load, l, small, surface)).fx_n.abs();
        let b = mf.forces(&input(load, l, large, surface)).fx_n.abs();
        prop_assert!(b <= a * (1.0 + 1e-12) + TOL_N, "|Fx|({large}°) = {b} > |Fx|({small}°) = {a}");
    }

    #[test]
    fn magic_formula_and_dugoff_friction_do_not_depend_on_load(
        surface in surface(), f1 in 100.0..=MAX_LOAD_N, f2 in 100.0..=MAX_LOAD_N,
        l in slip_ratio(), deg in slip_angle_deg(),
    ) {
        let models: [Box<dyn TireModel>; 2] =
            [Box::new(MagicFormula::thesis_main_gear()), Box::new(Dugoff::thesis_main_gear())];
        for m in &models {
            let a = m.forces(&input(f1, l, deg, surface));
            let b = m.forces(&input(f2, l, deg, surface));
            prop_assert!((a.fx_n / f1 - b.fx_n / f2).abs() <= 1e-12);
            prop_assert!((a.fy_n / f1 - b.fy_n / f2).abs() <= 1e-12);
        }
    }

    // Exact equality is the claim: the independent combination is the pure curve itself.
    #[allow(clippy::float_cmp)]
    #[test]
    fn independent_combination_is_the_pure_slip_curves_each_bounded_by_its_peak(
        surface in surface(), load in 0.0..=MAX_LOAD_N, l in slip_ratio(), deg in slip_angle_deg(),
    ) {
        // docs/model.md §6.1, thesis structure: Fx = −μx(λ)·Fz and Fy = −μy(α)·Fz whatever the
        // other slip, so each axis stays within its own peak D·Fz and the resultant within
        // √(D_x² + D_y²)·Fz. The oracle is the pure curve evaluated on its own.
        let mf = MagicFormula::thesis_main_gear().with_combination(SlipCombination::Independent);
        let curves = mf.curves(surface.condition);
        let f = mf.forces(&input(load, l, deg, surface));
        prop_assert_eq!(f.fx_n, -curves.longitudinal.value(l) * load);
        prop_assert_eq!(f.fy_n, -curves.lateral.value(deg.to_radians()) * load);
        prop_assert!(f.fx_n.abs() <= curves.longitudinal.d * load + TOL_N);
        prop_assert!(f.fy_n.abs() <= curves.lateral.d * load + TOL_N);
        let resultant = curves.longitudinal.d.hypot(curves.lateral.d);
        prop_assert!((mf.peak_friction(surface) - resultant).abs() <= 1e-15);
        prop_assert!(f.tangential_n() <= resultant * load * (1.0 + 1e-12) + TOL_N);
    }

    #[test]
    fn both_combinations_agree_in_pure_slip(
        surface in surface(), load in 0.0..=MAX_LOAD_N, l in slip_ratio(), deg in slip_angle_deg(),
    ) {
        // With the other slip exactly zero both methods are the pure-slip curve, bit for bit.
        let combined = MagicFormula::thesis_main_gear();
        let independent = combined.clone().with_combination(SlipCombination::Independent);
        for i in [input(load, l, 0.0, surface), input(load, 0.0, deg, surface)] {
            prop_assert_eq!(combined.forces(&i), independent.forces(&i));
        }
    }

    #[test]
    fn nose_side_force_grows_with_slip_angle(
        surface in surface(), load in 1.0..=MAX_LOAD_N, d1 in 0.0..=90.0_f64, d2 in 0.0..=90.0_f64,
    ) {
        // tanh is increasing: |Fy| non-decreasing in |α| (no post-peak fall-off in this law).
        let nose = NoseCornering::thesis_nose_gear();
        let (small, large) = if d1 <= d2 { (d1, d2) } else { (d2, d1) };
        let a = nose.forces(&input(load, 0.0, small, surface)).fy_n.abs();
        let b = nose.forces(&input(load, 0.0, large, surface)).fy_n.abs();
        prop_assert!(b >= a - TOL_N);
    }
}

#[test]
fn secant_of_every_table_2_1_curve_is_unimodal() {
    // The monotonicity argument of the combined-slip method needs g(u) = y(u)/u to rise to one
    // maximum and then fall. Check it on a fine grid for all four curves, u up to 10.
    use rollout_tire::MfCoefficients;
    for c in [
        MfCoefficients::thesis_dry_longitudinal(),
        MfCoefficients::thesis_wet_longitudinal(),
        MfCoefficients::thesis_dry_lateral(),
        MfCoefficients::thesis_wet_lateral(),
    ] {
        let g: Vec<f64> = (1..=200_000)
            .map(|i| {
                let u = i as f64 * 5e-5;
                c.value(u) / u
            })
            .collect();
        let falls_from = g.windows(2).position(|w| w[1] < w[0]).unwrap_or(g.len());
        assert!(
            g[falls_from..].windows(2).all(|w| w[1] <= w[0] + 1e-15),
            "{c:?}"
        );
    }
}

#[test]
fn magic_formula_monotonicity_on_a_dense_grid() {
    // Deterministic companion of the two property tests, dense where the dry longitudinal
    // curve is convex (λ < 0.1, α < 5°): each row and column must be non-increasing.
    let mf = MagicFormula::thesis_main_gear();
    for surface in [Surface::dry(), Surface::wet()] {
        let slips: Vec<f64> = (0..=200).map(|i| (i as f64 / 200.0).powi(2)).collect();
        let angles: Vec<f64> = (0..=200)
            .map(|i| (i as f64 / 200.0).powi(2) * 90_f64.to_radians())
            .collect();
        let mu = |l: f64, a: f64| mf.friction_coefficients(surface, l, a);
        for &l in &slips {
            for w in angles.windows(2) {
                let (a, b) = (mu(l, w[0]).0.abs(), mu(l, w[1]).0.abs());
                assert!(
                    b <= a * (1.0 + 1e-12),
                    "μx({l}, {}) = {b} > μx({l}, {}) = {a}",
                    w[1],
                    w[0]
                );
            }
        }
        for &a in &angles {
            for w in slips.windows(2) {
                let (p, q) = (mu(w[0], a).1.abs(), mu(w[1], a).1.abs());
                assert!(
                    q <= p * (1.0 + 1e-12),
                    "μy({}, {a}) = {q} > μy({}, {a}) = {p}",
                    w[1],
                    w[0]
                );
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5_000))]

    #[test]
    fn curve_matches_the_standard_library_formula(
        b in 0.5..=30.0_f64, c in 0.1..=1.99_f64, d in 0.05..=1.5_f64, e in -10.0..=1.0_f64,
        x in prop_oneof![-2.0..=2.0_f64, -1e4..=1e4_f64],
    ) {
        // The crate evaluates atan/sin with its own polynomials; the oracle uses std's.
        let curve = rollout_tire::MfCoefficients { b, c, d, e };
        prop_assert!(curve.validate().is_ok());
        let expected = crate::mf_oracle(b, c, d, e, x);
        prop_assert!((curve.value(x) - expected).abs() <= 1e-13 * d, "{} vs {expected}", curve.value(x));
    }
}

#[test]
fn secant_never_rises_when_e_is_above_the_threshold() {
    // MfCoefficients::secant_can_rise: for E ≥ −1 − C²/2 the secant y(x)/x is non-increasing
    // on x > 0, over the whole valid range of C (B and D only scale x and y). Checked on a
    // grid of (C, E) and a geometric grid of B·x up to 4e3, with std's atan/sin.
    for i in 0..=24 {
        let c = 0.1 + 1.89 * i as f64 / 24.0;
        let threshold = -1.0 - 0.5 * c * c;
        for j in 0..=24 {
            let e = threshold + (1.0 - threshold) * j as f64 / 24.0;
            let curve = rollout_tire::MfCoefficients {
                b: 1.0,
                c,
                d: 1.0,
                e,
            };
            assert!(!curve.secant_can_rise());
            let mut previous = f64::INFINITY;
            for k in 1..2_500 {
                let w = 0.05 * (1.004_f64.powi(k) - 1.0);
                let g = crate::mf_oracle(1.0, c, 1.0, e, w) / w;
                assert!(g <= previous * (1.0 + 1e-12), "C {c}, E {e}, w {w}");
                previous = g;
            }
        }
        // Just below the threshold the secant does rise near the origin.
        let curve = rollout_tire::MfCoefficients {
            b: 1.0,
            c,
            d: 1.0,
            e: threshold - 0.5,
        };
        assert!(curve.secant_can_rise());
        let g = |w: f64| crate::mf_oracle(1.0, c, 1.0, threshold - 0.5, w) / w;
        assert!(g(0.05) > g(0.01), "C {c}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 2_000, ..ProptestConfig::default() })]

    /// The velocity angle atan2(Vy, |Vx|) with the crate's `atan` is within 1e-14 relative of
    /// libm's `atan2` (the bound for hot-path approximations is 1e-12), from creep speeds to
    /// landing speeds, either sign, and for the tiny lateral speeds of a straight roll.
    #[test]
    fn velocity_angle_matches_libm_atan2(
        vx in -90.0..90.0_f64,
        vy in -90.0..90.0_f64,
        tiny in -1e-9..1e-9_f64,
    ) {
        for (y, x) in [(vy, vx), (tiny, vx), (vy, tiny), (vy, 0.0), (0.0, vx)] {
            let oracle = y.atan2(x.abs());
            let got = rollout_tire::velocity_angle_rad(y, x);
            let err = if oracle == 0.0 { got.abs() } else { ((got - oracle) / oracle).abs() };
            prop_assert!(err <= 1e-14, "atan2({y}, |{x}|): {got} vs {oracle}");
        }
    }
}
