//! End-to-end tests of `rollout campaign wear` (C5) and of the per-tire heat and wear values
//! of `rollout run --json`.

use crate::common::{rollout, stderr, stdout, temp_dir};

#[test]
fn wear_campaign_writes_the_table_and_the_figures() {
    let dir = temp_dir("campaign-wear");
    let out = rollout(&["campaign", "wear", "--out", dir.to_str().unwrap()]);
    assert!(out.status.success(), "{}", stderr(&out));
    crate::common::assert_progress_done(&stderr(&out), "wear");
    assert_eq!(crate::common::check_csv_files(&dir), 1);
    // The campaign with the longest histories: its figures stay under the size bound.
    assert_eq!(crate::common::check_svg_files(&dir), 9);
    assert!(stdout(&out).contains("C5"), "{}", stdout(&out));
    let wear = dir.join("wear");
    let csv = std::fs::read_to_string(wear.join("wear.csv")).expect("wear.csv");
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(
        header[..7],
        [
            "runway",
            "gust",
            "scenario",
            "tire",
            "worn_volume_cm3",
            "peak_temperature_c",
            "flat_spot_depth_mm"
        ]
    );
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    // 2 runways × 4 scenarios × 3 tires, in scenario order.
    assert_eq!(rows.len(), 24);
    assert_eq!(rows[0][..4], ["dry", "calm", "symmetric-braking", "nose"]);
    assert_eq!(
        rows[23][..4],
        ["wet", "constant", "constant-gust-failure", "right"]
    );
    // Plausibility (docs/model.md §10): a dry calm landing wears 1–10 cm³ per main tire
    // with a touchdown peak of 80–300 °C.
    for row in &rows[1..3] {
        let worn: f64 = row[4].parse().unwrap();
        let peak: f64 = row[5].parse().unwrap();
        assert!((1.0..=10.0).contains(&worn), "{row:?}");
        assert!((80.0..=300.0).contains(&peak), "{row:?}");
    }
    for name in ["wear.md", "wear_volume_bars.svg"] {
        assert!(wear.join(name).is_file(), "{name} missing");
    }
    for runway in ["dry", "wet"] {
        for stem in ["temperature", "heat_flux", "worn_volume", "rate"] {
            let f = wear.join(format!("wear_{stem}_{runway}.svg"));
            let svg = std::fs::read_to_string(&f).unwrap_or_default();
            assert!(svg.contains("<svg"), "{} missing or empty", f.display());
        }
    }
}

#[test]
fn run_json_has_the_per_tire_heat_and_wear() {
    let dir = temp_dir("run-tires");
    let ron = dir.join("short.ron");
    std::fs::write(&ron, "(stop: (time_cap_s: 1.0))").unwrap();
    let out = rollout(&[
        "run",
        ron.to_str().unwrap(),
        "--json",
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", stderr(&out));
    let v: serde_json::Value = serde_json::from_str(stdout(&out).trim()).unwrap();
    for tire in ["nose", "left", "right"] {
        let t = &v["tires"][tire];
        for key in [
            "peak_surface_temp_c",
            "worn_volume_cm3",
            "flat_spot_depth_m",
            "friction_work_j",
            "heat_into_tire_j",
        ] {
            assert!(t[key].as_f64().is_some(), "{tire}.{key} missing in {v}");
        }
    }
    // The first second holds the main-wheel spin-up: ½·J·(V/Re)² = ½·1.2·(50/0.25)² = 24 kJ
    // of slip dissipation per main tire (docs/model.md §10), within 3 %.
    let w = v["tires"]["left"]["friction_work_j"].as_f64().unwrap();
    assert!((w / 24_000.0 - 1.0).abs() < 0.03, "{w} J");
    let csv = std::fs::read_to_string(dir.join("o").join("time_history.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    // One volume unit: the summary's worn volume is the history's last one, both in cm³.
    let last: Vec<&str> = csv.lines().last().unwrap().split(',').collect();
    let column = header.split(',').position(|c| c == "worn_volume_left_cm3");
    let history_cm3: f64 = last[column.expect("worn_volume_left_cm3")].parse().unwrap();
    let summary_cm3 = v["tires"]["left"]["worn_volume_cm3"].as_f64().unwrap();
    assert_eq!(
        summary_cm3.to_bits(),
        history_cm3.to_bits(),
        "{summary_cm3} vs {history_cm3}"
    );
    for col in [
        "tread_temp_left_c",
        "heat_flux_right_w_m2",
        "worn_volume_nose_cm3",
        "wear_rate_left_cm3_s",
    ] {
        assert!(header.split(',').any(|c| c == col), "{col} missing");
    }
    assert_eq!(crate::common::check_csv_files(&dir.join("o")), 1);
    for f in [
        "tread_temperatures.svg",
        "heat_flux.svg",
        "worn_volume.svg",
        "wear_rate.svg",
    ] {
        assert!(dir.join("o").join(f).is_file(), "{f} missing");
    }
}
