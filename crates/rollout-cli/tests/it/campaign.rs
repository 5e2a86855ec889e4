//! End-to-end tests of `rollout campaign` (directional campaigns C1–C4).

use crate::common::{rollout, stderr, temp_dir};

/// Parses a CSV written by the campaign into (header, rows).
fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<String>>) {
    let text = std::fs::read_to_string(path).expect("campaign CSV exists");
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("header")
        .split(',')
        .map(str::to_owned)
        .collect();
    let rows = lines
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect();
    (header, rows)
}

/// Checks that every `<!-- BEGIN generated: <file> -->` block of docs/validation.md whose file
/// is in `files` equals that file as the campaign just wrote it under `out`; with
/// `ROLLOUT_BLESS=1` the blocks are rewritten instead. The tables are rounded when written,
/// so equality is the tolerance; a mismatch prints both sides.
fn check_docs_blocks(out: &std::path::Path, files: &[&str]) {
    const END: &str = "<!-- END generated -->";
    let path = crate::common::repo_root().join("docs/validation.md");
    let mut doc = std::fs::read_to_string(&path).expect("docs/validation.md exists");
    let bless = std::env::var("ROLLOUT_BLESS").is_ok_and(|v| v == "1");
    let mut failures = Vec::new();
    for file in files {
        let begin = format!("<!-- BEGIN generated: {file} -->\n");
        let start = doc
            .find(&begin)
            .unwrap_or_else(|| panic!("docs/validation.md has a block for {file}"))
            + begin.len();
        let end = start + doc[start..].find(END).expect("block ends");
        let fresh = std::fs::read_to_string(out.join(file)).expect("generated file");
        if doc[start..end] != fresh {
            if bless {
                doc.replace_range(start..end, &fresh);
            } else {
                failures.push(format!(
                    "--- docs/validation.md ({file})\n{}\n--- fresh run\n{fresh}",
                    &doc[start..end]
                ));
            }
        }
    }
    if bless {
        std::fs::write(&path, doc).expect("docs/validation.md written");
    }
    assert!(
        failures.is_empty(),
        "docs/validation.md differs from a fresh run (set ROLLOUT_BLESS=1 to regenerate):\n{}",
        failures.join("\n")
    );
}

fn column(header: &[String], name: &str) -> usize {
    header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("column {name} in {header:?}"))
}

