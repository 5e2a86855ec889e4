//! Small statistics helpers: seeded per-sample random streams, quantiles, weighted quantiles.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random stream of one Monte Carlo sample: ChaCha8 keyed by `seed`, stream `stream`.
///
/// Each sample owns its stream, so results do not depend on the order (or the thread) in which
/// samples are drawn.
pub(crate) fn stream_rng(seed: u64, stream: u64) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(stream);
    rng
}

/// Mean and population standard deviation (divisor n; 0 for fewer than 2 values).
pub(crate) fn mean_std(values: &[f64]) -> (f64, f64) {
    if values.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    (mean, var.sqrt())
}

/// Quantile `q ∈ [0, 1]` of **sorted** values by linear interpolation between order statistics
/// (Hyndman & Fan type 7, the NumPy default).
pub(crate) fn quantile_sorted(sorted: &[f64], q: f64) -> f64 {
    match sorted.len() {
        0 => f64::NAN,
        1 => sorted[0],
        n => {
            let h = (n - 1) as f64 * q.clamp(0.0, 1.0);
            let lo = h.floor() as usize;
            let hi = (lo + 1).min(n - 1);
            sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
        }
    }
}
/// Weighted quantile: the smallest value whose cumulative normalised weight reaches `q`
/// (inverse of the weighted empirical distribution). `pairs` are (value, weight), weights ≥ 0.
pub(crate) fn weighted_quantile(pairs: &mut [(f64, f64)], q: f64) -> f64 {
    pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let total: f64 = pairs.iter().map(|p| p.1).sum();
    let target = q.clamp(0.0, 1.0) * total;
    let mut cumulative = 0.0;
    for &(value, weight) in pairs.iter() {
        cumulative += weight;
        if cumulative >= target {
            return value;
        }
    }
    pairs.last().map_or(f64::NAN, |p| p.0)
}
