//! Mirror symmetry: negating every lateral-directional input (lateral offset and velocity,
//! heading, yaw rate, measured steering angle; and the failure's signed data) negates every
//! output exactly, bit for bit. Times and speeds are unsigned magnitudes and do not change.
//!
//! Zeros: IEEE `x + (−x)` is +0 whichever side is negated, so the sign of an exact zero carries
//! no physics; an output that is zero must be zero in both runs, every other output must be the
//! bitwise negation.

use proptest::prelude::*;
use rollout_control::{
    allocate, project_steering, rudder_derivative, steering_derivative, ActuatorMode,
    AllocationStrategy, Axis, Commands, ControllerParams, DirectionalController, EnabledAxes,
    FailureSchedule, Measurements, Reconfiguration, RudderActuatorParams, RudderActuatorState,
    SteeringActuatorParams, SteeringActuatorState, SteeringFailureMode,
};

fn assert_mirrored(name: &str, a: f64, b: f64) -> Result<(), TestCaseError> {
    if a == 0.0 {
        prop_assert!(b == 0.0, "{}: {} vs {}", name, a, b);
    } else {
        prop_assert_eq!(b.to_bits(), (-a).to_bits(), "{}: {} vs {}", name, a, b);
    }
    Ok(())
}

fn assert_commands_mirrored(a: &Commands, b: &Commands) -> Result<(), TestCaseError> {
    assert_mirrored("rudder", a.rudder_rad, b.rudder_rad)?;
    assert_mirrored("steering", a.steering_rad, b.steering_rad)?;
    assert_mirrored("differential", a.differential_slip, b.differential_slip)?;
    assert_mirrored("demand", a.yaw_moment_demand_nm, b.yaw_moment_demand_nm)?;
    assert_mirrored(
        "heading command",
        a.heading_command_rad,
        b.heading_command_rad,
    )?;
    prop_assert_eq!(a.mode, b.mode);
    prop_assert_eq!(a.active_axes, b.active_axes);
    Ok(())
}

fn mirror(m: &Measurements) -> Measurements {
    Measurements {
        time_s: m.time_s,
        lateral_offset_m: -m.lateral_offset_m,
        lateral_velocity_m_s: -m.lateral_velocity_m_s,
        heading_rad: -m.heading_rad,
        yaw_rate_rad_s: -m.yaw_rate_rad_s,
        ground_speed_m_s: m.ground_speed_m_s,
        airspeed_m_s: m.airspeed_m_s,
        steering_angle_rad: -m.steering_angle_rad,
    }
}

fn mirror_failure(f: FailureSchedule) -> FailureSchedule {
    let mode = match f.mode {
        SteeringFailureMode::JamAt { angle_rad } => SteeringFailureMode::JamAt {
            angle_rad: -angle_rad,
        },
        SteeringFailureMode::Runaway { rate_rad_s } => SteeringFailureMode::Runaway {
            rate_rad_s: -rate_rad_s,
        },
        other => other,
    };
    FailureSchedule {
        time_s: f.time_s,
        mode,
    }
}

fn any_axes() -> impl Strategy<Value = EnabledAxes> {
    (any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(r, s, d)| EnabledAxes {
        rudder: r,
        steering: s,
        differential_brakes: d,
    })
}

fn any_strategy() -> impl Strategy<Value = AllocationStrategy> {
    prop_oneof![
        Just(AllocationStrategy::EqualShares),
        Just(AllocationStrategy::Priority {
            order: [Axis::Rudder, Axis::Steering, Axis::DifferentialBrakes]
        }),
        Just(AllocationStrategy::Priority {
            order: [Axis::DifferentialBrakes, Axis::Steering, Axis::Rudder]
        }),
    ]
}

