//! Inlinable `sin_cos` for the small angles of a roll-out (attitude, steering), within a few
//! ulps of libm's and several times cheaper.
//!
//! For |x| ≤ π/4 the Taylor series: sin x = x + x·s·S(s) through the x¹⁵ term and
//! cos x = 1 + s·C(s) through the x¹⁶ term, s = x²; the first omitted terms are below
//! (π/4)¹⁷/17! = 4.6e-17 and (π/4)¹⁸/18! = 2.0e-18, so the error is the evaluation's rounding
//! (a few ulps). Larger angles (a heading across the runway) take libm's `sin_cos`. A test
//! compares both branches with libm over a dense sweep.

use std::f64::consts::FRAC_PI_4;

/// S(s) = (sin(√s)/√s − 1)/s truncated, highest power first: −1/3!, 1/5!, … −1/15!.
const SIN_S: [f64; 7] = [
    -7.647_163_731_819_816e-13,
    1.605_904_383_682_161_3e-10,
    -2.505_210_838_544_172e-8,
    2.755_731_922_398_589_3e-6,
    -1.984_126_984_126_984e-4,
    8.333_333_333_333_333e-3,
    -1.666_666_666_666_666_6e-1,
];

/// C(s) = (cos(√s) − 1)/s truncated, highest power first: −1/2!, 1/4!, … 1/16!.
const COS_C: [f64; 8] = [
    4.779_477_332_387_385e-14,
    -1.147_074_559_772_972_5e-11,
    2.087_675_698_786_81e-9,
    -2.755_731_922_398_589e-7,
    2.480_158_730_158_73e-5,
    -1.388_888_888_888_889e-3,
    4.166_666_666_666_666_4e-2,
    -0.5,
];

#[inline(always)]
fn horner(z: f64, c: &[f64]) -> f64 {
    c.iter().fold(0.0, |acc, &k| acc * z + k)
}

/// (sin x, cos x).
#[inline]
pub(crate) fn sin_cos(x: f64) -> (f64, f64) {
    if x.abs() <= FRAC_PI_4 {
        let s = x * x;
        (x + x * s * horner(s, &SIN_S), 1.0 + s * horner(s, &COS_C))
    } else {
        x.sin_cos()
    }
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    fn rel(a: f64, b: f64) -> f64 {
        if b == 0.0 {
            a.abs()
        } else {
            ((a - b) / b).abs()
        }
    }

    /// Within 1e-14 relative of libm (the bound for hot-path approximations is 1e-12) over a
    /// dense sweep of ±1 rad (both branches), tiny angles, and the special values.
    #[test]
    fn sin_cos_matches_libm() {
        let n = 200_000;
        let mut worst: f64 = 0.0;
        for i in 0..=n {
            let x = -1.0 + 2.0 * i as f64 / n as f64;
            for v in [x, x * 1e-6, x * 1e-150] {
                let (s, c) = sin_cos(v);
                worst = worst.max(rel(s, v.sin())).max(rel(c, v.cos()));
            }
        }
        assert!(worst <= 1e-14, "worst relative error {worst:e}");
        let (s, c) = sin_cos(0.0);
        assert_eq!(
            (s.to_bits(), c.to_bits()),
            (0.0_f64.to_bits(), 1.0_f64.to_bits())
        );
        assert!(sin_cos(f64::NAN).0.is_nan() && sin_cos(f64::NAN).1.is_nan());
    }
}
