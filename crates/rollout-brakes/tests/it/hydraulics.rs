//! Brake hydraulics: first-order lag, rate limit, saturation, second-order valve, torque.

use approx::assert_relative_eq;
use proptest::prelude::*;
use rollout_brakes::{
    brake_torque_nm, pressure_derivative, project_brake_state, BrakeParams, BrakeState, ValveModel,
};

/// One classical RK4 step of the brake state for a held command, then the projection.
fn rk4_step(p: &BrakeParams, s: BrakeState, command_pa: f64, h: f64) -> BrakeState {
    let k1 = pressure_derivative(p, &s, command_pa);
    let k2 = pressure_derivative(p, &(s + k1 * (h / 2.0)), command_pa);
    let k3 = pressure_derivative(p, &(s + k2 * (h / 2.0)), command_pa);
    let k4 = pressure_derivative(p, &(s + k3 * h), command_pa);
    let next = s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
    project_brake_state(p, next)
}

/// Integrates a held command for `duration_s` and returns (t, P) samples at every step.
fn step_response(
    p: &BrakeParams,
    start: BrakeState,
    command_pa: f64,
    h: f64,
    duration_s: f64,
) -> Vec<(f64, f64)> {
    let n = (duration_s / h).round() as usize;
    let mut s = start;
    let mut out = vec![(0.0, s.pressure_pa)];
    for i in 1..=n {
        s = rk4_step(p, s, command_pa, h);
        out.push((i as f64 * h, s.pressure_pa));
    }
    out
}

#[test]
fn small_step_reaches_63_percent_at_the_time_constant() {
    // A 1 MPa step needs at most 1 MPa / 0.03 s = 33 MPa/s < 60 MPa/s: the rate limit stays
    // inactive and the response is the pure first-order lag, P(τ) = ΔP·(1 − e^{-1}).
    let p = BrakeParams::reference_main();
    let step = 1.0e6;
    assert!(step / p.time_constant_s < p.rate_limit_pa_s);
    let h = 1e-5;
    let hist = step_response(&p, BrakeState::default(), step, h, p.time_constant_s);
    let (t, pressure) = *hist.last().unwrap();
    assert_relative_eq!(t, 0.03, epsilon = 1e-12);
    let expected = step * (1.0 - (-1.0_f64).exp()); // 632,120.6 Pa
    assert_relative_eq!(pressure, expected, max_relative = 1e-6);
    // And from a non-zero start (a step down), the same 63 % of the change.
    let start = BrakeState {
        pressure_pa: 5.0e6,
        pressure_rate_pa_s: 0.0,
    };
    let hist = step_response(&p, start, 4.0e6, h, p.time_constant_s);
    let expected = 5.0e6 - 1.0e6 * (1.0 - (-1.0_f64).exp());
    assert_relative_eq!(hist.last().unwrap().1, expected, max_relative = 1e-6);
}

#[test]
fn full_step_is_rate_limited_then_exponential() {
    // Step 0 → P_max = 20.7 MPa. The lag would start at 20.7e6/0.03 = 690 MPa/s, so the rate
    // limit R = 60 MPa/s governs until (P_max − P)/τ = R, i.e. P1 = P_max − R·τ = 18.9 MPa at
    // t1 = P1/R = 0.315 s; afterwards P = P_max − R·τ·exp(−(t − t1)/τ).
    let p = BrakeParams::reference_main();
    let (r, tau, pmax) = (60.0e6, 0.03, 20.7e6);
    let t1 = (pmax - r * tau) / r;
    assert_relative_eq!(t1, 0.315, epsilon = 1e-12);
    let h = 1e-4;
    let hist = step_response(&p, BrakeState::default(), pmax, h, 0.6);
    for &(t, pressure) in &hist {
        let expected = if t <= t1 {
            r * t
        } else {
            pmax - r * tau * (-(t - t1) / tau).exp()
        };
        // Within a step of the corner the RK4 stages straddle it; allow R·h there.
        let tol = if (t - t1).abs() < 2.0 * h {
            r * h
        } else {
            1e-6 * pmax
        };
        assert!(
            (pressure - expected).abs() <= tol,
            "t = {t}: P = {pressure}, expected {expected}"
        );
        assert!(
            pressure <= pmax,
            "saturation violated at t = {t}: {pressure}"
        );
    }
    // The rate limit holds exactly on every step (to rounding).
    for w in hist.windows(2) {
        let rate = (w[1].1 - w[0].1) / h;
        assert!(rate <= r * (1.0 + 1e-9), "rate {rate} exceeds the limit");
    }
}

#[test]
fn commands_outside_the_hydraulic_range_saturate() {
    let p = BrakeParams::reference_main();
    // A 30 MPa command ends at exactly P_max, never above.
    let hist = step_response(&p, BrakeState::default(), 30.0e6, 1e-4, 1.5);
    assert!(hist.iter().all(|&(_, pr)| pr <= p.max_pressure_pa));
    assert_relative_eq!(hist.last().unwrap().1, 20.7e6, max_relative = 1e-9);
    // A negative command drains to exactly 0, never below; the release is rate limited too:
    // from 20.7 MPa at 60 MPa/s, 0.1 s later P = 20.7 − 6 = 14.7 MPa.
    let full = BrakeState {
        pressure_pa: 20.7e6,
        pressure_rate_pa_s: 0.0,
    };
    let hist = step_response(&p, full, -5.0e6, 1e-4, 1.5);
    assert!(hist.iter().all(|&(_, pr)| pr >= 0.0));
    assert_relative_eq!(hist[1000].1, 14.7e6, max_relative = 1e-9);
    assert!(hist.last().unwrap().1 < 1.0);
}

