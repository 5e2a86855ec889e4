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
    let (header, rows) = read_csv(&c.join("commands.csv"));
    assert_eq!(
        header[..8].join(","),
        "runway,gust,config,max_yaw_deg,max_lateral_m,path_m,time_s,locked_wheel_time_s"
    );
    // 2 runways × 2 gusts × 5 configurations (CAMPAIGNS.md C2).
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
