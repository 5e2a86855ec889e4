//! Prognostic performance metrics of Saxena et al. (2010), "Metrics for offline evaluation of
//! prognostic performance", Int. J. Prognostics and Health Management 1(1).
//!
//! Input: point RUL predictions r(i) made at times t_i (strictly increasing, before the true end
//! of life t_EOL), the true RUL r*(i) = t_EOL − t_i, and t_P = t_0 the time of the first
//! prediction. Times are in any consistent unit (here: landings).
//!
//! - **Prognostic horizon** PH = t_EOL − t_iα, with i_α the first prediction from which **all**
//!   later predictions lie within r*(i) ± α·t_EOL (`None` if even the last one does not).
//! - **α–λ accuracy**: at t_λ = t_P + λ·(t_EOL − t_P), is (1 − α)·r*(t_λ) ≤ r(t_λ) ≤
//!   (1 + α)·r*(t_λ)? Saxena et al. assume a prediction exactly at t_λ; here the prediction
//!   in force is the latest one made at or before t_λ, compared with the true RUL at its own
//!   time t_i (so a prediction is never judged against a truth it could not know).
//! - **Relative accuracy** RA_λ = 1 − |r*(t_i) − r(t_i)| / r*(t_i) for that prediction.
//! - **Cumulative relative accuracy** CRA = (1/n)·Σ_i RA(i), uniform weights over all predictions.
//! - **Convergence** of the absolute error M(i) = |r*(i) − r(i)|, taken as constant over
//!   [t_i, t_{i+1}) (the last prediction closes the last interval): the distance from (t_P, 0) to
//!   the centre of mass (x_c, y_c) of the area under M,
//!   x_c = ½·Σ(t_{i+1}² − t_i²)·M(i) / Σ(t_{i+1} − t_i)·M(i),
//!   y_c = ½·Σ(t_{i+1} − t_i)·M(i)² / Σ(t_{i+1} − t_i)·M(i),
//!   C_M = sqrt((x_c − t_P)² + y_c²); smaller is faster convergence; 0 if M ≡ 0.

use serde::{Deserialize, Serialize};

use crate::error::{check_positive, check_range, PhmError};

/// One point RUL prediction.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RulPrediction {
    /// Time the prediction was made (e.g. landings flown).
    pub time: f64,
    /// Predicted RUL, same unit.
    pub rul: f64,
}

fn invalid(reason: &'static str, index: usize) -> PhmError {
    PhmError::InvalidPredictions { reason, index }
}

fn check(predictions: &[RulPrediction], eol: f64) -> Result<(), PhmError> {
    check_range("eol", eol, -f64::MAX, f64::MAX)?;
    if predictions.is_empty() {
        return Err(invalid("no prediction", 0));
    }
    for (i, p) in predictions.iter().enumerate() {
        if !(p.time.is_finite() && p.rul.is_finite()) {
            return Err(invalid("time and RUL must be finite", i));
        }
        if p.time >= eol {
            return Err(invalid(
                "predictions must be made before the end of life",
                i,
            ));
        }
        if i > 0 && p.time <= predictions[i - 1].time {
            return Err(invalid("prediction times must increase strictly", i));
        }
    }
    Ok(())
}

/// Prognostic horizon t_EOL − t_iα for bounds ±α·t_EOL (α > 0); `None` if never reached.
pub fn prognostic_horizon(
    predictions: &[RulPrediction],
    eol: f64,
    alpha: f64,
) -> Result<Option<f64>, PhmError> {
    check(predictions, eol)?;
    check_positive("alpha", alpha)?;
    let bound = alpha * eol.abs();
    let inside = |p: &RulPrediction| ((eol - p.time) - p.rul).abs() <= bound;
    let first = predictions
        .iter()
        .rposition(|p| !inside(p))
        .map_or(Some(0), |last_out| {
            (last_out + 1 < predictions.len()).then_some(last_out + 1)
        });
    Ok(first.map(|i| eol - predictions[i].time))
}

/// The prediction in force at t_λ (latest made at or before it).
fn at_lambda(
    predictions: &[RulPrediction],
    eol: f64,
    lambda: f64,
) -> Result<RulPrediction, PhmError> {
    check(predictions, eol)?;
    check_range("lambda", lambda, 0.0, 1.0)?;
    let t_p = predictions[0].time;
    let t_lambda = t_p + lambda * (eol - t_p);
    let p = predictions
        .iter()
        .rev()
        .find(|p| p.time <= t_lambda)
        .copied()
        .unwrap_or(predictions[0]);
    Ok(p)
}

