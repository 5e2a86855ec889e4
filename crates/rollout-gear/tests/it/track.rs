//! Tripod wheel track: monotone in stroke and within its bounds (docs/model.md §7.1).

use proptest::prelude::*;
use rollout_gear::{GearLegParams, TrackGeometry};

#[test]
fn reference_tripod_spans_the_thesis_track_extension() {
    let main = GearLegParams::reference_main();
    // docs/model.md §2: 1.255 m extended, up to +0.35 m (1.605 m) compressed.
    assert!((main.half_track_m(0.0) - 1.255).abs() < 1e-12);
    assert!((main.half_track_m(main.strut.max_stroke_m) - 1.605).abs() < 1e-12);
    // End-stop penetration does not move the wheel beyond its bounds.
    assert!((main.half_track_m(-1e-3) - 1.255).abs() < 1e-12);
    assert!((main.half_track_m(0.23) - 1.605).abs() < 1e-12);
}

#[test]
fn fixed_track_ignores_stroke() {
    let t = TrackGeometry::Fixed { half_track_m: 1.3 };
    for s in [-0.01, 0.0, 0.1, 0.3] {
        assert!((t.half_track_m(s, 0.22) - 1.3).abs() < 1e-15);
    }
}

proptest! {
    #[test]
    fn tripod_track_is_monotone_and_bounded(
        extended in 0.5..2.0_f64,
        growth in -0.5..0.5_f64,
        s_max in 0.05..0.5_f64,
        a in -0.1..0.6_f64,
        b in -0.1..0.6_f64,
    ) {
        let compressed = extended + growth;
        prop_assume!(compressed >= 0.0);
        let t = TrackGeometry::Tripod { extended_half_track_m: extended, compressed_half_track_m: compressed };
        prop_assert!(t.validate().is_ok());
        let (lo_s, hi_s) = if a <= b { (a, b) } else { (b, a) };
        let (y_lo, y_hi) = (t.half_track_m(lo_s, s_max), t.half_track_m(hi_s, s_max));
        // Monotone in the direction of growth.
        prop_assert!((y_hi - y_lo) * growth >= -1e-15);
        let (min, max) = (extended.min(compressed), extended.max(compressed));
        for y in [y_lo, y_hi] {
            prop_assert!(y >= min - 1e-12 && y <= max + 1e-12);
        }
        // Linear inside the stroke: the mid-stroke track is the mean of the ends.
        prop_assert!((t.half_track_m(0.5 * s_max, s_max) - 0.5 * (extended + compressed)).abs() < 1e-12);
    }
}
