//! Inlinable, branch-free `atan` and `sin` for the Magic Formula's hot path, accurate to
//! ~1e-15: cheaper than the libm calls (whose extra accuracy the physics does not need) and
//! free of data-dependent branches.
//!
//! - atan: reduced to |t| ≤ tan(π/8) by atan x = π/4 + atan((x − 1)/(x + 1)) or
//!   π/2 − atan(1/x); then atan t = t + t·s·R(s), s = t², with R a degree-8 Chebyshev fit
//!   (`mpmath.chebyfit`, 40 digits) of (atan(√s)/√s − 1)/s on [0, tan²(π/8)], max error
//!   2.4e-14, i.e. atan within 2e-15 (absolute).
//! - sin on [0, π]: reduced to x = min(θ, π − θ) ∈ [0, π/2]; then sin x = x + x·s·S(s),
//!   s = x², with S a degree-6 Chebyshev fit (`mpmath.chebyfit`, 40 digits) of
//!   (sin(√s)/√s − 1)/s on [0, (π/2)²], max error 1.9e-16, i.e. sin within 8e-16.
//!
//! - tanh (the nose cornering law's saturation): the odd Taylor series to x¹⁷ for |x| ≤ 1/8
//!   (first omitted term 2e-18 relative), (1 − t)/(1 + t) with t = exp(−2|x|) above (relative
//!   error ≤ (1 + 2t/(1 − t))·ε ≈ 8ε): about half the cost of libm's, which goes through
//!   `expm1`.
//!
//! The integration tests compare the Magic Formula built on them with the standard library's
//! `atan`/`sin` over the whole slip range; a property test compares `tanh` with the standard
//! library's.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

/// tan(3π/8): above it atan is reduced by π/2.
const TAN_3PI_8: f64 = 2.414_213_562_373_095;
/// tan(π/8): between it and tan(3π/8) atan is reduced by π/4.
const TAN_PI_8: f64 = 0.414_213_562_373_095_05;
/// The part of π/2 that f64 `FRAC_PI_2` misses.
const PI_2_LOW_BITS: f64 = 6.123_233_995_736_766e-17;

/// R(s) = (atan(√s)/√s − 1)/s on [0, tan²(π/8)], highest power first (see the module docs).
const ATAN_R: [f64; 9] = [
    -0.027_232_884_060_574_88,
    0.051_688_349_359_193_62,
    -0.065_509_073_075_630_9,
    0.076_810_452_027_429_48,
    -0.090_902_559_526_906_57,
    0.111_110_896_492_110_55,
    -0.142_857_139_303_785_66,
    0.199_999_999_977_248_88,
    -0.333_333_333_333_309_3,
];

/// S(s) = (sin(√s)/√s − 1)/s on [0, (π/2)²], highest power first (see the module docs).
const SIN_S: [f64; 7] = [
    -7.408_054_889_542_61e-13,
    1.605_097_224_413_563_6e-10,
    -2.505_197_292_154_555e-8,
    2.755_731_805_568_578_3e-6,
    -1.984_126_983_646_902_4e-4,
    8.333_333_333_325_933e-3,
    -1.666_666_666_666_665e-1,
];
#[inline(always)]
fn horner(z: f64, c: &[f64]) -> f64 {
    c.iter().fold(0.0, |acc, &k| acc * z + k)
}

/// atan(x) for x ≥ 0 (finite or +∞).
#[inline(always)]
pub(crate) fn atan_nonneg(x: f64) -> f64 {
    let big = x > TAN_3PI_8;
    let mid = x > TAN_PI_8;
    // t = −1/x (big), (x − 1)/(x + 1) (mid) or x: one division for all three.
    let num = if big {
        -1.0
    } else if mid {
        x - 1.0
    } else {
        x
    };
    let den = if big {
        x
    } else if mid {
        x + 1.0
    } else {
        1.0
    };
    let base = if big {
        FRAC_PI_2 + PI_2_LOW_BITS
    } else if mid {
        FRAC_PI_4 + 0.5 * PI_2_LOW_BITS
    } else {
        0.0
    };
    let t = num / den;
    let s = t * t;
    base + (t + t * s * horner(s, &ATAN_R))
}

/// sin(θ) for θ in [0, π].
#[inline(always)]
pub(crate) fn sin_0_pi(theta: f64) -> f64 {
    let x = theta.min(PI - theta);
    let s = x * x;
    x + x * s * horner(s, &SIN_S)
}

/// Below it the series is used, above it the exponential form.
const SERIES_LIMIT: f64 = 0.125;

/// T(s) = (tanh(√s)/√s − 1)/s truncated, highest power first: coefficients of x¹⁷ … x³.
const TANH_T: [f64; 8] = [
    0.000_590_027_440_945_586,
    -0.001_455_834_387_051_318_3,
    0.003_592_128_036_572_481,
    -0.008_863_235_529_902_197,
    0.021_869_488_536_155_203,
    -0.053_968_253_968_253_97,
    0.133_333_333_333_333_33,
    -0.333_333_333_333_333_3,
];

/// tanh(x) for any f64 (NaN gives NaN, ±∞ gives ±1).
#[inline]
pub(crate) fn tanh(x: f64) -> f64 {
    let a = x.abs();
    if a <= SERIES_LIMIT {
        let s = x * x;
        let t = TANH_T.iter().fold(0.0, |acc, &k| acc * s + k);
        x + x * s * t
    } else {
        let t = (-2.0 * a).exp();
        ((1.0 - t) / (1.0 + t)).copysign(x)
    }
}

#[cfg(test)]
mod tests {
    use super::tanh;
    use proptest::prelude::*;

    /// Relative error against the standard library (its `tanh` is within 1 ulp).
    fn rel_err(x: f64) -> f64 {
        let oracle = x.tanh();
        if oracle == 0.0 {
            tanh(x).abs()
        } else {
            ((tanh(x) - oracle) / oracle).abs()
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 2_000, ..ProptestConfig::default() })]

        /// Within 1e-14 relative of libm over the series range, the switch-over and the
        /// exponential range (the bound the hot-path approximations must meet is 1e-12).
        #[test]
        fn tanh_matches_libm(x in -40.0..40.0_f64, small in -0.3..0.3_f64, tiny in -1e-6..1e-6_f64) {
            for v in [x, small, tiny] {
                prop_assert!(rel_err(v) <= 1e-14, "x {v}: {} vs {}", tanh(v), v.tanh());
            }
        }
    }

    #[test]
    fn tanh_special_values_and_limit() {
        assert!(tanh(f64::NAN).is_nan());
        assert_eq!(tanh(f64::INFINITY).to_bits(), 1.0_f64.to_bits());
        assert_eq!(tanh(f64::NEG_INFINITY).to_bits(), (-1.0_f64).to_bits());
        assert_eq!(tanh(0.0).to_bits(), 0.0_f64.to_bits());
        for x in [
            0.125,
            0.125 + f64::EPSILON,
            -0.125,
            1e-300,
            5e-324,
            19.0,
            710.0,
        ] {
            assert!(rel_err(x) <= 1e-14, "x {x}");
        }
    }
}
