//! Benchmark of `rollout-control`: cost of one controller sample and of the actuator models
//! (prints ns per call; no assertions).

use std::hint::black_box;
use std::time::Instant;

use rollout_control::{
    steering_derivative, step_steering, ActuatorMode, ControllerParams, DirectionalController,
    EnabledAxes, FailureSchedule, Measurements, Reconfiguration, SteeringActuatorParams,
    SteeringActuatorState,
};

const N: usize = 2_000_000;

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

fn bench_controller(label: &str, axes: EnabledAxes, standby: Option<Reconfiguration>) {
    let mut c = DirectionalController::new(
        ControllerParams::reference(),
        axes,
        Some(FailureSchedule::reference_jam()),
        standby,
    )
    .expect("reference parameters are valid");
    let inputs: Vec<Measurements> = (0..1024).map(measurements).collect();
    let start = Instant::now();
    let mut acc = 0.0;
    for k in 0..N {
        let cmd = c.update(black_box(&inputs[k % inputs.len()]));
        acc += cmd.steering_rad + cmd.differential_slip + cmd.rudder_rad;
    }
    let ns = start.elapsed().as_nanos() as f64 / N as f64;
    black_box(acc);
    println!("controller update, {label}: {ns:.1} ns/sample");
}

fn main() {
    bench_controller(
        "steering only, fixed latency",
        EnabledAxes::steering_only(),
        Some(Reconfiguration::fixed_latency(0.25)),
    );
    bench_controller(
        "all axes, monitor",
        EnabledAxes::all(),
        Some(Reconfiguration::reference_monitor()),
    );

    let p = SteeringActuatorParams::reference();
    let mut s = SteeringActuatorState::default();
    let start = Instant::now();
    let mut acc = 0.0;
    for k in 0..N {
        let d = steering_derivative(
            black_box(&p),
            black_box(&s),
            0.01 * (k % 7) as f64,
            ActuatorMode::Normal,
            0.0,
        );
        acc += d.rate_rad_s;
        s.angle_rad = 1e-3 * (k % 5) as f64;
    }
    let ns = start.elapsed().as_nanos() as f64 / N as f64;
    black_box(acc);
    println!("steering_derivative: {ns:.1} ns/call");

    let mut s = SteeringActuatorState::default();
    let start = Instant::now();
    for k in 0..N {
        let u = if (k / 500) % 2 == 0 { 0.1 } else { -0.1 };
        s = step_steering(&p, black_box(s), u, ActuatorMode::Normal, 0.0, 1e-3);
    }
    let ns = start.elapsed().as_nanos() as f64 / N as f64;
    black_box(s);
    println!("step_steering over 1 ms: {ns:.1} ns/call");
}
