//! Benchmarks of `rollout-brakes`: the per-stage derivative cost the simulator pays, one
//! antiskid sample, and a full rig stop from 50 m/s. Prints its figures; no assertions.

use rollout_brakes::rig::{self, MagicFormulaCurve, RigParams};
use rollout_brakes::{
    brake_torque_nm, pressure_derivative, wheel_acceleration, Antiskid, AntiskidInput,
    AntiskidParams, BrakeParams, BrakeState, WheelParams,
};
use std::hint::black_box;
use std::time::Instant;

fn per_call_ns(n: usize, mut f: impl FnMut(usize) -> f64) -> f64 {
    let start = Instant::now();
    let mut acc = 0.0;
    for i in 0..n {
        acc += f(i);
    }
    black_box(acc);
    start.elapsed().as_secs_f64() * 1e9 / n as f64
}

fn main() {
    let brake = BrakeParams::reference_main();
    let wheel = WheelParams::reference_main();
    let n = 5_000_000;
    let ns = per_call_ns(n, |i| {
        let p = black_box(1.0e6 + i as f64);
        let s = BrakeState {
            pressure_pa: p,
            pressure_rate_pa_s: 0.0,
        };
        let d = pressure_derivative(&brake, &s, black_box(6.4e6));
        let c = brake_torque_nm(&brake, p);
        d.pressure_pa + wheel_acceleration(&wheel, black_box(190.0), black_box(1800.0), c, 95.0)
    });
    println!("brake + wheel derivative (one RK4 stage): {ns:.1} ns");

    let mut abs = Antiskid::new(AntiskidParams::reference()).unwrap();
    let ns = per_call_ns(1_000_000, |i| {
        let input = AntiskidInput {
            time_s: i as f64 * 1e-3,
            wheel_speed_rad_s: black_box(190.0),
            pair_wheel_speed_rad_s: 200.0,
            ground_speed_m_s: 50.0,
            brakes_on: true,
            demand_pa: 20.7e6,
            slip_offset: 0.0,
            differential_active: false,
        };
        abs.update(&input, 1e-3).pressure_command_pa
    });
    println!("antiskid update (one 1 ms sample): {ns:.1} ns");

    for (name, curve) in [
        ("dry", MagicFormulaCurve::thesis_dry()),
        ("wet", MagicFormulaCurve::thesis_wet()),
    ] {
        let p = RigParams::reference();
        let start = Instant::now();
        let run = rig::run(&p, |s, _| curve.friction(s)).unwrap();
        let wall = start.elapsed().as_secs_f64();
        let steps = run.stop_time_s / p.step_s;
        println!(
            "rig stop 50 → 1 m/s, {name}: {:.2} s simulated, {steps:.0} RK4 steps in {:.0} ms \
             ({:.0} ns/step, {:.0}× real time)",
            run.stop_time_s,
            wall * 1e3,
            wall * 1e9 / steps,
            run.stop_time_s / wall
        );
    }
}
