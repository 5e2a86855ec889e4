//! Wall-time benchmark (divan) of `rollout-control`: one controller sample and the steering
//! actuator model. `cargo bench -p rollout-control`.

use divan::{black_box, Bencher};
use rollout_control::{
    steering_derivative, step_steering, ActuatorMode, ControllerParams, DirectionalController,
    EnabledAxes, FailureSchedule, GainSchedule, Measurements, Reconfiguration, ScheduleBreakpoint,
    SteeringActuatorParams, SteeringActuatorState, MAX_SCHEDULE_BREAKPOINTS,
};

fn main() {
    divan::main();
}

/// Slowly varying measurements at sample `k` (1 ms samples).
fn measurements(k: usize) -> Measurements {
    let t = k as f64 * 1e-3;
    Measurements {
        time_s: t,
        lateral_offset_m: (0.3 * t).sin(),
        lateral_velocity_m_s: 0.3 * (0.3 * t).cos(),
        heading_rad: 0.02 * (0.7 * t).sin(),
        yaw_rate_rad_s: 0.014 * (0.7 * t).cos(),
        ground_speed_m_s: 40.0,
        airspeed_m_s: 45.0,
        steering_angle_rad: 0.01 * (0.7 * t).sin(),
    }
}

fn run_controller(bencher: Bencher, axes: EnabledAxes, standby: Reconfiguration) {
    run_controller_with(bencher, ControllerParams::reference(), axes, standby);
}

fn run_controller_with(
    bencher: Bencher,
    params: ControllerParams,
    axes: EnabledAxes,
    standby: Reconfiguration,
) {
    let mut c = DirectionalController::new(
        params,
        axes,
        Some(FailureSchedule::reference_jam()),
        Some(standby),
    )
    .expect("reference parameters are valid");
    // The ground speed sweeps 50 → 1 m/s over the inputs, through every schedule segment.
    let inputs: Vec<Measurements> = (0..1024)
        .map(|k| Measurements {
            ground_speed_m_s: 50.0 - 49.0 * k as f64 / 1023.0,
            ..measurements(k)
        })
        .collect();
    let mut k = 0;
    bencher.bench_local(|| {
        k = (k + 1) % inputs.len();
        c.update(black_box(&inputs[k]))
    });
}

#[divan::bench]
fn controller_steering_only_fixed_latency(bencher: Bencher) {
    run_controller(
        bencher,
        EnabledAxes::steering_only(),
        Reconfiguration::fixed_latency(0.25),
    );
}

#[divan::bench]
fn controller_all_axes_monitor(bencher: Bencher) {
    run_controller(
        bencher,
        EnabledAxes::all(),
        Reconfiguration::reference_monitor(),
    );
}

/// The all-axes controller with a full eight-breakpoint gain schedule (its cost over
/// `controller_all_axes_monitor` is the schedule's evaluation).
#[divan::bench]
fn controller_all_axes_monitor_scheduled(bencher: Bencher) {
    let mut params = ControllerParams::reference();
    let points: Vec<ScheduleBreakpoint> = (0..MAX_SCHEDULE_BREAKPOINTS)
        .map(|i| {
            let v = 2.0 + 6.5 * i as f64;
            ScheduleBreakpoint::new(v, 3.0 - 0.25 * i as f64, 2.0 - 0.1 * i as f64)
        })
        .collect();
    params.schedule = GainSchedule::new(&points).expect("the bench schedule is valid");
    run_controller_with(
        bencher,
        params,
        EnabledAxes::all(),
        Reconfiguration::reference_monitor(),
    );
}

#[divan::bench]
fn steering_derivative_call(bencher: Bencher) {
    let p = SteeringActuatorParams::reference();
    let mut k = 0_u32;
    bencher.bench_local(|| {
        k = (k + 1) % 35;
        let s = SteeringActuatorState {
            angle_rad: 1e-3 * f64::from(k % 5),
            ..SteeringActuatorState::default()
        };
        steering_derivative(
            black_box(&p),
            black_box(&s),
            0.01 * f64::from(k % 7),
            ActuatorMode::Normal,
            0.0,
        )
    });
}

/// One 1 ms step of the steering actuator, the command switching sign every 0.5 s.
#[divan::bench]
fn step_steering_1_ms(bencher: Bencher) {
    let p = SteeringActuatorParams::reference();
    let mut s = SteeringActuatorState::default();
    let mut k = 0_u32;
    bencher.bench_local(|| {
        k += 1;
        let u = if (k / 500).is_multiple_of(2) {
            0.1
        } else {
            -0.1
        };
        s = step_steering(&p, black_box(s), u, ActuatorMode::Normal, 0.0, 1e-3);
        s
    });
}
