//! Calibration search against thesis Table 3.1 (dry runway, bump gust).
use rollout_sim::calibration::{cost, residuals, RANGES, TABLE_3_1_DRY_BUMP};
use rollout_sim::campaign::directional::{commands_in, Condition};
use rollout_sim::{Calibration, NoseWheelMode, Scenario};
use std::time::Instant;

fn eval(c: &Calibration, print: bool) -> f64 {
    let mut base = Scenario::default_scenario();
    c.apply(&mut base);
    let runs = commands_in(&base, Condition::CALIBRATION, &|| {}).unwrap();
    let mut total = 0.0;
    for (r, t) in runs.iter().zip(TABLE_3_1_DRY_BUMP.iter()) {
        let s = &r.summary;
        total += cost(t, s);
        if print {
            let [a, b, p, q] = residuals(t, s);
            println!("{:7} yaw {:6.3} ({:+4.0}%) lat {:6.3} ({:+4.0}%) path {:7.1} ({:+4.0}%) time {:5.1} ({:+4.0}%) steer {:.2} db {:.2} lock {:.3} exit {:?}",
                r.config.name(), s.max_yaw_deg, a*100., s.max_lateral_m, b*100., s.path_m, p*100., s.time_s, q*100.,
                s.peak_nondimensional_yaw_moment.steering, s.peak_nondimensional_yaw_moment.differential_brakes, s.max_locked_wheel_time_s, s.corridor_exit_time_s);
        }
    }
    if print {
        println!("cost {total:.4}");
    }
    total
}

fn main() {
    let mut c = Calibration::reference();
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut v = c.values();
    for a in &args {
        if a == "caster" {
            c.nose_wheel = NoseWheelMode::FreeCaster;
            continue;
        }
        let (k, x) = a.split_once('=').unwrap();
        let i = RANGES.iter().position(|r| r.0 == k).unwrap();
        v[i] = x.parse().unwrap();
    }
    c = c.with_values(v);
    let t0 = Instant::now();
    eval(&c, true);
    println!("{:.1} s", t0.elapsed().as_secs_f64());
}