#[test]
fn commands_campaign_writes_table_3_1_for_every_condition() {
    let dir = temp_dir("campaign-commands");
    let out = rollout(&["campaign", "commands", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    // Progress goes to a non-terminal stderr as plain lines.
    crate::common::assert_progress_done(&stderr(&out), "commands");
    // commands.csv and sensitivity.csv are data files.
    assert_eq!(crate::common::check_csv_files(&dir), 2);
    let c = dir.join("commands");
    for f in [
        "commands.csv",
        "commands.md",
        "calibration.md",
        "commands_trajectories.svg",
        "commands_yaw_moment_vs_speed.svg",
    ] {
        assert!(c.join(f).is_file(), "{f} written");
    }
    check_docs_blocks(
        &dir,
        &[
            "commands/calibration_parameters.md",
            "commands/calibration.md",
            "commands/commands.md",
            "commands/sensitivity.md",
        ],
    );
    let (header, rows) = read_csv(&c.join("commands.csv"));
    assert_eq!(
        header[..8].join(","),
        "runway,gust,config,max_yaw_deg,max_lateral_m,path_m,time_s,locked_wheel_time_s"
    );
    // 2 runways × 2 gusts × 5 configurations (docs/campaigns.md C2).
    assert_eq!(rows.len(), 20);
    let (config, time, path) = (
        column(&header, "config"),
        column(&header, "time_s"),
        column(&header, "path_m"),
    );
    for r in &rows {
        let t: f64 = r[time].parse().unwrap();
        let x: f64 = r[path].parse().unwrap();
        // Rudder-only runs are capped at 20 s [T]; every run rolls at ≈ 50 m/s for the 2.5 s
        // before brakes-on, so it covers at least 50 · 2.5 = 125 m, and no more than
        // 50 m/s × its time.
        if r[config] == "R" {
            assert!(t <= 20.0 + 1e-9, "R capped: {r:?}");
        }
        assert!(x > 125.0 && x < 50.0 * t + 1.0, "{r:?}");
    }
}

#[test]
fn latency_campaigns_report_every_latency_and_the_admissible_latency() {
    let dir = temp_dir("campaign-latency");
    for which in ["latency", "latency-requirement"] {
        let out = rollout(&["campaign", which, "--out", dir.to_str().unwrap()]);
        assert!(out.status.success(), "{which}: {}", stderr(&out));
    }
    // latency.csv, latency_requirement.csv and its evaluations are data files.
    assert_eq!(crate::common::check_csv_files(&dir), 3);
    check_docs_blocks(
        &dir,
        &[
            "latency/latency.md",
            "latency-requirement/latency_requirement.md",
        ],
    );
    let l = dir.join("latency");
    for f in [
        "latency.csv",
        "latency_steering_angle.svg",
        "latency_yaw_moment.svg",
        "latency_trajectories.svg",
        "latency_moment_and_locked_time.svg",
    ] {
        assert!(l.join(f).is_file(), "{f} written");
    }
    let (header, rows) = read_csv(&l.join("latency.csv"));
    assert_eq!(header[..4].join(","), "runway,gust,config,latency_ms");
    // Dry and wet × (no failure + 0/150/250/500/1000 ms) [T].
    assert_eq!(rows.len(), 12);
    let ms = column(&header, "latency_ms");
    // No failure: an empty latency cell (a number column holds no word).
    let latencies: Vec<Option<f64>> = rows[..6].iter().map(|r| r[ms].parse().ok()).collect();
    assert_eq!(latencies[0], None);
    assert_eq!(rows[0][ms], "");
    assert_eq!(
        latencies[1..],
        [
            Some(0.0),
            Some(150.0),
            Some(250.0),
            Some(500.0),
            Some(1000.0)
        ]
    );
    // Without a failure the stand-by never acts, so no differential-brake moment is reported.
    let db = column(&header, "peak_differential_brake_moment_nm");
    for r in rows.iter().filter(|r| r[ms].is_empty()) {
        assert_eq!(r[db].parse::<f64>(), Ok(0.0), "{r:?}");
    }

    let text = std::fs::read_to_string(dir.join("latency-requirement/latency_requirement.md"))
        .expect("C4 table");
    assert!(
        text.starts_with("Criterion: "),
        "the criterion is stated: {text}"
    );
    let (header, rows) = read_csv(&dir.join("latency-requirement/latency_requirement.csv"));
    assert_eq!(rows.len(), 2);
    let (ok, bad) = (
        column(&header, "admissible_latency_ms"),
        column(&header, "first_inadmissible_latency_ms"),
    );
    for r in &rows {
        // Bisection to 10 ms (docs/campaigns.md C4): the bracket is at most 10 ms wide.
        if let (Ok(a), Ok(b)) = (r[ok].parse::<f64>(), r[bad].parse::<f64>()) {
            assert!(b > a && b - a <= 10.0 + 1e-9, "{r:?}");
        }
    }
}

#[test]
fn authority_campaign_csv_is_identical_with_one_and_two_threads() {
    let dir = temp_dir("campaign-threads");
    let mut csv = Vec::new();
    for n in ["1", "2"] {
        let d = dir.join(n);
        let out = rollout(&[
            "campaign",
            "authority",
            "--threads",
            n,
            "--out",
            d.to_str().unwrap(),
        ]);
        assert!(out.status.success(), "{}", stderr(&out));
        assert!(d
            .join("authority/authority_yaw_moment_vs_speed.svg")
            .is_file());
        csv.push(std::fs::read(d.join("authority/authority.csv")).expect("C1 CSV"));
    }
    assert_eq!(csv[0], csv[1], "bitwise identical CSV for 1 and 2 threads");
    let text = String::from_utf8(csv[0].clone()).unwrap();
    // One row per condition (docs/campaigns.md C1), all three axes active.
    assert_eq!(text.lines().count(), 1 + 4);
    assert!(text.lines().skip(1).all(|l| l.contains(",S+DB+R,")));
}

#[test]
fn commands_campaign_runs_with_the_physical_model_set() {
    // docs/campaigns.md C2: the same campaign with the combined-slip model set; its tables are
    // in docs/validation.md beside the thesis set's.
    let root = temp_dir("campaign-commands-physical");
    let dir = root.join("physical");
    let out = rollout(&[
        "campaign",
        "commands",
        "--model-set",
        "physical",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    check_docs_blocks(
        &root,
        &[
            "physical/commands/calibration.md",
            "physical/commands/commands.md",
        ],
    );
    let (header, rows) = read_csv(&dir.join("commands").join("commands.csv"));
    assert_eq!(rows.len(), 20);
    let outcome = column(&header, "outcome");
    assert!(rows.iter().all(|r| !r[outcome].is_empty()), "{rows:?}");
}

#[test]
fn model_set_and_calibrate_flags_are_checked() {
    let dir = temp_dir("campaign-flags");
    let d = dir.to_str().unwrap();
    // Calibrate needs the set it calibrates.
    let out = rollout(&["campaign", "calibrate", "--out", d]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--model-set"), "{}", stderr(&out));
    // An unknown set is named with the allowed ones.
    let out = rollout(&["campaign", "commands", "--model-set", "dynamic", "--out", d]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("dynamic") && stderr(&out).contains("physical"));
    // Campaigns that do not take a model set say so.
    let out = rollout(&["campaign", "wear", "--model-set", "physical", "--out", d]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("--model-set goes with"),
        "{}",
        stderr(&out)
    );
    // Zero starts is refused with the allowed range, before any run.
    let out = rollout(&[
        "campaign",
        "calibrate",
        "--model-set",
        "thesis",
        "--starts",
        "0",
        "--out",
        d,
    ]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("--starts 0"), "{}", stderr(&out));
    assert!(!dir.join("calibrate").exists());
}
