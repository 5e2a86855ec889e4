//! End-to-end tests of `rollout scenario`.

use crate::common::{rollout, stderr, stdout, temp_dir};

#[test]
fn default_prints_a_scenario_that_checks_valid() {
    let dir = temp_dir("scenario-default");
    let out = rollout(&["scenario", "default"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.contains("gust: Constant") && text.contains("JamInPlace"),
        "{text}"
    );
    let file = dir.join("s.ron");
    std::fs::write(&file, text).unwrap();
    let check = rollout(&["scenario", "check", file.to_str().unwrap()]);
    assert!(check.status.success(), "{}", stderr(&check));
}

#[test]
fn check_rejects_bad_files_with_the_field_named() {
    let dir = temp_dir("scenario-check");
    let cases = [
        ("(initial: (speed_m_s: -5.0))", "initial.speed_m_s"),
        (
            "(aircraft: (gear: [(name: \"nose\", tire_model: r#brush)]))",
            "brush",
        ),
        ("(runway: Dry,", "line 1"),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let file = dir.join(format!("bad{i}.ron"));
        std::fs::write(&file, text).unwrap();
        let out = rollout(&["scenario", "check", file.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "{text}");
        assert!(stderr(&out).contains(needle), "{text}: {}", stderr(&out));
    }
}
