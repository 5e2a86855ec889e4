//! Actuator step responses against the analytic first/second-order responses, and the rate and
//! travel limits under random command sequences.

use approx::assert_abs_diff_eq;
use proptest::prelude::*;
use rollout_control::{
    rudder_derivative, step_rudder, step_steering, ActuatorMode, RudderActuatorParams,
    RudderActuatorState, SteeringActuatorParams, SteeringActuatorState,
};

use crate::common::{rk4_steering, second_order_step, SIM_STEP_S};

/// A 1° step does not reach the 30°/s rate limit: the peak rate of a second-order step of
/// amplitude A is A·ωn·exp(−ζφ/√(1−ζ²)), φ = atan(√(1−ζ²)/ζ) — 0.30 rad/s < 0.52 rad/s. The
/// response must then be the linear one, with the overshoot exp(−πζ/√(1−ζ²)) = 4.60 % at ζ = 0.7.
#[test]
fn steering_small_step_matches_analytic_second_order() {
    let p = SteeringActuatorParams::reference();
    let a = 1f64.to_radians();
    let (z, wn): (f64, f64) = (0.7, 2.0 * std::f64::consts::PI * 6.0);
    let phi = ((1.0 - z * z).sqrt() / z).atan();
    let peak_rate = a * wn * (-z * phi / (1.0 - z * z).sqrt()).exp();
    assert!(peak_rate < 30f64.to_radians(), "premise: no rate limiting");

    let mut s = SteeringActuatorState::default();
    let mut peak = 0.0_f64;
    let mut max_err = 0.0_f64;
    for k in 1..=5000 {
        s = rk4_steering(&p, s, a, ActuatorMode::Normal, 0.0, SIM_STEP_S);
        let t = k as f64 * SIM_STEP_S;
        max_err = max_err.max((s.angle_rad - a * second_order_step(z, wn, t)).abs());
        peak = peak.max(s.angle_rad);
    }
    assert!(max_err < 1e-9, "max deviation from analytic {max_err} rad");
    let overshoot = peak / a - 1.0;
    let expected = (-std::f64::consts::PI * z / (1.0 - z * z).sqrt()).exp();
    assert_abs_diff_eq!(expected, 0.046, epsilon = 1e-3); // ≈ 4.6 % at ζ = 0.7
    assert_abs_diff_eq!(overshoot, expected, epsilon = 1e-6);
}

/// The discrete update at the 1 kHz controller rate gives the same analytic response.
#[test]
fn steering_discrete_update_matches_analytic() {
    let p = SteeringActuatorParams::reference();
    let a = 0.5f64.to_radians();
    let mut s = SteeringActuatorState::default();
    for k in 1..=500 {
        s = step_steering(&p, s, a, ActuatorMode::Normal, 0.0, 1e-3);
        let t = k as f64 * 1e-3;
        let exact = a * second_order_step(0.7, p.natural_frequency_rad_s, t);
        assert_abs_diff_eq!(s.angle_rad, exact, epsilon = 1e-8);
    }
}

/// A full-travel step slews at exactly the rate limit: 10° at 30°/s takes at least 1/3 s, the
/// mid-travel slope equals 30°/s, and the angle ends exactly on the stop.
#[test]
fn steering_large_step_is_rate_and_travel_limited() {
    let p = SteeringActuatorParams::reference();
    let r_max = 30f64.to_radians();
    let mut s = SteeringActuatorState::default();
    let mut trace = Vec::new();
    for k in 1..=10_000 {
        // command beyond the travel: clamped to +10°
        s = rk4_steering(&p, s, 0.5, ActuatorMode::Normal, 0.0, SIM_STEP_S);
        assert!(s.rate_rad_s.abs() <= r_max && s.angle_rad <= p.max_angle_rad);
        trace.push((k as f64 * SIM_STEP_S, s.angle_rad));
    }
    let first_at = |x: f64| {
        trace
            .iter()
            .find(|(_, a)| *a >= x)
            .map(|(t, _)| *t)
            .unwrap()
    };
    let (t2, t8) = (first_at(2f64.to_radians()), first_at(8f64.to_radians()));
    let slope = (6f64.to_radians()) / (t8 - t2);
    assert_abs_diff_eq!(slope, r_max, epsilon = r_max * 2e-3);
    assert!(first_at(p.max_angle_rad * (1.0 - 1e-12)) >= p.max_angle_rad / r_max);
    assert_eq!(s.angle_rad.to_bits(), p.max_angle_rad.to_bits());
}

