//! Coverage of the particle filter's RUL bands over many tire histories: how often the band at
//! a given level contains the true RUL, and how wide it is.
//!
//! A band is only worth what its coverage is (docs/model.md §11): a 90 % band must contain the true
//! RUL in about 90 % of the checks of many tire histories. For each history (the true worn
//! volume after every landing, until the tire reaches the critical volume) a fresh
//! [`ParticleFilter`] is fed a tread-depth reading d = d_new − V/A_band + σ_g·z (z ~ N(0, 1),
//! read as ≥ 0) every `checks_every` landings while the tire is fitted; at each check the RUL
//! band at every level is compared with the true RUL (landings from the check to the removal).
//! Tire i uses ChaCha8 streams of the seed derived from i only, so a tally does not depend on
//! the order in which the histories are processed (the caller may run them in parallel and
//! [`merge`](CoverageTally::merge) the tallies).

use rand::Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

use crate::error::{check_positive, check_range, PhmError};
use crate::filter::{CheckMeasurement, FilterParams, ParticleFilter};
use crate::stats::stream_rng;

/// The band levels of the coverage study by default: 50, 80, 90 and 95 % \[E\].
pub const DEFAULT_BAND_LEVELS: [f64; 4] = [0.5, 0.8, 0.9, 0.95];

/// The settings of a coverage study.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoverageConfig {
    /// Landings between two tread-depth checks, − (≥ 1).
    pub checks_every: u64,
    /// Gauge noise σ_g of a tread-depth reading, m (> 0).
    pub gauge_std_dev_m: f64,
    /// Central band levels to evaluate, each in (0, 1) (default [`DEFAULT_BAND_LEVELS`]).
    pub levels: Vec<f64>,
    /// Seed of the filters, gauge readings and RUL simulations.
    pub seed: u64,
}

impl CoverageConfig {
    /// Checks the interval, the gauge noise and the levels.
    pub fn validate(&self) -> Result<(), PhmError> {
        check_range("checks_every", self.checks_every as f64, 1.0, 1e6)?;
        check_positive("gauge_std_dev_m", self.gauge_std_dev_m)?;
        if self.levels.is_empty() {
            return Err(PhmError::OutOfRange {
                name: "levels (count)",
                value: 0.0,
                min: 1.0,
                max: f64::MAX,
            });
        }
        for &l in &self.levels {
            check_range("levels", l, f64::MIN_POSITIVE, 1.0 - f64::EPSILON)?;
        }
        Ok(())
    }
}

/// Counts of a coverage study (mergeable across histories).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CoverageTally {
    /// The band levels, in the config's order.
    pub levels: Vec<f64>,
    /// Tire histories evaluated.
    pub tires: usize,
    /// Checks evaluated (over all tires).
    pub checks: usize,
    /// Per level: checks whose band contained the true RUL.
    pub covered: Vec<usize>,
    /// Per level: sum of the band widths (upper − lower quantile), landings.
    pub width_sum_landings: Vec<f64>,
}

impl CoverageTally {
    /// An empty tally for `levels`.
    pub fn new(levels: &[f64]) -> Self {
        Self {
            levels: levels.to_vec(),
            tires: 0,
            checks: 0,
            covered: vec![0; levels.len()],
            width_sum_landings: vec![0.0; levels.len()],
        }
    }

    /// Adds another tally of the same levels.
    pub fn merge(mut self, other: &Self) -> Self {
        self.tires += other.tires;
        self.checks += other.checks;
        for (a, b) in self.covered.iter_mut().zip(&other.covered) {
            *a += b;
        }
        for (a, b) in self
            .width_sum_landings
            .iter_mut()
            .zip(&other.width_sum_landings)
        {
            *a += b;
        }
        self
    }

    /// The summary per level.
    pub fn levels(&self) -> Vec<LevelCoverage> {
        let n = self.checks.max(1) as f64;
        self.levels
            .iter()
            .zip(&self.covered)
            .zip(&self.width_sum_landings)
            .map(|((&level, &covered), &width)| LevelCoverage {
                level,
                covered,
                coverage: if self.checks == 0 {
                    f64::NAN
                } else {
                    covered as f64 / n
                },
                mean_width_landings: if self.checks == 0 {
                    f64::NAN
                } else {
                    width / n
                },
            })
            .collect()
    }
}

/// Coverage of one band level.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct LevelCoverage {
    /// Band level (nominal coverage), −.
    pub level: f64,
    /// Checks whose band contained the true RUL.
    pub covered: usize,
    /// Fraction of the checks whose band contained the true RUL, − (NaN without checks).
    pub coverage: f64,
    /// Mean band width, landings (NaN without checks).
    pub mean_width_landings: f64,
}

/// Evaluates the bands of one tire history. `worn_m3[k]` is the true worn volume after landing
/// k + 1; the tire is removed at the first landing where it reaches the filter's critical
/// volume (a history that never reaches it is censored: its checks have no true RUL and are
/// skipped). `tire` selects the random streams (use the history's index).
pub fn tire_coverage(
    worn_m3: &[f64],
    filter: &FilterParams,
    config: &CoverageConfig,
    tire: u64,
) -> Result<CoverageTally, PhmError> {
    config.validate()?;
    let mut tally = CoverageTally::new(&config.levels);
    tally.tires = 1;
    let Some(removal) = worn_m3
        .iter()
        .position(|&v| v >= filter.critical_volume_m3)
        .map(|i| i as u64 + 1)
    else {
        return Ok(tally);
    };
    // Streams: 2·tire for the filter, 2·tire + 1 for the gauge; RUL seeds from the tire too.
    let filter_seed = config.seed.wrapping_add(2 * tire);
    let mut pf = ParticleFilter::new(*filter, filter_seed)?;
    let mut gauge = stream_rng(config.seed, 2 * tire + 1);
    let g = filter.gauge;
    let mut at = config.checks_every;
    let mut check = 0_u64;
    while at < removal {
        let true_worn = worn_m3[(at - 1) as usize];
        let z: f64 = gauge.sample(StandardNormal);
        let depth =
            (g.new_depth_m - true_worn / g.band_area_m2 + config.gauge_std_dev_m * z).max(0.0);
        pf.advance(config.checks_every);
        pf.update(&CheckMeasurement::TreadDepth {
            depth_m: depth,
            std_dev_m: config.gauge_std_dev_m,
        })?;
        check += 1;
        let d = pf.rul_distribution(filter_seed.wrapping_mul(1_000_003).wrapping_add(check));
        let truth = (removal - at) as f64;
        for (k, &level) in config.levels.iter().enumerate() {
            let (lo, hi) = d.central_band(level);
            if lo <= truth && truth <= hi {
                tally.covered[k] += 1;
            }
            tally.width_sum_landings[k] += hi - lo;
        }
        tally.checks += 1;
        at += config.checks_every;
    }
    Ok(tally)
}

/// [`tire_coverage`] over every history (serially), merged; history i uses index i.
pub fn rul_band_coverage(
    histories: &[Vec<f64>],
    filter: &FilterParams,
    config: &CoverageConfig,
) -> Result<CoverageTally, PhmError> {
    let mut total = CoverageTally::new(&config.levels);
    for (i, h) in histories.iter().enumerate() {
        total = total.merge(&tire_coverage(h, filter, config, i as u64)?);
    }
    Ok(total)
}
