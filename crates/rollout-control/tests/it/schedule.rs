//! The ground-speed gain schedule: the constant schedule is the unscheduled controller bit for
//! bit; at a breakpoint, midway and beyond the ends the effective gains are the hand-computed
//! multiplied gains; the multipliers stay within the breakpoints' range and are Lipschitz
//! continuous in speed; bad schedules are refused naming the breakpoint's field.

use proptest::prelude::*;
use rollout_control::{
    wrap_angle, Commands, ControlError, ControllerParams, DirectionalController, EnabledAxes,
    FailureSchedule, GainSchedule, Measurements, Reconfiguration, ScheduleBreakpoint,
    MAX_SCHEDULE_BREAKPOINTS,
};

/// The documented unscheduled law (docs/model.md §8) computed here from the gains:
/// ψcmd = sat(−(ky·y + kv·ẏ), ±ψmax), N = sat(kp·wrap(ψcmd − ψ) − kd·ψ̇, ±Nmax), for finite
/// measurements. Returns (ψcmd, N).
fn unscheduled_law(p: &ControllerParams, m: &Measurements) -> (f64, f64) {
    let lim = p.path.heading_command_limit_rad;
    let psi_cmd = (-(p.path.ky_rad_per_m * m.lateral_offset_m
        + p.path.kv_rad_s_per_m * m.lateral_velocity_m_s))
        .clamp(-lim, lim);
    let n_lim = p.heading.yaw_moment_limit_nm;
    let n = (p.heading.kp_nm_per_rad * wrap_angle(psi_cmd - m.heading_rad)
        - p.heading.kd_nm_s_per_rad * m.yaw_rate_rad_s)
        .clamp(-n_lim, n_lim);
    (psi_cmd, n)
}

/// Every numeric output of a sample as bits, plus the mode and axes.
fn bits(c: &Commands) -> ([u64; 5], String) {
    (
        [
            c.rudder_rad.to_bits(),
            c.steering_rad.to_bits(),
            c.differential_slip.to_bits(),
            c.yaw_moment_demand_nm.to_bits(),
            c.heading_command_rad.to_bits(),
        ],
        format!("{:?} {:?}", c.mode, c.active_axes),
    )
}

