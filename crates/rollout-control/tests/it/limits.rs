//! Every controller, actuator, failure and stand-by parameter's physical range: any value
//! inside is accepted (or refused only by a derived check), any value outside — extremes, NaN
//! and infinities included — is refused naming the field, with a readable message.

use proptest::prelude::*;
use rollout_control::limits::{self, Limit};
use rollout_control::{
    ControlError, ControllerParams, DirectionalController, FailureSchedule, GainSchedule,
    LoopDesign, Reconfiguration, ScheduleBreakpoint, SteeringFailureMode,
};

/// Everything one configuration check sees.
#[derive(Clone)]
struct Config {
    params: ControllerParams,
    failure: FailureSchedule,
    standby: Reconfiguration,
}

impl Config {
    fn reference() -> Self {
        Self {
            params: ControllerParams::reference(),
            failure: FailureSchedule::reference_jam(),
            standby: Reconfiguration::reference_monitor(),
        }
    }
    fn validate(&self) -> Result<(), ControlError> {
        DirectionalController::validate_configuration(
            &self.params,
            Some(&self.failure),
            Some(&self.standby),
        )
    }
}

type Set = fn(&mut Config, f64);

fn fields() -> Vec<(Limit, Set)> {
    use limits::*;
    vec![
        (SAMPLE_TIME_S, |c, v| c.params.sample_time_s = v),
        (HEADING_KP_NM_PER_RAD, |c, v| {
            c.params.heading.kp_nm_per_rad = v
        }),
        (HEADING_KD_NM_S_PER_RAD, |c, v| {
            c.params.heading.kd_nm_s_per_rad = v
        }),
        (HEADING_YAW_MOMENT_LIMIT_NM, |c, v| {
            c.params.heading.yaw_moment_limit_nm = v
        }),
        (PATH_KY_RAD_PER_M, |c, v| c.params.path.ky_rad_per_m = v),
        (PATH_KV_RAD_S_PER_M, |c, v| c.params.path.kv_rad_s_per_m = v),
        (PATH_HEADING_COMMAND_LIMIT_RAD, |c, v| {
            c.params.path.heading_command_limit_rad = v
        }),
        (ALLOCATION_AIR_DENSITY_KG_M3, |c, v| {
            c.params.allocation.air_density_kg_m3 = v
        }),
        (ALLOCATION_WING_AREA_M2, |c, v| {
            c.params.allocation.wing_area_m2 = v
        }),
        (ALLOCATION_SPAN_M, |c, v| c.params.allocation.span_m = v),
        (ALLOCATION_CN_DELTA_R_PER_RAD, |c, v| {
            c.params.allocation.cn_delta_r_per_rad = v
        }),
        (ALLOCATION_MIN_DYNAMIC_PRESSURE_PA, |c, v| {
            c.params.allocation.min_dynamic_pressure_pa = v
        }),
        (ALLOCATION_NOSE_CORNERING_PER_RAD, |c, v| {
            c.params.allocation.nose_cornering_per_rad = v
        }),
        (ALLOCATION_NOSE_LOAD_N, |c, v| {
            c.params.allocation.nose_load_n = v
        }),
        (ALLOCATION_NOSE_ARM_M, |c, v| {
            c.params.allocation.nose_arm_m = v
        }),
        (ALLOCATION_SLIP_FORCE_SLOPE, |c, v| {
            c.params.allocation.slip_force_slope = v
        }),
        (ALLOCATION_MAIN_LOAD_N, |c, v| {
            c.params.allocation.main_load_n = v
        }),
        (ALLOCATION_HALF_TRACK_M, |c, v| {
            c.params.allocation.half_track_m = v
        }),
        (ALLOCATION_MAX_DIFFERENTIAL_SLIP, |c, v| {
            c.params.allocation.max_differential_slip = v
        }),
        (STEERING_NATURAL_FREQUENCY_RAD_S, |c, v| {
            c.params.steering_actuator.natural_frequency_rad_s = v
        }),
        (STEERING_DAMPING_RATIO, |c, v| {
            c.params.steering_actuator.damping_ratio = v
        }),
        (STEERING_RATE_LIMIT_RAD_S, |c, v| {
            c.params.steering_actuator.rate_limit_rad_s = v
        }),
        (STEERING_CASTER_TIME_CONSTANT_S, |c, v| {
            c.params.steering_actuator.caster_time_constant_s = v
        }),
        (RUDDER_TIME_CONSTANT_S, |c, v| {
            c.params.rudder_actuator.time_constant_s = v
        }),
        (FAILURE_TIME_S, |c, v| c.failure.time_s = v),
        (FAILURE_RUNAWAY_RATE_RAD_S, |c, v| {
            c.failure.mode = SteeringFailureMode::Runaway { rate_rad_s: v }
        }),
        (STANDBY_LATENCY_S, |c, v| {
            c.standby = Reconfiguration::fixed_latency(v)
        }),
        (STANDBY_THRESHOLD_RAD, |c, v| {
            c.standby = Reconfiguration::Monitor {
                threshold_rad: v,
                confirm_s: 0.05,
                switch_delay_s: 0.1,
            }
        }),
        (STANDBY_CONFIRM_S, |c, v| {
            c.standby = Reconfiguration::Monitor {
                threshold_rad: 0.02,
                confirm_s: v,
                switch_delay_s: 0.1,
            }
        }),
        (STANDBY_SWITCH_DELAY_S, |c, v| {
            c.standby = Reconfiguration::Monitor {
                threshold_rad: 0.02,
                confirm_s: 0.05,
                switch_delay_s: v,
            }
        }),
        // Gain-schedule breakpoints are reported per element.
        (
            Limit {
                field: "schedule.breakpoints[0].ground_speed_m_s",
                ..SCHEDULE_GROUND_SPEED_M_S
            },
            |c, v| c.params.schedule = one_breakpoint(v, 1.0, 1.0),
        ),
        (
            Limit {
                field: "schedule.breakpoints[0].heading_multiplier",
                ..SCHEDULE_HEADING_MULTIPLIER
            },
            |c, v| c.params.schedule = one_breakpoint(30.0, v, 1.0),
        ),
        (
            Limit {
                field: "schedule.breakpoints[0].path_multiplier",
                ..SCHEDULE_PATH_MULTIPLIER
            },
            |c, v| c.params.schedule = one_breakpoint(30.0, 1.0, v),
        ),
    ]
}

