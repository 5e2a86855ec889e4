//! scratch
use rollout_sim::calibration::*;
use rollout_sim::NoseWheelMode;
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let set: ModelSet = args[0].parse().unwrap();
    let mut c = set.calibration();
    let mut v = c.values();
    for a in &args[1..] {
        if a == "caster" { c.nose_wheel = NoseWheelMode::FreeCaster; continue; }
        let (k, x) = a.split_once('=').unwrap();
        let i = RANGES.iter().position(|r| r.name == k).unwrap();
        v[i] = x.parse().unwrap();
    }
    let c = c.with_values(v);
    let t = std::time::Instant::now();
    let e = evaluate(&c, set, &|| {});
    for (t, r) in TABLE_3_1_DRY_BUMP.iter().zip(&e.fit_runs) {
        let s = r.summary.as_ref().unwrap();
        let [a, b, p, q] = residuals(t, s);
        println!("{:7} yaw {:6.3} ({:+4.0}%) lat {:6.3} ({:+4.0}%) path {:7.1} ({:+4.0}%) time {:5.1} ({:+4.0}%) {}", t.config, s.max_yaw_deg, a*100., s.max_lateral_m, b*100., s.path_m, p*100., s.time_s, q*100., s.outcome.name());
    }
    for r in &e.constraint_runs {
        let s = r.summary.as_ref().unwrap();
        println!("  {:>4} {:>9} {:7} yaw {:6.2} lat {:6.2} path {:5.0} t {:5.1} {} {:?}", r.condition.runway.name(), r.condition.gust.name(), r.config.name(), s.max_yaw_deg, s.max_lateral_m, s.path_m, s.time_s, s.outcome.name(), s.outcome_detail.quantity);
    }
    println!("fit {:.3} cost {:.3} violations {} ({:.1} s)", e.fit_cost, e.cost(), e.violations.len(), t.elapsed().as_secs_f64());
}
