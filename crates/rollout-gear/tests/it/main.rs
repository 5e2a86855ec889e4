//! Integration tests of `rollout-gear` (one test binary per crate): physics checked against
//! analytic results written out in the tests.

mod drop;
mod leg;
mod limits;
mod strut;
mod track;
mod validate;

/// Standard gravity, m/s² (docs/model.md §2), restated here so the tests do not borrow the crate's.
pub const G: f64 = 9.80665;

/// The analytic static stroke of a polytropic strut under a strut force F:
/// s = (V0/A)·(1 − (p0·A/F)^(1/n)).
pub fn analytic_stroke(p0_pa: f64, area_m2: f64, v0_m3: f64, n: f64, force_n: f64) -> f64 {
    v0_m3 / area_m2 * (1.0 - (p0_pa * area_m2 / force_n).powf(1.0 / n))
}

/// The polytropic air force F = p0·A·(V0/(V0 − A·s))^n (docs/model.md §7.1).
pub fn polytropic_force(p0_pa: f64, area_m2: f64, v0_m3: f64, n: f64, stroke_m: f64) -> f64 {
    p0_pa * area_m2 * (v0_m3 / (v0_m3 - area_m2 * stroke_m)).powf(n)
}
