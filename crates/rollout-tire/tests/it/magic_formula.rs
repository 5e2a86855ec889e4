//! The Magic Formula against an independently written formula, and its combined-slip method.

use crate::*;
use approx::{assert_abs_diff_eq, assert_relative_eq};
use rollout_tire::{MagicFormula, SlipCombination, Surface, SurfaceCondition, TireModel};

#[test]
fn pure_slip_matches_table_2_1_formula_on_both_surfaces() {
    let mf = MagicFormula::thesis_main_gear();
    let cases = [
        (Surface::dry(), DRY_LONGITUDINAL, DRY_LATERAL),
        (Surface::wet(), WET_LONGITUDINAL, WET_LATERAL),
    ];
    for (surface, (bx, cx, dx, ex), (by, cy, dy, ey)) in cases {
        for i in -20..=20 {
            let l = i as f64 / 20.0;
            let f = forces(&mf, 10_000.0, l, 0.0, surface);
            assert_relative_eq!(
                -f.fx_n,
                10_000.0 * mf_oracle(bx, cx, dx, ex, l),
                max_relative = 1e-12
            );
            assert_abs_diff_eq!(f.fy_n, 0.0);
            let a = (i as f64 * 4.5).to_radians();
            let f = forces(&mf, 10_000.0, 0.0, a, surface);
            assert_relative_eq!(
                -f.fy_n,
                10_000.0 * mf_oracle(by, cy, dy, ey, a),
                max_relative = 1e-12
            );
            assert_abs_diff_eq!(f.fx_n, 0.0);
        }
    }
}

#[test]
fn combined_slip_is_continuous_with_pure_slip() {
    // The exact-zero branch and the combined formula agree in the limit.
    let mf = MagicFormula::thesis_main_gear();
    for surface in [Surface::dry(), Surface::wet()] {
        for &l in &[0.01, 0.05, 0.177, 0.5, 1.0, -0.3] {
            let (pure, _) = mf.friction_coefficients(surface, l, 0.0);
            let (near, _) = mf.friction_coefficients(surface, l, 1e-12);
            assert_abs_diff_eq!(pure, near, epsilon = 1e-9);
        }
        for &a in &[0.01_f64, 0.1, 0.5, 1.5] {
            let (_, pure) = mf.friction_coefficients(surface, 0.0, a);
            let (_, near) = mf.friction_coefficients(surface, 1e-12, a);
            assert_abs_diff_eq!(pure, near, epsilon = 1e-9);
        }
    }
}

#[test]
fn braking_reduces_side_force_and_cornering_reduces_braking_force() {
    // The reason combined slip exists (docs/model.md §6.1): at λ = 0.1 and α = 5° on dry, each force
    // is clearly below its pure-slip value.
    let mf = MagicFormula::thesis_main_gear();
    let a = 5_f64.to_radians();
    let (mx_pure, _) = mf.friction_coefficients(Surface::dry(), 0.1, 0.0);
    let (_, my_pure) = mf.friction_coefficients(Surface::dry(), 0.0, a);
    let (mx, my) = mf.friction_coefficients(Surface::dry(), 0.1, a);
    assert!(mx < 0.95 * mx_pure, "{mx} vs {mx_pure}");
    assert!(my < 0.95 * my_pure, "{my} vs {my_pure}");
    // A locked wheel keeps little side force: at λ = 1 and α = 5°, μy < 0.1.
    let (_, my_locked) = mf.friction_coefficients(Surface::dry(), 1.0, a);
    assert!(my_locked < 0.1, "{my_locked}");
}

#[test]
fn independent_combination_keeps_the_side_force_of_a_locked_wheel() {
    // The thesis's structure [T] (docs/model.md §6.1): a locked wheel (λ = 1) at α = 5° on dry
    // keeps the pure-slip side force μy(5°) of Table 2.1's dry lateral curve, evaluated here
    // from the formula by hand, and its braking force is the pure μx(1) = 0.757 [D].
    let mf = MagicFormula::thesis_main_gear().with_combination(SlipCombination::Independent);
    let a = 5_f64.to_radians();
    let (by, cy, dy, ey) = DRY_LATERAL;
    let x = by * a;
    let my_hand = dy * (cy * (x - ey * (x - x.atan())).atan()).sin();
    let (mx, my) = mf.friction_coefficients(Surface::dry(), 1.0, a);
    assert_relative_eq!(my, my_hand, max_relative = 1e-12);
    assert_abs_diff_eq!(mx, 0.757, epsilon = 5e-4);
    // The default combination is the physical one, which takes most of that side force away.
    let (_, my_combined) =
        MagicFormula::thesis_main_gear().friction_coefficients(Surface::dry(), 1.0, a);
    assert!(my_combined < 0.5 * my, "{my_combined} vs {my}");
}