fn any_measurement_step() -> impl Strategy<Value = (f64, f64, f64, f64, f64, f64)> {
    (
        -20.0f64..20.0,
        -10.0f64..10.0,
        -0.5f64..0.5,
        -0.5f64..0.5,
        0.0f64..60.0,
        -0.2f64..0.2,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn negated_inputs_give_negated_outputs(
        axes in any_axes(),
        strategy in any_strategy(),
        steps in prop::collection::vec(any_measurement_step(), 1..60),
        failure_kind in 0usize..4,
        failure_angle in -0.15f64..0.15,
        monitor in any::<bool>(),
        latency in 0.0f64..0.02,
    ) {
        let mut params = ControllerParams::reference();
        params.allocation.strategy = strategy;
        let dt = params.sample_time_s;
        let failure = FailureSchedule {
            time_s: 0.02,
            mode: match failure_kind {
                0 => SteeringFailureMode::JamInPlace,
                1 => SteeringFailureMode::JamAt { angle_rad: failure_angle },
                2 => SteeringFailureMode::Runaway { rate_rad_s: failure_angle },
                _ => SteeringFailureMode::FreeCaster,
            },
        };
        let standby = if monitor {
            Reconfiguration::Monitor { threshold_rad: 0.02, confirm_s: 0.005, switch_delay_s: 0.003 }
        } else {
            Reconfiguration::fixed_latency(latency)
        };
        let mut a = DirectionalController::new(params.clone(), axes, Some(failure), Some(standby)).unwrap();
        let mut b = DirectionalController::new(params, axes, Some(mirror_failure(failure)), Some(standby)).unwrap();
        for (k, (y, ydot, psi, r, v, steer)) in steps.into_iter().enumerate() {
            let m = Measurements {
                time_s: k as f64 * dt,
                lateral_offset_m: y,
                lateral_velocity_m_s: ydot,
                heading_rad: psi,
                yaw_rate_rad_s: r,
                ground_speed_m_s: v,
                airspeed_m_s: v,
                steering_angle_rad: steer,
            };
            let ca = a.update(&m);
            let cb = b.update(&mirror(&m));
            assert_commands_mirrored(&ca, &cb)?;
        }
        prop_assert_eq!(a.standby_activation_time_s(), b.standby_activation_time_s());
    }

    /// The allocation alone, including saturated demands.
    #[test]
    fn allocation_is_odd_in_the_demand(
        axes in any_axes(),
        strategy in any_strategy(),
        demand in -2.0e5f64..2.0e5,
        airspeed in 0.0f64..80.0,
    ) {
        let mut p = ControllerParams::reference();
        p.allocation.strategy = strategy;
        let x = allocate(&p, axes, demand, airspeed);
        let y = allocate(&p, axes, -demand, airspeed);
        assert_mirrored("rudder", x.rudder_rad, y.rudder_rad)?;
        assert_mirrored("steering", x.steering_rad, y.steering_rad)?;
        assert_mirrored("differential", x.differential_slip, y.differential_slip)?;
    }

    /// The actuator models are odd too: mirrored state, command, failure data and caster angle
    /// give the mirrored derivative and projection.
    #[test]
    fn actuators_are_odd(
        angle in -0.3f64..0.3,
        rate in -1.0f64..1.0,
        command in -0.5f64..0.5,
        caster in -1.0f64..1.0,
        data in -1.0f64..1.0,
        kind in 0usize..4,
    ) {
        let p = SteeringActuatorParams::reference();
        let mode = |sign: f64| match kind {
            0 => ActuatorMode::Normal,
            1 => ActuatorMode::Jammed { angle_rad: sign * data * 0.2 },
            2 => ActuatorMode::Runaway { rate_rad_s: sign * data },
            _ => ActuatorMode::FreeCaster,
        };
        let s = SteeringActuatorState { angle_rad: angle, rate_rad_s: rate };
        let m = SteeringActuatorState { angle_rad: -angle, rate_rad_s: -rate };
        let d = steering_derivative(&p, &s, command, mode(1.0), caster);
        let e = steering_derivative(&p, &m, -command, mode(-1.0), -caster);
        assert_mirrored("d angle", d.angle_rad, e.angle_rad)?;
        assert_mirrored("d rate", d.rate_rad_s, e.rate_rad_s)?;
        let x = project_steering(&p, s + d * 1e-3, mode(1.0));
        let y = project_steering(&p, m + e * 1e-3, mode(-1.0));
        assert_mirrored("angle", x.angle_rad, y.angle_rad)?;
        assert_mirrored("rate", x.rate_rad_s, y.rate_rad_s)?;
        let r = RudderActuatorParams::reference();
        let a = rudder_derivative(&r, &RudderActuatorState { angle_rad: angle }, command);
        let b = rudder_derivative(&r, &RudderActuatorState { angle_rad: -angle }, -command);
        assert_mirrored("rudder", a.angle_rad, b.angle_rad)?;
    }
}