fn finite_measurements() -> impl Strategy<Value = Measurements> {
    (
        -15.0..15.0f64,
        -5.0..5.0f64,
        -0.6..0.6f64,
        -0.5..0.5f64,
        0.0..80.0f64,
        0.0..80.0f64,
        -0.2..0.2f64,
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

fn controller(p: ControllerParams, monitor: bool) -> DirectionalController {
    let standby = if monitor {
        Reconfiguration::reference_monitor()
    } else {
        Reconfiguration::fixed_latency(0.01)
    };
    let failure = FailureSchedule {
        time_s: 0.02,
        ..FailureSchedule::reference_jam()
    };
    DirectionalController::new(p, EnabledAxes::all(), Some(failure), Some(standby)).unwrap()
}

/// A schedule through breakpoints that the test knows are valid.
fn schedule(points: &[(f64, f64, f64)]) -> GainSchedule {
    let b: Vec<_> = points
        .iter()
        .map(|&(v, h, p)| ScheduleBreakpoint::new(v, h, p))
        .collect();
    GainSchedule::new(&b).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The empty schedule, an explicit all-ones schedule and a one-point schedule with
    /// multipliers 1 give the same commands bit for bit over a varied sequence, and those are
    /// the documented unscheduled law's.
    #[test]
    fn the_constant_schedule_reproduces_the_unscheduled_controller_exactly(
        seq in prop::collection::vec(finite_measurements(), 1..60),
        monitor in any::<bool>(),
        one_speed in 0.0..150.0f64,
    ) {
        let base = ControllerParams::reference();
        prop_assert!(base.schedule.is_constant());
        let mut ones = base.clone();
        ones.schedule = schedule(&[(0.0, 1.0, 1.0), (20.0, 1.0, 1.0), (45.0, 1.0, 1.0), (150.0, 1.0, 1.0)]);
        let mut one_point = base.clone();
        one_point.schedule = schedule(&[(one_speed, 1.0, 1.0)]);
        let dt = base.sample_time_s;
        let mut c0 = controller(base.clone(), monitor);
        let mut c1 = controller(ones, monitor);
        let mut c2 = controller(one_point, monitor);
        for (k, mut m) in seq.into_iter().enumerate() {
            m.time_s = k as f64 * dt;
            let a = c0.update(&m);
            let b = c1.update(&m);
            let c = c2.update(&m);
            prop_assert_eq!(bits(&a), bits(&b));
            prop_assert_eq!(bits(&a), bits(&c));
            let (psi_cmd, n) = unscheduled_law(&base, &m);
            prop_assert_eq!(a.heading_command_rad.to_bits(), psi_cmd.to_bits());
            prop_assert_eq!(a.yaw_moment_demand_nm.to_bits(), n.to_bits());
        }
    }

    /// The multipliers lie within the breakpoints' smallest and largest ones at every speed
    /// (beyond the ends included), and change no faster than the steepest segment:
    /// |m(v + h) − m(v)| ≤ max|Δm/Δv|·h.
    #[test]
    fn multipliers_are_bounded_and_lipschitz_continuous(
        start in 0.0..20.0f64,
        steps in prop::collection::vec((0.1..16.0f64, 0.05..20.0f64, 0.05..20.0f64), 1..=MAX_SCHEDULE_BREAKPOINTS),
        v in -20.0..200.0f64,
        h in 0.0..2.0f64,
    ) {
        let mut speed = start;
        let mut points = Vec::new();
        for (i, &(dv, hm, pm)) in steps.iter().enumerate() {
            if i > 0 {
                speed += dv;
            }
            points.push((speed, hm, pm));
        }
        let s = schedule(&points);
        let slope = |f: fn(&(f64, f64, f64)) -> f64| {
            points.windows(2).map(|w| ((f(&w[1]) - f(&w[0])) / (w[1].0 - w[0].0)).abs()).fold(0.0, f64::max)
        };
        let range = |f: fn(&(f64, f64, f64)) -> f64| {
            let lo = points.iter().map(f).fold(f64::INFINITY, f64::min);
            let hi = points.iter().map(f).fold(f64::NEG_INFINITY, f64::max);
            (lo, hi)
        };
        let heading = |p: &(f64, f64, f64)| p.1;
        let path = |p: &(f64, f64, f64)| p.2;
        let a = s.multipliers(v);
        let b = s.multipliers(v + h);
        for (x, y, f) in [(a.heading, b.heading, heading as fn(&(f64, f64, f64)) -> f64), (a.path, b.path, path)] {
            let (lo, hi) = range(f);
            prop_assert!(x >= lo && x <= hi && y >= lo && y <= hi, "{x}, {y} outside [{lo}, {hi}]");
            // rounding of the interpolation: a few ulps of the largest multiplier
            prop_assert!((y - x).abs() <= slope(f) * h + 1e-14 * hi, "|{y} − {x}| over h = {h}");
        }
    }
}

/// Speeds, multipliers and measurements of the analytic checks: a two-point schedule
/// (10 m/s: ×2 heading, ×3 path; 40 m/s: ×0.5, ×0.25) and a state that saturates neither loop.
const LOW: (f64, f64, f64) = (10.0, 2.0, 3.0);
const HIGH: (f64, f64, f64) = (40.0, 0.5, 0.25);

fn sample(p: &ControllerParams, ground_speed_m_s: f64) -> Commands {
    let mut c =
        DirectionalController::new(p.clone(), EnabledAxes::steering_only(), None, None).unwrap();
    c.update(&Measurements {
        time_s: 0.0,
        lateral_offset_m: 1.0,
        lateral_velocity_m_s: 0.5,
        heading_rad: 0.01,
        yaw_rate_rad_s: 0.02,
        ground_speed_m_s,
        airspeed_m_s: ground_speed_m_s,
        steering_angle_rad: 0.0,
    })
}

/// The commands expected with the gains multiplied by (h, p), by hand from the law.
fn expected(p: &ControllerParams, h: f64, pm: f64) -> (f64, f64) {
    let psi_cmd = -(p.path.ky_rad_per_m * pm * 1.0 + p.path.kv_rad_s_per_m * pm * 0.5);
    let n = p.heading.kp_nm_per_rad * h * (psi_cmd - 0.01) - p.heading.kd_nm_s_per_rad * h * 0.02;
    assert!(psi_cmd.abs() < p.path.heading_command_limit_rad);
    assert!(n.abs() < p.heading.yaw_moment_limit_nm);
    (psi_cmd, n)
}

fn assert_close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-12 * want.abs(),
        "{what}: {got} against {want}"
    );
}