#[test]
fn slip_combination_reads_from_ron_and_defaults_to_combined() {
    let mf: MagicFormula = ron::from_str(
        "(dry: (longitudinal: (b: 6.5, c: 1.346, d: 0.86, e: -4.0), lateral: (b: 10.3, c: 1.324, d: 0.457, e: -1.347)), \
          wet: (longitudinal: (b: 10.5, c: 1.323, d: 0.43, e: -1.2), lateral: (b: 12.4, c: 1.312, d: 0.229, e: 0.126)), \
          rolling_resistance: 0.02, combination: Independent)",
    )
    .unwrap();
    assert_eq!(mf.combination, SlipCombination::Independent);
    let text = ron::to_string(&MagicFormula::thesis_main_gear()).unwrap();
    let without = text.replace(",combination:Combined", "");
    assert_ne!(text, without, "{text}");
    let parsed: MagicFormula = ron::from_str(&without).unwrap();
    assert_eq!(parsed.combination, SlipCombination::Combined);
}

#[test]
fn small_combined_slips_superpose_linearly() {
    // In the linear range both forces follow their slip stiffness B·C·D (brush-model limit).
    let mf = MagicFormula::thesis_main_gear();
    let (bx, cx, dx, _) = DRY_LONGITUDINAL;
    let (by, cy, dy, _) = DRY_LATERAL;
    let (l, a) = (1e-4, 1e-4);
    let (mx, my) = mf.friction_coefficients(Surface::dry(), l, a);
    assert_relative_eq!(mx, bx * cx * dx * l, max_relative = 1e-3);
    assert_relative_eq!(my, by * cy * dy * a, max_relative = 1e-3);
}

#[test]
fn custom_friction_scales_the_peak_and_keeps_the_slip_stiffness() {
    let mf = MagicFormula::thesis_main_gear();
    let half_dry = Surface::custom(SurfaceCondition::Dry, 0.4);
    // Peak over λ: 0.86 × 0.4/0.8 = 0.43.
    let peak = (1..=20_000)
        .map(|i| mf.friction_coefficients(half_dry, i as f64 * 5e-5, 0.0).0)
        .fold(f64::MIN, f64::max);
    assert_abs_diff_eq!(peak, 0.43, epsilon = 1e-6);
    assert_abs_diff_eq!(mf.peak_friction(half_dry), 0.43, epsilon = 1e-12);
    // Initial slope unchanged: B·C·D = 7.524.
    let slope = derivative(|l| mf.friction_coefficients(half_dry, l, 0.0).0, 0.0, 1e-7);
    let (bx, cx, dx, _) = DRY_LONGITUDINAL;
    assert_relative_eq!(slope, bx * cx * dx, max_relative = 1e-6);
    // Zero friction: no force.
    let none = Surface::custom(SurfaceCondition::Dry, 0.0);
    assert_eq!(mf.friction_coefficients(none, 0.3, 0.2), (0.0, 0.0));
    // At the reference friction the custom surface is the thesis surface.
    let same = Surface::custom(SurfaceCondition::Wet, 0.4);
    assert_eq!(
        mf.friction_coefficients(same, 0.2, 0.1),
        mf.friction_coefficients(Surface::wet(), 0.2, 0.1)
    );
}

#[test]
fn rolling_resistance_is_reported_apart_from_the_slip_force() {
    let mf = MagicFormula::thesis_main_gear();
    let f = forces(&mf, MAIN_STATIC_LOAD_N, 0.0, 0.0, Surface::dry());
    assert_abs_diff_eq!(f.fx_n, 0.0);
    assert_abs_diff_eq!(
        f.rolling_resistance_n,
        0.02 * MAIN_STATIC_LOAD_N,
        epsilon = 1e-9
    );
    assert_abs_diff_eq!(f.mz_nm, 0.0);
}

#[test]
fn out_of_range_inputs_are_clamped_and_non_finite_inputs_give_nan() {
    let mf = MagicFormula::thesis_main_gear();
    let over = forces(&mf, 1_000.0, 1.7, 2.0, Surface::dry());
    let edge = forces(
        &mf,
        1_000.0,
        1.0,
        std::f64::consts::FRAC_PI_2,
        Surface::dry(),
    );
    assert_eq!(over, edge);
    let negative_load = forces(&mf, -1_000.0, 0.2, 0.1, Surface::dry());
    assert_eq!(negative_load, rollout_tire::TireForces::default());
    let nan = forces(&mf, f64::NAN, 0.2, 0.1, Surface::dry());
    assert!(nan.fx_n.is_nan() && nan.fy_n.is_nan() && nan.rolling_resistance_n.is_nan());
}
