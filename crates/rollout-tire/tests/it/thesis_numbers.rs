//! The thesis's own figures (docs/model.md §6): asymptotes, check points, peak, stiffnesses.
//!
//! Expected values are the published three-decimal figures; the tolerance is their rounding
//! (±0.0005) unless a looser one is stated by the spec (Cα ±0.1 kN/rad).

use crate::*;
use approx::assert_abs_diff_eq;
use rollout_tire::{
    CorneringStiffness, Dugoff, MagicFormula, MfCoefficients, NoseCornering, Surface,
};

fn mu_x(surface: Surface, slip_ratio: f64) -> f64 {
    let f = forces(
        &MagicFormula::thesis_main_gear(),
        MAIN_STATIC_LOAD_N,
        slip_ratio,
        0.0,
        surface,
    );
    -f.fx_n / MAIN_STATIC_LOAD_N
}

#[test]
fn asymptotes_match_table_2_1() {
    // y_s = D·sin(πC/2): 0.736, 0.376, 0.399, 0.202 [T].
    let cases = [
        (MfCoefficients::thesis_dry_longitudinal(), 0.736),
        (MfCoefficients::thesis_wet_longitudinal(), 0.376),
        (MfCoefficients::thesis_dry_lateral(), 0.399),
        (MfCoefficients::thesis_wet_lateral(), 0.202),
    ];
    for (c, ys) in cases {
        assert_abs_diff_eq!(c.asymptote(), ys, epsilon = THREE_DECIMALS);
        // The curve really tends to it: at x = 1e6 the outer atan is within 1e-6 of π/2.
        assert_abs_diff_eq!(c.value(1e6), ys, epsilon = THREE_DECIMALS);
    }
}

#[test]
fn dry_longitudinal_check_points() {
    assert_abs_diff_eq!(mu_x(Surface::dry(), 0.05), 0.393, epsilon = THREE_DECIMALS);
    assert_abs_diff_eq!(mu_x(Surface::dry(), 1.0), 0.757, epsilon = THREE_DECIMALS);
}

#[test]
fn wet_longitudinal_check_point() {
    assert_abs_diff_eq!(mu_x(Surface::wet(), 0.05), 0.274, epsilon = THREE_DECIMALS);
}

#[test]
fn dry_longitudinal_peak_is_0_86_near_0_177() {
    // Scan λ ∈ (0, 1] in steps of 1e-5.
    let (lambda_peak, mu_peak) = (1..=100_000)
        .map(|i| {
            let l = i as f64 * 1e-5;
            (l, mu_x(Surface::dry(), l))
        })
        .fold((0.0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    assert_abs_diff_eq!(mu_peak, 0.86, epsilon = THREE_DECIMALS);
    assert_abs_diff_eq!(lambda_peak, 0.177, epsilon = THREE_DECIMALS);
}

#[test]
fn initial_slopes_are_bcd() {
    // B·C·D = 7.52 (dry λ) and 6.23 /rad (dry α) [D]; finite differences of the model's forces.
    let mf = MagicFormula::thesis_main_gear();
    let h = 1e-7;
    let kx = derivative(
        |l| -forces(&mf, MAIN_STATIC_LOAD_N, l, 0.0, Surface::dry()).fx_n / MAIN_STATIC_LOAD_N,
        0.0,
        h,
    );
    let ky = derivative(
        |a| -forces(&mf, MAIN_STATIC_LOAD_N, 0.0, a, Surface::dry()).fy_n / MAIN_STATIC_LOAD_N,
        0.0,
        h,
    );
    assert_abs_diff_eq!(kx, 7.52, epsilon = 5e-3);
    assert_abs_diff_eq!(ky, 6.23, epsilon = 5e-3);
}

#[test]
fn nose_cornering_stiffness_at_static_load() {
    // Cα(6,679 N) = 44.9 kN/rad ± 0.1 [D], measured as −dFy/dα at α = 0 by finite differences.
    let nose = NoseCornering::thesis_nose_gear();
    let slope = derivative(
        |a| -forces(&nose, NOSE_STATIC_LOAD_N, 0.0, a, Surface::dry()).fy_n,
        0.0,
        1e-7,
    );
    assert_abs_diff_eq!(slope, 44_900.0, epsilon = 100.0);
    // The same from the stiffness function, and 6.72 /rad per unit load [D].
    let k = CorneringStiffness::thesis_nose_gear().at_load(NOSE_STATIC_LOAD_N);
    assert_abs_diff_eq!(k, 44_900.0, epsilon = 100.0);
    assert_abs_diff_eq!(k / NOSE_STATIC_LOAD_N, 6.72, epsilon = 5e-3);
}

#[test]
fn dugoff_initial_slopes_equal_pacejka() {
    // docs/model.md §6.3: the Dugoff stiffnesses reproduce the Pacejka initial slopes.
    let mf = MagicFormula::thesis_main_gear();
    let dugoff = Dugoff::thesis_main_gear();
    let h = 1e-7;
    let expected = [(Surface::dry(), 7.52, 6.23), (Surface::wet(), 5.97, 3.73)];
    for (surface, kx_spec, ky_spec) in expected {
        let slope_x = |m: &dyn rollout_tire::TireModel| {
            derivative(
                |l| -forces(m, MAIN_STATIC_LOAD_N, l, 0.0, surface).fx_n / MAIN_STATIC_LOAD_N,
                0.0,
                h,
            )
        };
        let slope_y = |m: &dyn rollout_tire::TireModel| {
            derivative(
                |a| -forces(m, MAIN_STATIC_LOAD_N, 0.0, a, surface).fy_n / MAIN_STATIC_LOAD_N,
                0.0,
                h,
            )
        };
        let (dx, dy) = (slope_x(&dugoff), slope_y(&dugoff));
        let (px, py) = (slope_x(&mf), slope_y(&mf));
        assert_abs_diff_eq!(dx, px, epsilon = 1e-5);
        assert_abs_diff_eq!(dy, py, epsilon = 1e-5);
        assert_abs_diff_eq!(dx, kx_spec, epsilon = 5e-3);
        assert_abs_diff_eq!(dy, ky_spec, epsilon = 5e-3);
    }
}
