//! Property tests over random measurement sequences (including sensor dropouts as NaN/∞ and
//! absurd magnitudes): the commands are always finite and within their limits, disabled axes get
//! exactly zero, and the signs follow the convention of docs/architecture.md.

use proptest::prelude::*;
use rollout_control::{
    allocate, ControlMode, ControllerParams, DirectionalController, EnabledAxes, FailureSchedule,
    Measurements, Reconfiguration,
};

fn any_value(scale: f64) -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => -scale..scale,
        1 => prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(1e300), Just(-1e300)],
    ]
}

fn any_measurements() -> impl Strategy<Value = Measurements> {
    (
        any_value(50.0),
        any_value(20.0),
        any_value(4.0),
        any_value(2.0),
        any_value(80.0),
        any_value(80.0),
        any_value(1.0),
    )
        .prop_map(|(y, ydot, psi, r, vg, va, steer)| Measurements {
            time_s: 0.0,
            lateral_offset_m: y,
            lateral_velocity_m_s: ydot,
            heading_rad: psi,
            yaw_rate_rad_s: r,
            ground_speed_m_s: vg,
            airspeed_m_s: va,
            steering_angle_rad: steer,
        })
}

fn any_axes() -> impl Strategy<Value = EnabledAxes> {
    (any::<bool>(), any::<bool>(), any::<bool>()).prop_map(|(r, s, d)| EnabledAxes {
        rudder: r,
        steering: s,
        differential_brakes: d,
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn commands_are_finite_and_within_limits(
        axes in any_axes(),
        seq in prop::collection::vec(any_measurements(), 1..80),
        monitor in any::<bool>(),
    ) {
        let p = ControllerParams::reference();
        let dt = p.sample_time_s;
        let standby = if monitor { Reconfiguration::reference_monitor() } else { Reconfiguration::fixed_latency(0.01) };
        let failure = FailureSchedule { time_s: 0.03, ..FailureSchedule::reference_jam() };
        let mut c = DirectionalController::new(p.clone(), axes, Some(failure), Some(standby)).unwrap();
        for (k, mut m) in seq.into_iter().enumerate() {
            m.time_s = k as f64 * dt;
            let cmd = c.update(&m);
            for v in [cmd.rudder_rad, cmd.steering_rad, cmd.differential_slip, cmd.yaw_moment_demand_nm, cmd.heading_command_rad] {
                prop_assert!(v.is_finite());
            }
            prop_assert!(cmd.rudder_rad >= p.rudder_actuator.min_angle_rad && cmd.rudder_rad <= p.rudder_actuator.max_angle_rad);
            prop_assert!(cmd.steering_rad >= p.steering_actuator.min_angle_rad && cmd.steering_rad <= p.steering_actuator.max_angle_rad);
            prop_assert!(cmd.differential_slip.abs() <= p.allocation.max_differential_slip);
            prop_assert!(cmd.yaw_moment_demand_nm.abs() <= p.heading.yaw_moment_limit_nm);
            prop_assert!(cmd.heading_command_rad.abs() <= p.path.heading_command_limit_rad);
            if !cmd.active_axes.rudder {
                prop_assert_eq!(cmd.rudder_rad.to_bits(), 0f64.to_bits());
            }
            if !cmd.active_axes.steering {
                prop_assert_eq!(cmd.steering_rad.to_bits(), 0f64.to_bits());
            }
            if !cmd.active_axes.differential_brakes {
                prop_assert_eq!(cmd.differential_slip.to_bits(), 0f64.to_bits());
            }
            // active axes are the configured ones, except after the switch to the stand-by
            if cmd.mode == ControlMode::StandbyActive {
                prop_assert!(axes.steering && !cmd.active_axes.steering && cmd.active_axes.differential_brakes);
            } else {
                prop_assert_eq!(cmd.active_axes, axes);
            }
        }
    }

    /// Sign convention: a positive (nose-right) demand gives steering ≥ 0, rudder ≤ 0, Δλ ≥ 0,
    /// and an unsaturated single axis reproduces the demand through its nominal effectiveness.
    #[test]
    fn allocation_signs_and_effectiveness(demand in 1.0f64..4.0e4, airspeed in 0.0f64..70.0) {
        let p = ControllerParams::reference();
        let a = allocate(&p, EnabledAxes::all(), demand, airspeed);
        prop_assert!(a.steering_rad > 0.0 && a.rudder_rad < 0.0 && a.differential_slip > 0.0);
        // hand-computed effectiveness (docs/model.md §2, §5, §6): q·S·b·Cnδr, Cα/Fz·Fz·ln, k·Fz·y
        let q = (0.5 * 1.225 * airspeed * airspeed).max(0.5 * 1.225 * 100.0);
        let rudder_eff = q * 21.5 * 10.4 * -0.0698;
        let steer_eff = 6.72 * 6_679.0 * 4.19;
        let db_eff = 7.52 * 18_909.0 * 1.255;
        let share = demand / 3.0;
        let clamp = |x: f64, l: f64| x.clamp(-l, l);
        let ten = 10f64.to_radians();
        prop_assert!((a.rudder_rad - clamp(share / rudder_eff, ten)).abs() <= 1e-12 * ten);
        prop_assert!((a.steering_rad - clamp(share / steer_eff, ten)).abs() <= 1e-12 * ten);
        prop_assert!((a.differential_slip - clamp(share / db_eff, 1.0)).abs() <= 1e-12);
    }
}

/// Priority (daisy chain): at 30 m/s the rudder's authority is q·S·b·|Cnδr|·10° (hand
/// calculation below); a 30 kN·m demand saturates it and the remainder goes to the steering,
/// which stays unsaturated, leaving nothing for the differential brakes.
#[test]
fn priority_passes_the_saturated_remainder_on() {
    use rollout_control::{AllocationStrategy, Axis};
    let mut p = ControllerParams::reference();
    p.allocation.strategy = AllocationStrategy::Priority {
        order: [Axis::Rudder, Axis::Steering, Axis::DifferentialBrakes],
    };
    let ten = 10f64.to_radians();
    let q = 0.5 * 1.225 * 30.0 * 30.0; // 551.25 Pa
    let rudder_authority = q * 21.5 * 10.4 * 0.0698 * ten; // ≈ 1,501 N·m
    let a = allocate(&p, EnabledAxes::all(), 30_000.0, 30.0);
    assert_eq!(a.rudder_rad.to_bits(), (-ten).to_bits());
    let expected_steering = (30_000.0 - rudder_authority) / (6.72 * 6_679.0 * 4.19);
    assert!((a.steering_rad - expected_steering).abs() < 1e-12);
    assert!(a.steering_rad < ten);
    assert!(a.differential_slip.abs() < 1e-12);
}
