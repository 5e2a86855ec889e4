//! Bad input gives typed errors with the parameter's name and value (never a panic).

use rollout_control::{
    AllocationStrategy, Axis, ControlError, ControllerParams, DirectionalController, EnabledAxes,
    FailureSchedule, LoopDesign, Reconfiguration, RudderActuatorParams, SteeringActuatorParams,
    SteeringFailureMode,
};

fn build(p: ControllerParams) -> Result<DirectionalController, ControlError> {
    DirectionalController::new(p, EnabledAxes::all(), None, None)
}

#[test]
fn non_positive_sample_time_is_rejected() {
    for dt in [0.0, -1e-3] {
        let mut p = ControllerParams::reference();
        p.sample_time_s = dt;
        assert!(
            matches!(build(p), Err(ControlError::NotPositive { name: "sample_time_s", value }) if value.to_bits() == dt.to_bits())
        );
    }
    let mut p = ControllerParams::reference();
    p.sample_time_s = f64::NAN;
    assert!(matches!(
        build(p),
        Err(ControlError::NotFinite {
            name: "sample_time_s",
            ..
        })
    ));
}

#[test]
fn negative_latency_is_rejected() {
    let r = DirectionalController::new(
        ControllerParams::reference(),
        EnabledAxes::steering_only(),
        Some(FailureSchedule::reference_jam()),
        Some(Reconfiguration::fixed_latency(-0.1)),
    );
    let err = r.unwrap_err();
    assert!(
        matches!(err, ControlError::OutOfRange { name: "standby.latency_s", min, .. } if min.to_bits() == 0f64.to_bits())
    );
    let text = err.to_string();
    assert!(
        text.contains("standby.latency_s") && text.contains("-0.1"),
        "{text}"
    );
    let bad_monitor = Reconfiguration::Monitor {
        threshold_rad: 0.0,
        confirm_s: 0.05,
        switch_delay_s: 0.1,
    };
    assert!(matches!(
        bad_monitor.validate(),
        Err(ControlError::NotPositive {
            name: "standby.threshold_rad",
            ..
        })
    ));
    let bad_monitor = Reconfiguration::Monitor {
        threshold_rad: 0.01,
        confirm_s: 0.05,
        switch_delay_s: -1.0,
    };
    assert!(matches!(
        bad_monitor.validate(),
        Err(ControlError::OutOfRange {
            name: "standby.switch_delay_s",
            ..
        })
    ));
}

#[test]
fn unordered_limits_are_rejected() {
    let mut p = ControllerParams::reference();
    p.steering_actuator.min_angle_rad = 0.2;
    p.steering_actuator.max_angle_rad = 0.1;
    assert!(
        matches!(build(p), Err(ControlError::Unordered { lower, upper, .. }) if lower.to_bits() == 0.2f64.to_bits() && upper.to_bits() == 0.1f64.to_bits())
    );
    let mut r = RudderActuatorParams::reference();
    r.min_angle_rad = r.max_angle_rad;
    assert!(matches!(
        r.validate(),
        Err(ControlError::Unordered {
            name: "rudder_actuator.min_angle_rad/max_angle_rad",
            ..
        })
    ));
    let mut s = SteeringActuatorParams::reference();
    s.caster_min_angle_rad = 1.0;
    assert!(matches!(s.validate(), Err(ControlError::Unordered { .. })));
    // ordered but not containing the neutral position
    let mut s = SteeringActuatorParams::reference();
    s.min_angle_rad = 0.05;
    assert!(matches!(
        s.validate(),
        Err(ControlError::OutOfRange {
            name: "steering_actuator.min_angle_rad",
            ..
        })
    ));
}

