//! Contact patch formulas of docs/model.md §10 and their check against Fz/p.

use approx::assert_relative_eq;
use rollout_wear::{ContactPatch, ContactSample, PatchSource, TreadParams};

use crate::common::AMBIENT_K;

fn loaded(load: f64, deflection: f64) -> ContactSample {
    let mut c = ContactSample::airborne(AMBIENT_K);
    c.load_n = load;
    c.deflection_m = deflection;
    c
}

#[test]
fn footprint_at_static_load_matches_the_formulas_and_the_pressure_check() {
    let p = TreadParams::reference_main();
    // Static load 18,909 N on the 0.8 MN/m tire spring (docs/model.md §7.1): δ = 0.023636 m.
    let delta = 18_909.0 / 0.8e6;
    let patch = ContactPatch::from_sample(&p, &loaded(18_909.0, delta));
    assert_eq!(patch.source, PatchSource::Deflection);
    assert_relative_eq!(
        patch.area_m2,
        2.3 * (0.146_f64 * 0.559).sqrt() * delta,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        patch.length_m,
        1.7 * (0.559 * delta - delta * delta).sqrt(),
        max_relative = 1e-12
    );
    // Tire & Rim Association ellipse 0.77·π·δ·sqrt((d − δ)(w − δ)) is equivalent (within 10 %).
    let tra = 0.77 * std::f64::consts::PI * delta * ((0.559 - delta) * (0.146 - delta)).sqrt();
    assert_relative_eq!(patch.area_m2, tra, max_relative = 0.10);
    // Check against A = Fz/p: the carcass carries part of the load, so the mean ground pressure
    // exceeds the inflation pressure by up to ≈ 30 % [E]; the two areas agree within 30 %.
    assert_relative_eq!(
        patch.load_over_pressure_m2,
        18_909.0 / 0.93e6,
        max_relative = 1e-12
    );
    assert_relative_eq!(
        patch.area_m2,
        patch.load_over_pressure_m2,
        max_relative = 0.30
    );
    // Footprint aspect: length ≈ 0.19 m on a 0.146 m wide tire (ellipse width 4A/(πl) < w).
    assert!(patch.length_m > 0.15 && patch.length_m < 0.25);
    assert!(4.0 * patch.area_m2 / (std::f64::consts::PI * patch.length_m) < 0.146);
}

#[test]
fn unknown_deflection_falls_back_to_load_over_pressure() {
    let p = TreadParams::reference_main();
    let patch = ContactPatch::from_sample(&p, &loaded(9_300.0, 0.0));
    assert_eq!(patch.source, PatchSource::LoadOverPressure);
    assert_relative_eq!(patch.area_m2, 0.01, max_relative = 1e-12);
    // Equivalent deflection A/(2.3·sqrt(w·d)) = 0.01/0.65706 = 0.015219 m.
    assert_relative_eq!(patch.deflection_m, 0.015219, max_relative = 1e-4);
}
