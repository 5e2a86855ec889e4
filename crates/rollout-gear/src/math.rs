//! Inlinable hyperbolic tangent for the seal friction's hot path, within a few ulps of libm's
//! `tanh` and about half its cost (libm's goes through `expm1`).
//!
//! - |x| ≤ 1/8: the odd Taylor series x + x·s·T(s), s = x², T truncated after the x¹⁷ term
//!   (coefficients 2^{2n}(2^{2n} − 1)·B_{2n}/(2n)!, B the Bernoulli numbers); the first
//!   omitted term is below 2.4e-4·x¹⁹, i.e. 2e-18 relative.
//! - |x| > 1/8: tanh |x| = (1 − t)/(1 + t) with t = exp(−2|x|) ≤ exp(−1/4) ≈ 0.78, so 1 − t is
//!   exact (Sterbenz) or well conditioned: relative error ≤ (1 + 2t/(1 − t))·ε ≈ 8ε.
//!
//! A property test compares it with the standard library's `tanh` over the whole range.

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
