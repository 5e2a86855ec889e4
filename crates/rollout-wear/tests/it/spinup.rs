//! Touchdown spin-up of a wheel from rest at constant ground speed.

use approx::assert_relative_eq;
use rollout_wear::TreadParams;

use crate::common::{spin_up, MAIN_INERTIA_KG_M2, MAIN_LOAD_N, MAIN_RE_M};

/// A simple analytic friction curve, μ(λ) = 0.8·(1 − exp(−λ/0.05)).
fn exponential_curve(lambda: f64) -> f64 {
    0.8 * (1.0 - (-lambda / 0.05).exp())
}

#[test]
fn spin_up_dissipates_half_j_omega_squared() {
    // J·dω/dt = μ·Fz·Re and D = ∫μFz·(V − ωRe)dt = (J/Re)∫(V − ωRe)dω = ½·J·(V/Re)² whatever
    // the curve: 0.5·1.2·(50/0.25)² = 24,000 J (docs/model.md §10).
    let p = TreadParams::reference_main();
    let v = 50.0;
    let run = spin_up(&p, exponential_curve, MAIN_LOAD_N, v, 0.3, 1e-5);
    let expected = 0.5 * MAIN_INERTIA_KG_M2 * (v / MAIN_RE_M).powi(2);
    assert_relative_eq!(expected, 24_000.0, max_relative = 1e-12);
    assert_relative_eq!(run.state.friction_work_j, expected, max_relative = 0.02);
    assert_relative_eq!(run.omega_rad_s, v / MAIN_RE_M, max_relative = 0.01);
    // "well under 0.1 s" (docs/model.md §10): saturated estimate J·(V/Re)/(0.8·Fz·Re) = 63 ms.
    assert!(
        run.spin_up_time_s < 0.1,
        "spin-up took {} s",
        run.spin_up_time_s
    );
}

#[test]
fn spin_up_energy_does_not_depend_on_the_load() {
    // The dissipation is ½·J·(V/Re)² for any load; at 40 m/s: 0.6·160² = 15,360 J.
    let p = TreadParams::reference_main();
    for load in [5_000.0, 12_000.0] {
        let run = spin_up(&p, exponential_curve, load, 40.0, 0.5, 1e-5);
        assert_relative_eq!(run.state.friction_work_j, 15_360.0, max_relative = 0.02);
    }
}