/// Rudder: δ(t) = u·(1 − e^(−t/τ)), τ = 0.05 s.
#[test]
fn rudder_step_matches_analytic_first_order() {
    let p = RudderActuatorParams::reference();
    let u = 5f64.to_radians();
    let mut s = RudderActuatorState::default();
    for k in 1..=3000 {
        let h = SIM_STEP_S;
        let f = |x: &RudderActuatorState| rudder_derivative(&p, x, u);
        let k1 = f(&s);
        let k2 = f(&(s + k1 * (0.5 * h)));
        let k3 = f(&(s + k2 * (0.5 * h)));
        let k4 = f(&(s + k3 * h));
        s = s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
        let t = k as f64 * h;
        assert_abs_diff_eq!(s.angle_rad, u * (1.0 - (-t / 0.05).exp()), epsilon = 1e-12);
    }
}

/// Rudder commands beyond the travel saturate at ±10°.
#[test]
fn rudder_saturates_at_travel() {
    let p = RudderActuatorParams::reference();
    let mut s = RudderActuatorState::default();
    for _ in 0..2000 {
        s = step_rudder(&p, s, -1.0, 1e-3);
        assert!(s.angle_rad >= p.min_angle_rad);
    }
    assert_abs_diff_eq!(s.angle_rad, -(10f64.to_radians()), epsilon = 1e-12);
}

fn any_mode() -> impl Strategy<Value = ActuatorMode> {
    prop_oneof![
        Just(ActuatorMode::Normal),
        (-1.0f64..1.0).prop_map(|a| ActuatorMode::Jammed { angle_rad: a }),
        (-5.0f64..5.0).prop_map(|r| ActuatorMode::Runaway { rate_rad_s: r }),
        Just(ActuatorMode::FreeCaster),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Whatever the commands, modes and caster angles, the angle stays within the travel of the
    /// mode and (motor engaged) the rate within the rate limit, after every step.
    #[test]
    fn steering_limits_never_exceeded(
        segments in prop::collection::vec(
            (-2.0f64..2.0, any_mode(), -2.0f64..2.0, 1usize..400),
            1..12,
        ),
    ) {
        let p = SteeringActuatorParams::reference();
        let mut s = SteeringActuatorState::default();
        for (command, mode, caster, steps) in segments {
            let (lo, hi) = p.travel_rad(mode);
            for _ in 0..steps {
                s = rk4_steering(&p, s, command, mode, caster, SIM_STEP_S);
                prop_assert!(s.angle_rad >= lo && s.angle_rad <= hi, "angle {} in {:?}", s.angle_rad, mode);
                prop_assert!(s.angle_rad.is_finite() && s.rate_rad_s.is_finite());
                if mode != ActuatorMode::FreeCaster {
                    prop_assert!(s.rate_rad_s.abs() <= p.rate_limit_rad_s, "rate {}", s.rate_rad_s);
                }
            }
        }
    }

    /// The rudder stays within its travel for any command sequence.
    #[test]
    fn rudder_limits_never_exceeded(
        segments in prop::collection::vec((-3.0f64..3.0, 1usize..50), 1..12),
    ) {
        let p = RudderActuatorParams::reference();
        let mut s = RudderActuatorState::default();
        for (command, steps) in segments {
            for _ in 0..steps {
                s = step_rudder(&p, s, command, 1e-3);
                prop_assert!(s.angle_rad >= p.min_angle_rad && s.angle_rad <= p.max_angle_rad);
            }
        }
    }
}
