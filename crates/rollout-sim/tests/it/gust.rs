//! Gust shapes of docs/model.md §4.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use rollout_sim::{Gust, GustParams, GustSide};

#[test]
fn bump_rises_to_the_peak_at_half_length_and_returns_to_zero() {
    let g = Gust::Bump(GustParams::default());
    let l = 25.0 * 2.14;
    assert_abs_diff_eq!(g.lateral_wind_m_s(0.0), 0.0, epsilon = 1e-12);
    assert_relative_eq!(g.lateral_wind_m_s(l / 2.0), 15.24, max_relative = 1e-12);
    assert_relative_eq!(g.lateral_wind_m_s(l / 4.0), 7.62, max_relative = 1e-12);
    assert_abs_diff_eq!(g.lateral_wind_m_s(l), 0.0, epsilon = 1e-12);
    assert_abs_diff_eq!(g.lateral_wind_m_s(2.0 * l), 0.0, epsilon = 1e-12);
}

#[test]
fn constant_gust_is_held_after_half_length() {
    let g = Gust::Constant(GustParams::default());
    let l = 53.5;
    assert_relative_eq!(
        g.lateral_wind_m_s(0.49 * l),
        7.62 * (1.0 - (std::f64::consts::TAU * 0.49).cos()),
        max_relative = 1e-12
    );
    assert_abs_diff_eq!(g.lateral_wind_m_s(0.5 * l), 15.24, epsilon = 1e-12);
    assert_abs_diff_eq!(g.lateral_wind_m_s(10.0 * l), 15.24, epsilon = 1e-12);
}

#[test]
fn right_gust_mirrors_left_gust() {
    let left = Gust::Bump(GustParams::default());
    let right = Gust::Bump(GustParams {
        from: GustSide::FromRight,
        ..GustParams::default()
    });
    for i in 0..60 {
        let s = i as f64;
        let (l, r) = (left.lateral_wind_m_s(s), right.lateral_wind_m_s(s));
        assert_abs_diff_eq!(l, -r, epsilon = 0.0);
    }
    assert_abs_diff_eq!(Gust::None.lateral_wind_m_s(20.0), 0.0, epsilon = 1e-12);
}

#[test]
fn out_of_range_amplitude_names_the_field() {
    let g = Gust::Constant(GustParams {
        amplitude_m_s: -1.0,
        ..GustParams::default()
    });
    let err = g.validate("gust").unwrap_err();
    assert_eq!(err.path(), Some("gust.amplitude_m_s"));
    assert!(err.to_string().contains("-1"));
}
