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
//! The integration tests compare the Magic Formula built on them with the standard library's
//! `atan`/`sin` over the whole slip range.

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