#[test]
fn second_order_valve_overshoots_as_the_analytic_second_order_system() {
    // Small step (no rate limit: peak rate of the response ΔP·ω_v·e^{...} < R), ζ = 0.5:
    // overshoot = exp(−ζπ/√(1−ζ²)) = 16.30 %, peak at t_p = π/(ω_v√(1−ζ²)).
    let wn = 2.0 * std::f64::consts::PI * 8.0;
    let zeta = 0.5;
    let p = BrakeParams {
        valve: ValveModel::SecondOrder {
            natural_frequency_rad_s: wn,
            damping_ratio: zeta,
        },
        ..BrakeParams::reference_main()
    };
    let step = 0.5e6;
    // Peak rate of an underdamped step response is below ΔP·ω_v = 25 MPa/s < 60 MPa/s.
    assert!(step * wn < p.rate_limit_pa_s);
    let start = BrakeState {
        pressure_pa: 2.0e6,
        pressure_rate_pa_s: 0.0,
    };
    let hist = step_response(&p, start, 2.0e6 + step, 1e-5, 0.5);
    let (t_peak, p_peak) =
        hist.iter()
            .copied()
            .fold((0.0, f64::MIN), |a, b| if b.1 > a.1 { b } else { a });
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let overshoot = (-zeta * std::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
    assert_relative_eq!(
        (p_peak - 2.0e6) / step,
        1.0 + overshoot,
        max_relative = 1e-5
    );
    assert_relative_eq!(t_peak, std::f64::consts::PI / wd, epsilon = 2e-5);
    assert_relative_eq!(hist.last().unwrap().1, 2.5e6, max_relative = 1e-6);
}

#[test]
fn second_order_valve_obeys_rate_limit_and_saturation() {
    // A lightly damped valve driven to P_max would overshoot; the bound stops it.
    let p = BrakeParams {
        valve: ValveModel::SecondOrder {
            natural_frequency_rad_s: 2.0 * std::f64::consts::PI * 8.0,
            damping_ratio: 0.2,
        },
        ..BrakeParams::reference_main()
    };
    let h = 1e-4;
    let hist = step_response(&p, BrakeState::default(), 25.0e6, h, 2.0);
    assert!(hist
        .iter()
        .all(|&(_, pr)| (0.0..=p.max_pressure_pa).contains(&pr)));
    for w in hist.windows(2) {
        assert!(((w[1].1 - w[0].1) / h).abs() <= p.rate_limit_pa_s * (1.0 + 1e-9));
    }
    // At the limit the pressure climbs at exactly R: 0.1 s after the start it is 6 MPa
    // (the rate state reaches R within ≈ R/(ω_v²·P_max) ≈ 1.2 ms, then saturates).
    assert!((hist[1000].1 - 6.0e6).abs() < 0.1e6, "{}", hist[1000].1);
    assert_relative_eq!(hist.last().unwrap().1, 20.7e6, max_relative = 1e-6);
}

#[test]
fn torque_is_zero_below_return_pressure_and_linear_above() {
    let p = BrakeParams::reference_main();
    for pressure in [-1.0e6, 0.0, 0.1e6, 0.299_999e6, 0.3e6] {
        assert_eq!(brake_torque_nm(&p, pressure).to_bits(), 0.0_f64.to_bits());
    }
    // Hand values: K_b·(P − P_ret) = 2.9e-4·(1.3e6 − 0.3e6) = 290 N·m; at P_max 5,916 N·m.
    assert_relative_eq!(brake_torque_nm(&p, 1.3e6), 290.0, max_relative = 1e-12);
    assert_relative_eq!(brake_torque_nm(&p, 20.7e6), 5916.0, max_relative = 1e-12);
    // Locking a static-loaded main wheel on dry needs ≈ 0.8·18,909·0.25 = 3.78 kN·m
    // (docs/model.md §7.3): reached at 3781.8/2.9e-4 + 0.3e6 = 13.34 MPa, well below P_max.
    let lock_torque = 0.8 * 18_909.0 * 0.25;
    assert!(brake_torque_nm(&p, 13.3e6) < lock_torque);
    assert!(brake_torque_nm(&p, 13.4e6) > lock_torque);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn torque_slope_is_the_torque_gain_above_return_pressure(
        a in 0.31e6..20.7e6_f64, b in 0.31e6..20.7e6_f64,
    ) {
        let p = BrakeParams::reference_main();
        prop_assume!((a - b).abs() > 1.0);
        let slope = (brake_torque_nm(&p, a) - brake_torque_nm(&p, b)) / (a - b);
        prop_assert!((slope - 2.9e-4).abs() < 1e-9 * 2.9e-4 + 1e-12);
    }

    #[test]
    fn random_command_sequences_keep_pressure_in_range_and_rate_limited(
        commands in prop::collection::vec(-10.0e6..40.0e6_f64, 1..40),
        second_order in any::<bool>(),
    ) {
        let mut p = BrakeParams::reference_main();
        if second_order {
            p.valve = ValveModel::SecondOrder { natural_frequency_rad_s: 60.0, damping_ratio: 0.3 };
        }
        let h = 1e-4;
        let mut s = BrakeState::default();
        for c in commands {
            for _ in 0..200 {
                let next = rk4_step(&p, s, c, h);
                prop_assert!(next.pressure_pa >= 0.0 && next.pressure_pa <= p.max_pressure_pa);
                prop_assert!((next.pressure_pa - s.pressure_pa).abs() <= p.rate_limit_pa_s * h * (1.0 + 1e-9));
                s = next;
            }
        }
    }
}
