//! Campaign C5 as library code: its eight cases, their scenarios, and the
//! table built from the runs.

use rollout_control::{Reconfiguration, SteeringFailureMode};
use rollout_sim::campaign::directional::RunwayCase;
use rollout_sim::campaign::wear::{
    cases, rows, run_case, scenario, WearCase, WearRow, WearScenario, FAILURE_LATENCY_S,
    FINE_WINDOW_S, WEAR_RUNS,
};
use rollout_sim::{Failure, Gust, Scenario, CM3_PER_M3};

#[test]
fn eight_cases_dry_then_wet_in_scenario_order() {
    let c = cases();
    assert_eq!(c.len(), WEAR_RUNS);
    assert!(c[..4].iter().all(|k| k.runway == RunwayCase::Dry));
    assert!(c[4..].iter().all(|k| k.runway == RunwayCase::Wet));
    for half in [&c[..4], &c[4..]] {
        let s: Vec<WearScenario> = half.iter().map(|k| k.scenario).collect();
        assert_eq!(s, WearScenario::ALL);
    }
}

#[test]
fn scenarios_change_only_runway_gust_and_failure() {
    let base = Scenario::default_scenario();
    for case in cases() {
        let s = scenario(&base, case);
        s.validate().unwrap();
        assert_eq!(s.runway, case.runway.runway());
        assert!(s.tread.enabled);
        assert_eq!(s.control.axes, base.control.axes);
        assert_eq!(s.aircraft.gear, base.aircraft.gear);
        match case.scenario {
            WearScenario::SymmetricBraking => assert_eq!(s.gust, Gust::None),
            WearScenario::BumpGust => assert!(matches!(s.gust, Gust::Bump(_))),
            _ => assert_eq!(s.gust, base.gust), // the base gust is the constant one
        }
        match (&s.control.failure, case.scenario.has_failure()) {
            (Failure::None, false) => {}
            (Failure::Steering { schedule, standby }, true) => {
                assert!(matches!(schedule.mode, SteeringFailureMode::JamInPlace));
                assert!(matches!(
                    standby,
                    Some(Reconfiguration::FixedLatency { latency_s })
                        if (latency_s - FAILURE_LATENCY_S).abs() < 1e-12
                ));
            }
            other => panic!("{case:?}: {other:?}"),
        }
    }
}

#[test]
fn a_run_resolves_the_spin_up_and_its_rows_match_the_summary() {
    // Symmetric braking on the dry runway, cut at 1.5 s: the first second is recorded at
    // every step (h = 1e-4 s), the rest at 100 Hz.
    let mut base = Scenario::default_scenario();
    base.stop.time_cap_s = 1.5;
    let case = WearCase {
        runway: RunwayCase::Dry,
        scenario: WearScenario::SymmetricBraking,
    };
    let run = run_case(&base, case).unwrap();
    let h = &run.history;
    let fine = h
        .iter()
        .filter(|s| s.time_s <= FINE_WINDOW_S + 1e-9)
        .count();
    assert!(
        (fine as i64 - 10_001).abs() <= 1,
        "{fine} samples in the first second"
    );
    let coarse = h.len() - fine;
    assert!((49..=51).contains(&coarse), "{coarse} samples after it");
    // The peak of the recorded surface temperature is the summary's peak (sampled at every
    // step, so equal to the step's value).
    let peak = h
        .iter()
        .map(|s| s.legs[1].tread_temp_c)
        .fold(f64::MIN, f64::max);
    assert!((peak - run.tires["left"].peak_surface_temp_c).abs() < 1e-9);
    // Three rows, nose/left/right, with the summary's values in the table's units.
    let r: Vec<WearRow> = rows(std::slice::from_ref(&run));
    assert_eq!(r.len(), 3);
    assert_eq!(
        r.iter().map(|r| r.tire.as_str()).collect::<Vec<_>>(),
        ["nose", "left", "right"]
    );
    assert_eq!(r[1].labels(), ["dry", "calm", "symmetric-braking", "left"]);
    assert!((r[2].worn_volume_cm3 - run.tires["right"].worn_volume_m3 * CM3_PER_M3).abs() < 1e-12);
    assert!((r[2].flat_spot_depth_mm - run.tires["right"].flat_spot_depth_m * 1e3).abs() < 1e-12);
    assert_eq!(WearRow::COLUMNS.len(), 4 + r[0].values().len());
    assert_eq!(
        WearRow::COLUMNS[..7],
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
}
