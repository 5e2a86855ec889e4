//! Analytic friction curves written for the tests (independent of any tire crate).
//!
//! A Magic-Formula-like shape without curvature factor, `μ(λ) = D·sin(C·atan(B·λ))`. Its peak
//! is where `C·atan(Bλ) = π/2`, i.e. `λ_peak = tan(π/(2C))/B`; with C = 1.6 and
//! `B = tan(π/3.2)/0.15 = 9.98` the peak sits exactly at λ = 0.15 with μ = D, and
//! `μ(1) = D·sin(1.6·atan 9.98) = 0.71·D`. Its slope at λ* = 0.05 is
//! `D·C·B·cos(C·atan(Bλ))/(1 + (Bλ)²) = 1.6·9.977·0.7382/1.2489·D = 9.44·D` (8.1 dry,
//! 4.1 wet) — deliberately not the 7.5/6 the antiskid gains were designed for — and at
//! λ = 0 it is `D·C·B = 15.96·D`.

/// Shape factor C of the test curve.
pub const SHAPE_C: f64 = 1.6;
/// Slip at the friction peak.
pub const PEAK_SLIP: f64 = 0.15;
/// Dry peak friction (the Magic Formula's D, docs/model.md §6.1).
pub const DRY_PEAK: f64 = 0.86;
/// Wet peak friction.
pub const WET_PEAK: f64 = 0.43;

/// Stiffness factor B putting the peak at [`PEAK_SLIP`].
pub fn stiffness_b() -> f64 {
    (std::f64::consts::PI / (2.0 * SHAPE_C)).tan() / PEAK_SLIP
}

/// μ(λ) of the test curve with peak `d`.
pub fn friction(d: f64, slip: f64) -> f64 {
    d * (SHAPE_C * (stiffness_b() * slip).atan()).sin()
}

#[test]
fn the_test_curve_peaks_at_the_stated_slip() {
    // Finite differences: the slope changes sign at λ = 0.15 and the peak value is D.
    let h = 1e-6;
    let slope = |s: f64| (friction(1.0, s + h) - friction(1.0, s - h)) / (2.0 * h);
    assert!(slope(PEAK_SLIP - 1e-3) > 0.0 && slope(PEAK_SLIP + 1e-3) < 0.0);
    assert!((friction(DRY_PEAK, PEAK_SLIP) - DRY_PEAK).abs() < 1e-12);
    assert!((slope(0.0) - SHAPE_C * stiffness_b()).abs() < 1e-6);
    assert!((SHAPE_C * stiffness_b() - 15.96).abs() < 0.01);
    assert!((slope(0.05) - 9.44).abs() < 0.01, "{}", slope(0.05));
}