/// α–λ accuracy: whether the prediction in force at t_λ is within ±α of the true RUL there.
pub fn alpha_lambda_accuracy(
    predictions: &[RulPrediction],
    eol: f64,
    alpha: f64,
    lambda: f64,
) -> Result<bool, PhmError> {
    check_positive("alpha", alpha)?;
    let p = at_lambda(predictions, eol, lambda)?;
    let truth = eol - p.time;
    Ok(p.rul >= (1.0 - alpha) * truth && p.rul <= (1.0 + alpha) * truth)
}

/// Relative accuracy RA_λ = 1 − |r* − r|/r* of the prediction in force at t_λ.
pub fn relative_accuracy(
    predictions: &[RulPrediction],
    eol: f64,
    lambda: f64,
) -> Result<f64, PhmError> {
    let p = at_lambda(predictions, eol, lambda)?;
    let truth = eol - p.time;
    Ok(1.0 - (truth - p.rul).abs() / truth)
}

/// Cumulative relative accuracy: mean of RA(i) = 1 − |r*(i) − r(i)|/r*(i) over all predictions.
pub fn cumulative_relative_accuracy(
    predictions: &[RulPrediction],
    eol: f64,
) -> Result<f64, PhmError> {
    check(predictions, eol)?;
    let sum: f64 = predictions
        .iter()
        .map(|p| {
            let truth = eol - p.time;
            1.0 - (truth - p.rul).abs() / truth
        })
        .sum();
    Ok(sum / predictions.len() as f64)
}

/// Convergence C_M of the absolute-error curve (needs at least two predictions).
pub fn convergence(predictions: &[RulPrediction], eol: f64) -> Result<f64, PhmError> {
    check(predictions, eol)?;
    if predictions.len() < 2 {
        return Err(invalid("convergence needs at least two predictions", 0));
    }
    let (mut area, mut mx, mut my) = (0.0, 0.0, 0.0);
    for pair in predictions.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let m = ((eol - a.time) - a.rul).abs();
        area += (b.time - a.time) * m;
        mx += 0.5 * (b.time * b.time - a.time * a.time) * m;
        my += 0.5 * (b.time - a.time) * m * m;
    }
    if area <= 0.0 {
        // A zero error curve has no centre of mass: perfect predictions converge at once.
        return Ok(0.0);
    }
    let (xc, yc) = (mx / area, my / area);
    Ok(((xc - predictions[0].time).powi(2) + yc * yc).sqrt())
}

/// All metrics of one prediction set, for reporting.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrognosticMetrics {
    /// Prognostic horizon for ±α·t_EOL bounds (`None` if never reached).
    pub prognostic_horizon: Option<f64>,
    /// α–λ accuracy at λ.
    pub alpha_lambda: bool,
    /// Relative accuracy at λ.
    pub relative_accuracy: f64,
    /// Cumulative relative accuracy.
    pub cumulative_relative_accuracy: f64,
    /// Convergence C_M of the absolute error.
    pub convergence: f64,
}

impl PrognosticMetrics {
    /// Evaluates every metric with one α (used for both the horizon and the α–λ cone) and λ.
    ///
    /// ```
    /// use rollout_phm::{PrognosticMetrics, RulPrediction};
    /// let perfect: Vec<RulPrediction> = [10.0, 20.0, 30.0]
    ///     .iter().map(|&t| RulPrediction { time: t, rul: 100.0 - t }).collect();
    /// let m = PrognosticMetrics::evaluate(&perfect, 100.0, 0.1, 0.5).unwrap();
    /// assert_eq!(m.prognostic_horizon, Some(90.0));
    /// assert_eq!(m.convergence, 0.0);
    /// ```
    pub fn evaluate(
        predictions: &[RulPrediction],
        eol: f64,
        alpha: f64,
        lambda: f64,
    ) -> Result<Self, PhmError> {
        Ok(Self {
            prognostic_horizon: prognostic_horizon(predictions, eol, alpha)?,
            alpha_lambda: alpha_lambda_accuracy(predictions, eol, alpha, lambda)?,
            relative_accuracy: relative_accuracy(predictions, eol, lambda)?,
            cumulative_relative_accuracy: cumulative_relative_accuracy(predictions, eol)?,
            convergence: if predictions.len() >= 2 {
                convergence(predictions, eol)?
            } else {
                0.0
            },
        })
    }
}