/// A one-breakpoint gain schedule, not validated.
fn one_breakpoint(v: f64, heading: f64, path: f64) -> GainSchedule {
    GainSchedule {
        breakpoints: vec![ScheduleBreakpoint::new(v, heading, path)],
    }
}

/// A value inside `[min, max]` at fraction `t` (log-spaced over wide positive ranges).
fn inside(l: &Limit, t: f64) -> f64 {
    if l.min > 0.0 && l.max / l.min > 100.0 {
        (l.min.ln() + t * (l.max / l.min).ln())
            .exp()
            .clamp(l.min, l.max)
    } else {
        l.min + t * (l.max - l.min)
    }
}

/// A value outside `[min, max]`: `pick` chooses among below, above and the extremes.
fn outside(l: &Limit, pick: usize, t: f64) -> f64 {
    match pick % 8 {
        0 => l.min - (1.0 + l.min.abs()) * (t + 1e-3),
        1 => l.max + (1.0 + l.max.abs()) * (t + 1e-3),
        2 => f64::NAN,
        3 => f64::INFINITY,
        4 => f64::NEG_INFINITY,
        5 => 1e300,
        6 => -1e300,
        _ if l.min > 0.0 => 1e-300,
        _ if l.min == 0.0 => -1e-300,
        _ => l.min * (1.0 + 1e-9) - 1e-9,
    }
}

/// Messages print numbers readably: no 30-digit decimals.
fn assert_readable(msg: &str) {
    let longest = msg
        .split(|c: char| !(c.is_ascii_digit() || c == '.'))
        .map(number_width)
        .max()
        .unwrap_or(0);
    assert!(longest <= 20, "unreadable number in: {msg}");
}

/// Characters of a number as printed, not counting the leading "0.", "0.0", "0.00" or "0.000"
/// of a value in [1e-4, 1) (the readable form switches to scientific only below 1e-4).
fn number_width(s: &str) -> usize {
    let lead = ["0.000", "0.00", "0.0", "0."]
        .iter()
        .find(|p| s.starts_with(**p))
        .map_or(0, |p| p.len());
    s.len() - lead
}

fn named(err: &ControlError) -> Option<&'static str> {
    match err {
        ControlError::OutOfRange { name, .. }
        | ControlError::NotPositive { name, .. }
        | ControlError::NotFinite { name, .. } => Some(name),
        _ => None,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn values_in_range_are_accepted(t in 0.0..=1.0f64, i in 0usize..40) {
        let fields = fields();
        let (limit, set) = fields[i % fields.len()];
        let mut c = Config::reference();
        let v = inside(&limit, t);
        set(&mut c, v);
        prop_assert_eq!(c.validate(), Ok(()), "{} = {}", limit.field, v);
    }

    #[test]
    fn values_out_of_range_are_refused_naming_the_field(
        t in 0.0..=1.0f64, pick in 0usize..8, i in 0usize..40,
    ) {
        let fields = fields();
        let (limit, set) = fields[i % fields.len()];
        let mut c = Config::reference();
        let v = outside(&limit, pick, t);
        set(&mut c, v);
        let err = c.validate().unwrap_err();
        prop_assert_eq!(named(&err), Some(limit.field), "{} = {}: {}", limit.field, v, err);
        assert_readable(&err.to_string());
    }

    #[test]
    fn a_jam_angle_must_lie_within_the_steering_travel(angle in -3.0..3.0f64) {
        let mut c = Config::reference();
        c.failure.mode = SteeringFailureMode::JamAt { angle_rad: angle };
        let travel = &c.params.steering_actuator;
        let inside = angle >= travel.min_angle_rad && angle <= travel.max_angle_rad;
        match c.validate() {
            Ok(()) => prop_assert!(inside),
            Err(e) => {
                prop_assert!(!inside);
                prop_assert_eq!(named(&e), Some("failure.mode.angle_rad"));
            }
        }
    }
}

#[test]
fn design_values_out_of_range_name_the_design_field() {
    let mut d = LoopDesign::reference();
    d.yaw_inertia_kg_m2 = 1e-300;
    let err = d.gains().unwrap_err();
    assert!(matches!(
        err,
        ControlError::OutOfRange {
            name: "design.yaw_inertia_kg_m2",
            ..
        }
    ));
    assert_eq!(
        err.to_string(),
        "design.yaw_inertia_kg_m2 = 1e-300 is outside the allowed range [1, 1e9]"
    );
}