#[test]
fn the_effective_gains_are_the_multiplied_gains_at_midway_and_beyond_the_breakpoints() {
    let mut p = ControllerParams::reference();
    p.schedule = GainSchedule::two_point(LOW.0, LOW.1, LOW.2, HIGH.0, HIGH.1, HIGH.2).unwrap();
    let mid = 0.5 * (LOW.0 + HIGH.0);
    // (speed, heading multiplier, path multiplier) by hand: the breakpoints themselves, the
    // midpoint (the mean), a quarter of the way (linear), and held beyond either end.
    let cases = [
        (LOW.0, LOW.1, LOW.2),
        (HIGH.0, HIGH.1, HIGH.2),
        (mid, 0.5 * (LOW.1 + HIGH.1), 0.5 * (LOW.2 + HIGH.2)),
        (17.5, 2.0 - 0.25 * 1.5, 3.0 - 0.25 * 2.75),
        (0.0, LOW.1, LOW.2),
        (5.0, LOW.1, LOW.2),
        (60.0, HIGH.1, HIGH.2),
        (150.0, HIGH.1, HIGH.2),
    ];
    for (v, h, pm) in cases {
        let k = p.schedule.multipliers(v);
        assert_close(&format!("heading multiplier at {v}"), k.heading, h);
        assert_close(&format!("path multiplier at {v}"), k.path, pm);
        let c = sample(&p, v);
        let (psi_cmd, n) = expected(&p, h, pm);
        assert_close(
            &format!("heading command at {v} m/s"),
            c.heading_command_rad,
            psi_cmd,
        );
        assert_close(
            &format!("yaw-moment demand at {v} m/s"),
            c.yaw_moment_demand_nm,
            n,
        );
    }
    // At a breakpoint's speed the multipliers are the breakpoint's, exactly.
    assert_eq!(
        p.schedule.multipliers(LOW.0).heading.to_bits(),
        LOW.1.to_bits()
    );
    assert_eq!(
        p.schedule.multipliers(HIGH.0).path.to_bits(),
        HIGH.2.to_bits()
    );
}

#[test]
fn a_three_point_schedule_interpolates_each_segment_on_its_own() {
    let s = schedule(&[(0.0, 4.0, 1.0), (20.0, 2.0, 3.0), (50.0, 1.0, 1.0)]);
    // 10 m/s: halfway along the first segment; 35 m/s: halfway along the second.
    assert_close("heading at 10", s.multipliers(10.0).heading, 3.0);
    assert_close("path at 10", s.multipliers(10.0).path, 2.0);
    assert_close("heading at 35", s.multipliers(35.0).heading, 1.5);
    assert_close("path at 35", s.multipliers(35.0).path, 2.0);
    assert_eq!(s.multipliers(20.0).path.to_bits(), 3f64.to_bits());
}

#[test]
fn a_non_finite_ground_speed_is_held_at_its_last_finite_value() {
    let mut p = ControllerParams::reference();
    p.schedule = GainSchedule::two_point(LOW.0, LOW.1, LOW.2, HIGH.0, HIGH.1, HIGH.2).unwrap();
    let mut c =
        DirectionalController::new(p.clone(), EnabledAxes::steering_only(), None, None).unwrap();
    let mut m = Measurements {
        lateral_offset_m: 1.0,
        lateral_velocity_m_s: 0.5,
        heading_rad: 0.01,
        yaw_rate_rad_s: 0.02,
        ground_speed_m_s: HIGH.0,
        airspeed_m_s: HIGH.0,
        ..Measurements::default()
    };
    c.update(&m);
    m.time_s = p.sample_time_s;
    m.ground_speed_m_s = f64::NAN;
    let cmd = c.update(&m);
    let (psi_cmd, _) = expected(&p, HIGH.1, HIGH.2);
    assert_close("heading command", cmd.heading_command_rad, psi_cmd);
}

