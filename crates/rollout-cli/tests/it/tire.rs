//! End-to-end tests of `rollout tire`: point evaluation against the thesis figures, bad input,
//! and the curve files.

use crate::common::{rollout, stderr, stdout, temp_dir};
use serde_json::Value;

/// Half a unit in the third decimal: the rounding of the thesis's three-decimal figures.
const THREE_DECIMALS: f64 = 5e-4;

/// Runs a point evaluation with `--json` and parses the object it prints.
fn point(args: &[&str]) -> Value {
    let mut all = vec!["tire", "--json"];
    all.extend_from_slice(args);
    let out = rollout(&all);
    assert!(out.status.success(), "{}", stderr(&out));
    serde_json::from_str(&stdout(&out)).expect("one JSON object")
}

fn number(v: &Value, key: &str) -> f64 {
    v[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing in {v}"))
}

#[test]
fn point_evaluation_reproduces_the_thesis_figures() {
    // docs/model.md §6.1 checks [D]: dry μ(0.05) = 0.393, μ(1) = 0.757, wet μ(0.05) = 0.274.
    let cases = [
        ("dry", "0.05", 0.393),
        ("dry", "1", 0.757),
        ("wet", "0.05", 0.274),
        ("dry", "0.177", 0.86),
    ];
    for (surface, slip, mu) in cases {
        let v = point(&[
            "--model",
            "magic-formula",
            "--surface",
            surface,
            "--load",
            "18909",
            "--slip-ratio",
            slip,
        ]);
        assert!(
            (number(&v, "mu_x") - mu).abs() < THREE_DECIMALS,
            "{surface} {slip}: {v}"
        );
        // Braking slip gives a braking (negative) force; μx = −Fx/Fz.
        assert!(number(&v, "fx_n") < 0.0);
        assert!((number(&v, "fx_n") + mu * 18_909.0).abs() < THREE_DECIMALS * 18_909.0);
        assert!(number(&v, "fy_n").abs() < 1e-9);
        assert!((number(&v, "rolling_resistance_n") - 0.02 * 18_909.0).abs() < 1e-6);
        assert!((number(&v, "load_n") - 18_909.0).abs() < 1e-9);
        assert_eq!(v["surface"], surface);
    }
}

#[test]
fn point_evaluation_of_the_other_models() {
    // Nose cornering: at α = 0.01° the tanh law is linear, so −Fy/α = Cα(6,679 N) = 44.9 kN/rad.
    let v = point(&[
        "--model",
        "nose-cornering",
        "--load",
        "6679",
        "--slip-angle-deg",
        "0.01",
    ]);
    let c_alpha = -number(&v, "fy_n") / 0.01_f64.to_radians();
    assert!((c_alpha - 44_900.0).abs() < 100.0, "{v}");
    assert!(number(&v, "mu_y") > 0.0 && number(&v, "fx_n").abs() < 1e-12);
    // Dugoff: a locked wheel slides at the runway friction, μx = 0.4 on wet.
    let v = point(&[
        "--model",
        "dugoff",
        "--surface",
        "wet",
        "--load",
        "18909",
        "--slip-ratio",
        "1",
    ]);
    assert!((number(&v, "mu_x") - 0.4).abs() < 1e-9, "{v}");
    // Negative slip angle: positive side force, negative μy.
    let v = point(&["--load", "10000", "--slip-angle-deg", "-3"]);
    assert!(number(&v, "fy_n") > 0.0 && number(&v, "mu_y") < 0.0, "{v}");
    assert_eq!(v["model"], "magic-formula");
}

#[test]
fn zero_load_gives_null_friction_coefficients() {
    let v = point(&["--load", "0", "--slip-ratio", "0.1"]);
    assert!(v["mu_x"].is_null() && v["mu_y"].is_null(), "{v}");
    assert!(number(&v, "fx_n").abs() < 1e-12);
}

/// Runs `rollout tire` with `args`, expects a bad-input failure, returns its stderr.
fn bad_input(args: &[&str]) -> String {
    let mut all = vec!["tire"];
    all.extend_from_slice(args);
    let out = rollout(&all);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
    let err = stderr(&out);
    assert!(!err.contains("panicked"), "{err}");
    err
}

#[test]
fn bad_input_names_the_value_and_the_allowed_range() {
    let err = bad_input(&["--load", "-5", "--json"]);
    assert!(
        err.contains("--load -5") && err.contains("[0, inf]"),
        "{err}"
    );
    assert_eq!(err.trim().lines().count(), 1, "{err}");

    let err = bad_input(&["--load", "NaN"]);
    assert!(
        err.contains("--load NaN") && err.contains("finite"),
        "{err}"
    );

    let err = bad_input(&["--load", "1000", "--slip-ratio", "1.5"]);
    assert!(
        err.contains("--slip-ratio 1.5") && err.contains("[-1, 1]"),
        "{err}"
    );

    let err = bad_input(&["--load", "1000", "--slip-angle-deg", "inf"]);
    assert!(
        err.contains("--slip-angle-deg inf") && err.contains("finite"),
        "{err}"
    );

    let err = bad_input(&["--load", "1000", "--friction", "3"]);
    assert!(
        err.contains("--friction 3") && err.contains("[0, 1.5]"),
        "{err}"
    );

    let err = bad_input(&["--slip-ratio", "0.1"]);
    assert!(err.contains("--load"), "{err}");

    // Unknown model: clap lists the allowed values.
    let err = bad_input(&["--model", "pacejka", "--load", "1000"]);
    for name in ["magic-formula", "nose-cornering", "dugoff"] {
        assert!(err.contains(name), "{err}");
    }
}

#[test]
fn curve_mode_writes_csv_and_labelled_svg() {
    let dir = temp_dir("tire-curves");
    let target = dir.join("curves");
    let out = rollout(&["tire", "--out", target.to_str().expect("utf-8 path")]);
    assert!(out.status.success(), "{}", stderr(&out));
    let summary = stdout(&out);
    assert!(summary.contains("wrote 8 files"), "{summary}");

    let read = |name: &str| std::fs::read_to_string(target.join(name)).expect(name);
    let headers = [
        (
            "longitudinal.csv",
            "slip_ratio,mu_x_magic_formula_dry,mu_x_dugoff_dry,mu_x_magic_formula_wet,mu_x_dugoff_wet",
        ),
        ("nose_lateral.csv", "slip_angle_deg,mu_y_nose_cornering_dry,mu_y_dugoff_dry"),
        ("combined_mu_x.csv", "slip_ratio,mu_x_dry_alpha_0deg,mu_x_dry_alpha_2deg"),
        ("combined_mu_y.csv", "slip_angle_deg,mu_y_dry_lambda_0,mu_y_dry_lambda_0.05"),
    ];
    for (file, header) in headers {
        let text = read(file);
        assert!(
            text.starts_with(header),
            "{file}: {}",
            text.lines().next().unwrap_or("")
        );
        assert_eq!(text.lines().count(), 1 + 401, "{file}");
    }

    // The longitudinal table passes through the thesis's check point λ = 0.05: dry MF 0.393,
    // and Dugoff, with the same initial slope, lies close to it at small slip.
    let long = read("longitudinal.csv");
    let row: Vec<f64> = long
        .lines()
        .find(|l| l.split(',').next().and_then(|x| x.parse::<f64>().ok()) == Some(0.05))
        .expect("λ = 0.05 row")
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    assert!((row[1] - 0.393).abs() < THREE_DECIMALS, "{row:?}");
    assert!((row[3] - 0.274).abs() < THREE_DECIMALS, "{row:?}");

    // Combined slip: at λ = 0.2, braking force falls as the slip angle grows (columns 1..5).
    let comb = read("combined_mu_x.csv");
    let row: Vec<f64> = comb
        .lines()
        .find(|l| l.split(',').next().and_then(|x| x.parse::<f64>().ok()) == Some(0.2))
        .expect("λ = 0.2 row")
        .split(',')
        .map(|c| c.parse().expect("number"))
        .collect();
    assert!(row[1..=5].windows(2).all(|w| w[1] < w[0]), "{row:?}");

    for (svg, labels) in [
        (
            "longitudinal.svg",
            &[
                "slip ratio λ [-]",
                "μx = −Fx/Fz [-]",
                "Magic Formula",
                "Dugoff",
            ][..],
        ),
        (
            "nose_lateral.svg",
            &[
                "slip angle α [deg]",
                "μy = −Fy/Fz [-]",
                "nose cornering",
                "Dugoff",
            ][..],
        ),
        ("combined_mu_x.svg", &["slip ratio λ [-]", "α = 10°"][..]),
        ("combined_mu_y.svg", &["slip angle α [deg]", "λ = 0.2"][..]),
    ] {
        let text = read(svg);
        assert!(text.starts_with("<svg"), "{svg}");
        for label in labels {
            assert!(text.contains(label), "{svg} lacks {label}");
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
