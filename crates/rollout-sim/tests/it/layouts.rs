//! Gear layouts as data: the shipped example layouts stand on the statics of their geometry,
//! run, and the differential-brakes-only layout holds the runway centreline; bad legs are
//! refused naming the field.

use rollout_sim::{
    simulate, static_wheel_loads_n, Gust, GustParams, Scenario, ScenarioError, SimError,
    TireModelParams,
};

const FOUR_MAIN_WHEELS: &str = include_str!("../../../../examples/scenarios/four-main-wheels.ron");
const UAV: &str = include_str!("../../../../examples/scenarios/uav-differential-brakes.ron");

/// The campaigns' lateral corridor half-width, m (docs/campaigns.md).
const CORRIDOR_HALF_WIDTH_M: f64 = 1.0;

fn weight_n(s: &Scenario) -> f64 {
    s.aircraft.mass_kg * s.environment.gravity_m_s2
}

/// By hand: the nose leg at x_n ahead of the CG and k main legs at one station x_m behind it,
/// symmetric in y (Σy = 0, so no roll moment): moment balance about the main station gives
/// the nose W·(−x_m)/(x_n − x_m), and the rest is shared equally by the k main legs.
fn assert_lever_rule(s: &Scenario, mains: usize) {
    let legs = &s.aircraft.gear;
    assert_eq!(legs.len(), 1 + mains);
    let x_n = legs[0].params.attachment_body_m[0];
    let x_m = legs[1].params.attachment_body_m[0];
    let y_sum: f64 = legs[1..]
        .iter()
        .map(|l| l.params.attachment_body_m[1])
        .sum();
    assert!(y_sum.abs() < 1e-12, "main legs not symmetric: Σy = {y_sum}");
    for l in &legs[1..] {
        assert!((l.params.attachment_body_m[0] - x_m).abs() < 1e-12);
    }
    let w = weight_n(s);
    let nose = w * -x_m / (x_n - x_m);
    let main = (w - nose) / mains as f64;
    let loads = static_wheel_loads_n(s).unwrap();
    let within = |got: f64, hand: f64| (got - hand).abs() <= 0.01 * hand;
    assert!(within(loads[0], nose), "nose {} vs {nose}", loads[0]);
    for (i, &f) in loads.iter().enumerate().skip(1) {
        assert!(within(f, main), "leg {i}: {f} vs {main}");
    }
}

#[test]
fn four_main_wheels_stand_on_the_hand_computed_loads_and_run() {
    let s = Scenario::from_ron(FOUR_MAIN_WHEELS).unwrap();
    assert_lever_rule(&s, 4);
    let out = simulate(&s).unwrap();
    assert!(
        out.summary.final_speed_m_s <= s.stop.speed_m_s,
        "{:?}",
        out.summary.stop_reason
    );
}

#[test]
fn uav_stands_on_the_hand_computed_loads() {
    let s = Scenario::from_ron(UAV).unwrap();
    assert_lever_rule(&s, 2);
    let axes = &s.control.axes;
    assert!(axes.differential_brakes && !axes.steering && !axes.rudder);
    assert!(s.aircraft.gear[0].steers && s.aircraft.gear[0].brake.is_none());
}

/// Differential brakes alone keep the UAV inside the corridor, in calm air and in the bump.
#[test]
fn uav_holds_the_centreline_with_differential_brakes_alone() {
    let base = Scenario::from_ron(UAV).unwrap();
    for gust in [Gust::None, Gust::Bump(GustParams::default())] {
        let mut s = base.clone();
        s.gust = gust.clone();
        let out = simulate(&s).unwrap();
        assert!(
            out.summary.max_lateral_m < CORRIDOR_HALF_WIDTH_M,
            "{gust:?}: max |y| = {} m",
            out.summary.max_lateral_m
        );
        assert!(out.summary.final_speed_m_s <= s.stop.speed_m_s);
    }
}

#[test]
fn a_bad_tire_coefficient_or_brake_name_is_refused_with_its_path() {
    let mut s = Scenario::default_scenario();
    if let TireModelParams::MagicFormula(mf) = &mut s.aircraft.gear[1].tire_model {
        mf.dry.longitudinal.b = -1.0;
    }
    let r = s.validate();
    assert!(
        matches!(&r, Err(ScenarioError::OutOfRange { path, .. })
            if path == "aircraft.gear[1].tire_model.dry.longitudinal.b"),
        "{r:?}"
    );
    let mut s = Scenario::default_scenario();
    s.aircraft.gear[2].brake = Some("middle".to_owned());
    let r = simulate(&s);
    assert!(
        matches!(&r, Err(SimError::Scenario(ScenarioError::Invalid { path, .. }))
            if path == "aircraft.gear[2].brake"),
        "{r:?}"
    );
}
