//! Health summary: critical volume, remaining groove depth, removal criterion.

use approx::assert_relative_eq;
use rollout_wear::{PeakTracker, RemovalReason, TireHealth, TreadParams, TreadState};

use crate::common::AMBIENT_K;

#[test]
fn critical_volumes_follow_the_band_formula() {
    // 2π·R·w_tread·d_groove: main 2π·0.2795·0.11·0.0065 = 1.2556e-3 m³ (docs/model.md §10 ≈ 1,250 cm³);
    // nose 2π·0.203·0.085·0.0055 = 5.963e-4 m³.
    assert_relative_eq!(
        TreadParams::reference_main().critical_volume_m3(),
        1.2556e-3,
        max_relative = 1e-4
    );
    assert_relative_eq!(
        TreadParams::reference_nose().critical_volume_m3(),
        5.963e-4,
        max_relative = 1e-3
    );
}

#[test]
fn remaining_groove_depth_and_removal() {
    let p = TreadParams::reference_main();
    let mut s = TreadState::initial(AMBIENT_K);
    // 400 cm³ worn: 0.0065 − 4e-4/(π·0.559·0.11) = 0.0065 − 0.0020706 = 0.0044294 m.
    s.worn_volume_m3 = 4.0e-4;
    let h = TireHealth::new(&p, &s, &PeakTracker::new(&s));
    assert_relative_eq!(h.remaining_groove_depth_m, 0.0044294, max_relative = 1e-4);
    assert_relative_eq!(h.worn_fraction, 4.0e-4 / 1.2556e-3, max_relative = 1e-4);
    assert_eq!(h.removal, None);
    // A 5 mm flat spot cuts through the remaining 4.43 mm.
    s.flat_spot_depth_m = 5.0e-3;
    let h = TireHealth::new(&p, &s, &PeakTracker::new(&s));
    assert_eq!(h.removal, Some(RemovalReason::FlatSpot));
    assert!(h.remaining_groove_at_flat_spot_m.abs() < 1e-15);
    // Worn to the critical volume.
    s.flat_spot_depth_m = 0.0;
    s.worn_volume_m3 = 1.3e-3;
    let h = TireHealth::new(&p, &s, &PeakTracker::new(&s));
    assert_eq!(h.removal, Some(RemovalReason::TreadWorn));
}