/// Bit equality (the values are the literals written in the schedule).
fn same(a: f64, b: f64) -> bool {
    a.to_bits() == b.to_bits()
}

#[test]
fn bad_schedules_are_refused_naming_the_breakpoint_field() {
    let b = ScheduleBreakpoint::new;
    // Speeds must increase strictly: the second breakpoint is named.
    let err = GainSchedule::new(&[b(30.0, 1.0, 1.0), b(30.0, 2.0, 2.0)]).unwrap_err();
    assert!(matches!(
        err,
        ControlError::NotIncreasing { name: "schedule.breakpoints[1].ground_speed_m_s", value, previous }
            if same(value, 30.0) && same(previous, 30.0)
    ));
    assert_eq!(
        err.to_string(),
        "schedule.breakpoints[1].ground_speed_m_s = 30 must be above the previous breakpoint's 30"
    );
    assert!(matches!(
        GainSchedule::two_point(40.0, 1.0, 1.0, 10.0, 1.0, 1.0),
        Err(ControlError::NotIncreasing {
            name: "schedule.breakpoints[1].ground_speed_m_s",
            ..
        })
    ));
    // Speed outside [0, 150] m/s.
    let err = GainSchedule::new(&[b(10.0, 1.0, 1.0), b(200.0, 1.0, 1.0)]).unwrap_err();
    assert!(matches!(
        err,
        ControlError::OutOfRange { name: "schedule.breakpoints[1].ground_speed_m_s", value, min, max }
            if same(value, 200.0) && same(min, 0.0) && same(max, 150.0)
    ));
    assert_eq!(
        err.to_string(),
        "schedule.breakpoints[1].ground_speed_m_s = 200 is outside the allowed range [0, 150]"
    );
    // Multipliers outside [0.05, 20] (zero is not positive; NaN is not finite).
    assert!(matches!(
        GainSchedule::new(&[b(10.0, 0.01, 1.0)]),
        Err(ControlError::OutOfRange { name: "schedule.breakpoints[0].heading_multiplier", min, max, .. })
            if same(min, 0.05) && same(max, 20.0)
    ));
    assert!(matches!(
        GainSchedule::new(&[b(10.0, 1.0, 1.0), b(20.0, 1.0, 0.0)]),
        Err(ControlError::NotPositive {
            name: "schedule.breakpoints[1].path_multiplier",
            ..
        })
    ));
    assert!(matches!(
        GainSchedule::new(&[b(10.0, 1.0, 25.0)]),
        Err(ControlError::OutOfRange {
            name: "schedule.breakpoints[0].path_multiplier",
            ..
        })
    ));
    assert!(matches!(
        GainSchedule::new(&[b(f64::NAN, 1.0, 1.0)]),
        Err(ControlError::NotFinite {
            name: "schedule.breakpoints[0].ground_speed_m_s",
            ..
        })
    ));
    // More breakpoints than the capacity.
    let many: Vec<_> = (0..=MAX_SCHEDULE_BREAKPOINTS)
        .map(|i| b(10.0 * i as f64, 1.0, 1.0))
        .collect();
    let err = GainSchedule::new(&many).unwrap_err();
    assert!(matches!(
        err,
        ControlError::OutOfRange { name: "schedule.breakpoints", value, min, max }
            if same(value, 9.0) && same(min, 0.0) && same(max, 8.0)
    ));
    assert_eq!(
        err.to_string(),
        "schedule.breakpoints = 9 is outside the allowed range [0, 8]"
    );
    // Set on the parameters directly, the controller's constructor refuses it the same way.
    let mut p = ControllerParams::reference();
    p.schedule = GainSchedule {
        breakpoints: vec![b(20.0, 1.0, 1.0), b(10.0, 1.0, 1.0)],
    };
    assert!(matches!(
        DirectionalController::new(p, EnabledAxes::all(), None, None),
        Err(ControlError::NotIncreasing {
            name: "schedule.breakpoints[1].ground_speed_m_s",
            ..
        })
    ));
    // The capacity itself is accepted.
    let full: Vec<_> = (0..MAX_SCHEDULE_BREAKPOINTS)
        .map(|i| b(10.0 * i as f64, 1.0 + i as f64, 1.0))
        .collect();
    assert!(GainSchedule::new(&full).is_ok());
}
