//! Saxena et al. (2010) metrics against a small worked example computed by hand.

use approx::assert_relative_eq;
use rollout_phm::{
    alpha_lambda_accuracy, convergence, cumulative_relative_accuracy, prognostic_horizon,
    relative_accuracy, PhmError, PrognosticMetrics, RulPrediction,
};

/// End of life at t = 100; predictions at t = 20, 40, 60, 80 of RUL 90, 70, 45, 22.
/// True RUL r* = 80, 60, 40, 20; absolute errors M = 10, 10, 5, 2.
const EOL: f64 = 100.0;
fn example() -> Vec<RulPrediction> {
    [(20.0, 90.0), (40.0, 70.0), (60.0, 45.0), (80.0, 22.0)]
        .iter()
        .map(|&(time, rul)| RulPrediction { time, rul })
        .collect()
}

#[test]
fn prognostic_horizon_of_the_worked_example() {
    // α = 0.06: bounds ±6 landings. Errors 10, 10 are out, 5 and 2 in: i_α = 2 (t = 60),
    // PH = 100 − 60 = 40.
    assert_eq!(
        prognostic_horizon(&example(), EOL, 0.06).unwrap(),
        Some(40.0)
    );
    // α = 0.1: bounds ±10, every error ≤ 10: PH = 100 − 20 = 80.
    assert_eq!(
        prognostic_horizon(&example(), EOL, 0.1).unwrap(),
        Some(80.0)
    );
    // α = 0.01: bounds ±1, even the last error (2) is out: no horizon.
    assert_eq!(prognostic_horizon(&example(), EOL, 0.01).unwrap(), None);
    // A prediction leaving the bounds again resets i_α: errors 2, 2, 10, 2 with α = 0.05 → t = 80.
    let back_out: Vec<RulPrediction> = [(20.0, 82.0), (40.0, 62.0), (60.0, 50.0), (80.0, 22.0)]
        .iter()
        .map(|&(time, rul)| RulPrediction { time, rul })
        .collect();
    assert_eq!(
        prognostic_horizon(&back_out, EOL, 0.05).unwrap(),
        Some(20.0)
    );
}

#[test]
fn alpha_lambda_and_relative_accuracy_of_the_worked_example() {
    // λ = 0.5: t_λ = 20 + 0.5·(100 − 20) = 60; prediction 45 vs truth 40.
    // α = 0.2: cone [32, 48] contains 45 → true. α = 0.1: cone [36, 44] → false.
    assert!(alpha_lambda_accuracy(&example(), EOL, 0.2, 0.5).unwrap());
    assert!(!alpha_lambda_accuracy(&example(), EOL, 0.1, 0.5).unwrap());
    // RA = 1 − |40 − 45|/40 = 0.875.
    assert_relative_eq!(
        relative_accuracy(&example(), EOL, 0.5).unwrap(),
        0.875,
        max_relative = 1e-15
    );
    // λ = 0.6: t_λ = 68, the prediction in force is the one made at t = 60: again 0.875.
    assert_relative_eq!(
        relative_accuracy(&example(), EOL, 0.6).unwrap(),
        0.875,
        max_relative = 1e-15
    );
    // λ = 0.75: t_λ = 80: RA = 1 − |20 − 22|/20 = 0.9.
    assert_relative_eq!(
        relative_accuracy(&example(), EOL, 0.75).unwrap(),
        0.9,
        max_relative = 1e-15
    );
}

#[test]
fn cumulative_relative_accuracy_of_the_worked_example() {
    // RA(i) = 1 − 10/80, 1 − 10/60, 1 − 5/40, 1 − 2/20 = 0.875, 0.833…, 0.875, 0.9;
    // CRA = (0.875 + 5/6 + 0.875 + 0.9)/4 = 0.8708333…
    let expected = (0.875 + 5.0 / 6.0 + 0.875 + 0.9) / 4.0;
    assert_relative_eq!(
        cumulative_relative_accuracy(&example(), EOL).unwrap(),
        expected,
        max_relative = 1e-15
    );
}

#[test]
fn convergence_of_the_worked_example() {
    // Rectangles M = 10, 10, 5 over [20, 40], [40, 60], [60, 80]:
    //   area      = 20·10 + 20·10 + 20·5                                   = 500
    //   x moment  = ½·[(40² − 20²)·10 + (60² − 40²)·10 + (80² − 60²)·5]     = 23 000
    //   y moment  = ½·[20·10² + 20·10² + 20·5²]                            = 2 250
    //   x_c = 46, y_c = 4.5, C_M = √((46 − 20)² + 4.5²) = √696.25 = 26.3865…
    assert_relative_eq!(
        convergence(&example(), EOL).unwrap(),
        696.25_f64.sqrt(),
        max_relative = 1e-14
    );
    // A faster-converging set (errors 10, 2, 1, 0) has a smaller C_M.
    let faster: Vec<RulPrediction> = [(20.0, 90.0), (40.0, 62.0), (60.0, 41.0), (80.0, 20.0)]
        .iter()
        .map(|&(time, rul)| RulPrediction { time, rul })
        .collect();
    assert!(convergence(&faster, EOL).unwrap() < convergence(&example(), EOL).unwrap());
}

#[test]
fn all_metrics_together_and_bad_prediction_sets() {
    let m = PrognosticMetrics::evaluate(&example(), EOL, 0.2, 0.5).unwrap();
    // α = 0.2 → bounds ±20 contain every error: PH = 80.
    assert_eq!(m.prognostic_horizon, Some(80.0));
    assert!(m.alpha_lambda);
    assert_relative_eq!(m.relative_accuracy, 0.875, max_relative = 1e-15);

    assert!(matches!(
        prognostic_horizon(&[], EOL, 0.1),
        Err(PhmError::InvalidPredictions { .. })
    ));
    let mut late = example();
    late[3].time = 100.0;
    assert!(matches!(
        cumulative_relative_accuracy(&late, EOL),
        Err(PhmError::InvalidPredictions { index: 3, .. })
    ));
    let mut unordered = example();
    unordered[2].time = 30.0;
    assert!(matches!(
        convergence(&unordered, EOL),
        Err(PhmError::InvalidPredictions { index: 2, .. })
    ));
    assert!(matches!(
        alpha_lambda_accuracy(&example(), EOL, 0.1, 1.5),
        Err(PhmError::OutOfRange { name: "lambda", .. })
    ));
    assert!(matches!(
        prognostic_horizon(&example(), EOL, 0.0),
        Err(PhmError::NotPositive { name: "alpha", .. })
    ));
    assert!(matches!(
        convergence(&example()[..1], EOL),
        Err(PhmError::InvalidPredictions { .. })
    ));
}