#[test]
fn non_finite_gains_are_rejected() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        let mut p = ControllerParams::reference();
        p.heading.kp_nm_per_rad = bad;
        assert!(matches!(
            build(p),
            Err(ControlError::NotFinite {
                name: "heading.kp_nm_per_rad",
                ..
            })
        ));
        let mut p = ControllerParams::reference();
        p.heading.kd_nm_s_per_rad = bad;
        assert!(matches!(
            build(p),
            Err(ControlError::NotFinite {
                name: "heading.kd_nm_s_per_rad",
                ..
            })
        ));
        let mut p = ControllerParams::reference();
        p.path.ky_rad_per_m = bad;
        assert!(matches!(
            build(p),
            Err(ControlError::NotFinite {
                name: "path.ky_rad_per_m",
                ..
            })
        ));
        let mut p = ControllerParams::reference();
        p.path.kv_rad_s_per_m = bad;
        assert!(matches!(
            build(p),
            Err(ControlError::NotFinite {
                name: "path.kv_rad_s_per_m",
                ..
            })
        ));
    }
    let mut p = ControllerParams::reference();
    p.heading.kp_nm_per_rad = -1.0;
    assert!(matches!(
        build(p),
        Err(ControlError::OutOfRange {
            name: "heading.kp_nm_per_rad",
            ..
        })
    ));
}

#[test]
fn other_parameters_are_validated() {
    let mut p = ControllerParams::reference();
    p.allocation.cn_delta_r_per_rad = 0.0698; // wrong sign convention
    assert!(matches!(
        build(p),
        Err(ControlError::OutOfRange {
            name: "allocation.cn_delta_r_per_rad",
            ..
        })
    ));
    let mut p = ControllerParams::reference();
    p.allocation.max_differential_slip = 1.5;
    assert!(matches!(
        build(p),
        Err(ControlError::OutOfRange {
            name: "allocation.max_differential_slip",
            ..
        })
    ));
    let mut p = ControllerParams::reference();
    p.allocation.strategy = AllocationStrategy::Priority {
        order: [Axis::Rudder, Axis::Rudder, Axis::Steering],
    };
    assert!(matches!(
        build(p),
        Err(ControlError::DuplicateAxis { axis: Axis::Rudder })
    ));
    let mut p = ControllerParams::reference();
    p.path.heading_command_limit_rad = 4.0;
    assert!(matches!(
        build(p),
        Err(ControlError::OutOfRange {
            name: "path.heading_command_limit_rad",
            ..
        })
    ));
    // a jam angle outside the steering travel
    let r = DirectionalController::new(
        ControllerParams::reference(),
        EnabledAxes::steering_only(),
        Some(FailureSchedule {
            time_s: 5.0,
            mode: SteeringFailureMode::JamAt { angle_rad: 0.5 },
        }),
        None,
    );
    assert!(matches!(
        r,
        Err(ControlError::OutOfRange {
            name: "failure.mode.angle_rad",
            ..
        })
    ));
    let r = FailureSchedule {
        time_s: f64::NAN,
        mode: SteeringFailureMode::JamInPlace,
    }
    .validate();
    assert!(matches!(
        r,
        Err(ControlError::NotFinite {
            name: "failure.time_s",
            ..
        })
    ));
}

#[test]
fn infeasible_designs_are_rejected() {
    let mut d = LoopDesign::reference();
    d.heading_damping_ratio = 0.7; // ≤ 1/√2: kv would be negative for any path pole
    assert!(matches!(
        d.gains(),
        Err(ControlError::OutOfRange {
            name: "design.heading_damping_ratio",
            ..
        })
    ));
    let mut d = LoopDesign::reference();
    // p_max = ωn(2ζ − 1/ζ)/(1 − 1/(4ζ²)) = 2·0.35/0.609375 = 1.1487 rad/s
    assert!((d.max_path_pole_rad_s() - 2.0 * 0.35 / 0.609375).abs() < 1e-12);
    d.path_pole_rad_s = 1.2;
    assert!(matches!(
        d.gains(),
        Err(ControlError::OutOfRange {
            name: "design.path_pole_rad_s",
            ..
        })
    ));
    let mut d = LoopDesign::reference();
    d.yaw_inertia_kg_m2 = f64::INFINITY;
    assert!(matches!(
        ControllerParams::from_design(&d),
        Err(ControlError::NotFinite { .. })
    ));
}
