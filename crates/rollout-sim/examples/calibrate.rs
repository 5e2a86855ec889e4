//! The calibration search against thesis Table 3.1, dry runway, bump gust (docs/campaigns.md):
//! coordinate descent over the calibration parameters inside their ranges
//! (`rollout_sim::calibration::RANGES`), each candidate evaluated by the five C2 runs of the
//! calibration condition, candidates run in parallel with rayon.
//!
//! ```text
//! cargo run --release -p rollout-sim --example calibrate            # evaluate the reference set
//! cargo run --release -p rollout-sim --example calibrate -- search  # run the search from it
//! cargo run --release -p rollout-sim --example calibrate -- search min_step=0.0625  # coarser
//! cargo run --release -p rollout-sim --example calibrate -- c_lift=0.9 caster   # one set
//! ```
//!
//! The cost is `calibration::cost` summed over the five configurations (squared relative
//! residuals; path weighted 4×, time 0.05×) plus a steep penalty on a path residual beyond
//! the ±5 % path tolerance and on yaw or lateral residuals beyond ±25 %. Parameters move on a normalised [0, 1] scale (logarithmic for the
//! multiplicative ones), with steps halving from 1/4 to 1/64.

use rollout_sim::calibration::{
    cost, residuals, LATERAL_TOLERANCE, PATH_TOLERANCE, RANGES, TABLE_3_1_DRY_BUMP,
};
use rollout_sim::campaign::directional::{scenario, AxisConfig, Condition, FailureCase};
use rollout_sim::campaign::par_map;
use rollout_sim::{simulate, Calibration, NoseWheelMode, Scenario, Summary};
use std::time::Instant;

/// Whether parameter `i` of `RANGES` moves on a logarithmic scale.
fn log_scale(i: usize) -> bool {
    RANGES[i].0.ends_with("_scale")
}

fn to_unit(i: usize, v: f64) -> f64 {
    let (_, lo, hi, _) = RANGES[i];
    if log_scale(i) {
        (v / lo).ln() / (hi / lo).ln()
    } else {
        (v - lo) / (hi - lo)
    }
}

fn from_unit(i: usize, u: f64) -> f64 {
    let (_, lo, hi, _) = RANGES[i];
    let u = u.clamp(0.0, 1.0);
    if log_scale(i) {
        lo * (hi / lo).powf(u)
    } else {
        lo + u * (hi - lo)
    }
}

/// The five calibration-condition summaries of each candidate set, all runs in parallel.
fn evaluate(sets: &[Calibration]) -> Vec<Vec<Summary>> {
    let jobs: Vec<(usize, AxisConfig)> = (0..sets.len())
        .flat_map(|i| AxisConfig::ALL.iter().map(move |&k| (i, k)))
        .collect();
    let runs = par_map(
        &jobs,
        |&(i, k)| {
            let mut base = Scenario::default_scenario();
            sets[i].apply(&mut base);
            let s = scenario(&base, Condition::CALIBRATION, k, FailureCase::None, false);
            simulate(&s).map(|o| o.summary)
        },
        &|| {},
    );
    let mut out = vec![Vec::new(); sets.len()];
    for ((i, _), r) in jobs.iter().zip(runs) {
        match r {
            Ok(s) => out[*i].push(s),
            Err(e) => eprintln!("candidate {i} failed: {e}"),
        }
    }
    out
}

/// Whether the path terms are left out of the cost (`nopath`: when the path target is
/// unreachable without giving up the lateral behaviour, see docs/validation.md).
static NO_PATH: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn total_cost(runs: &[Summary]) -> f64 {
    let no_path = NO_PATH.load(std::sync::atomic::Ordering::Relaxed);
    if runs.len() != TABLE_3_1_DRY_BUMP.len() {
        return f64::INFINITY;
    }
    TABLE_3_1_DRY_BUMP
        .iter()
        .zip(runs)
        .map(|(t, s)| {
            let [y, l, p, _] = residuals(t, s).map(f64::abs);
            let beyond = |r: f64, tol: f64| 100.0 * (r - tol).max(0.0).powi(2);
            let pr = residuals(t, s)[2];
            let path_terms = 4.0 * pr * pr + beyond(p, PATH_TOLERANCE);
            cost(t, s) - 4.0 * pr * pr
                + if no_path { 0.0 } else { path_terms }
                + beyond(y, LATERAL_TOLERANCE)
                + beyond(l, LATERAL_TOLERANCE)
        })
        .sum()
}

fn print(c: &Calibration, runs: &[Summary]) {
    println!("{c:?}");
    for (t, s) in TABLE_3_1_DRY_BUMP.iter().zip(runs) {
        let [a, b, p, q] = residuals(t, s);
        println!(
            "{:7} yaw {:6.3} ({:+4.0}%) lat {:6.3} ({:+4.0}%) path {:7.1} ({:+4.0}%) time {:5.1} ({:+4.0}%) steer {:.2} db {:.2} lock {:.3} exit {:?}",
            t.config, s.max_yaw_deg, a * 100., s.max_lateral_m, b * 100., s.path_m, p * 100.,
            s.time_s, q * 100., s.peak_nondimensional_yaw_moment.steering,
            s.peak_nondimensional_yaw_moment.differential_brakes, s.max_locked_wheel_time_s,
            s.corridor_exit_time_s
        );
    }
    println!("cost {:.4}", total_cost(runs));
}

fn search(start: Calibration, start_step: f64, min_step: f64, fixed: &[String]) -> Calibration {
    let t0 = Instant::now();
    let mut best = start;
    let mut best_runs = evaluate(std::slice::from_ref(&best)).remove(0);
    let mut best_cost = total_cost(&best_runs);
    print(&best, &best_runs);
    let mut step = start_step;
    while step >= min_step {
        let mut improved = false;
        for i in 0..RANGES.len() {
            if fixed.iter().any(|f| f == RANGES[i].0) {
                continue;
            }
            let v = best.values();
            let u = to_unit(i, v[i]);
            let candidates: Vec<Calibration> = [u - step, u + step]
                .iter()
                .filter(|&&x| (0.0..=1.0).contains(&x))
                .map(|&x| {
                    let mut w = v;
                    w[i] = from_unit(i, x);
                    best.with_values(w)
                })
                .collect();
            for (c, runs) in candidates.iter().zip(evaluate(&candidates)) {
                let k = total_cost(&runs);
                if k < best_cost {
                    best_cost = k;
                    best = c.clone();
                    best_runs = runs;
                    improved = true;
                    eprintln!("  better: {best:?}");
                }
            }
            eprintln!(
                "step {step:.4} {:>16} cost {best_cost:.4} ({:.0} s)",
                RANGES[i].0,
                t0.elapsed().as_secs_f64()
            );
        }
        if !improved {
            step *= 0.5;
        }
    }
    // The discrete choice: the other nose-wheel mode at the optimum.
    let mut other = best.clone();
    other.nose_wheel = match best.nose_wheel {
        NoseWheelMode::HeldStraight => NoseWheelMode::FreeCaster,
        NoseWheelMode::FreeCaster => NoseWheelMode::HeldStraight,
    };
    let other_runs = evaluate(std::slice::from_ref(&other)).remove(0);
    println!("--- other nose-wheel mode at the optimum:");
    print(&other, &other_runs);
    if total_cost(&other_runs) < best_cost {
        best = other;
        best_runs = other_runs;
    }
    println!("--- best ({:.0} s):", t0.elapsed().as_secs_f64());
    print(&best, &best_runs);
    best
}

fn main() {
    let mut c = Calibration::reference();
    let mut v = c.values();
    let mut do_search = false;
    let mut all_conditions = false;
    let mut min_step = 1.0 / 64.0;
    let mut start_step = 0.25;
    let mut fixed: Vec<String> = Vec::new();
    for a in std::env::args().skip(1) {
        match a.as_str() {
            "search" => do_search = true,
            "all" => all_conditions = true,
            "caster" => c.nose_wheel = NoseWheelMode::FreeCaster,
            "straight" => c.nose_wheel = NoseWheelMode::HeldStraight,
            "uncalibrated" => {
                c = Calibration::uncalibrated();
                v = c.values();
            }
            "nopath" => NO_PATH.store(true, std::sync::atomic::Ordering::Relaxed),
            _ if a.starts_with("fix=") => {
                fixed = a["fix=".len()..].split(',').map(str::to_owned).collect();
            }
            _ if a.starts_with("start_step=") => {
                start_step = a["start_step=".len()..].parse().unwrap_or(start_step);
            }
            _ if a.starts_with("min_step=") => {
                min_step = a["min_step=".len()..].parse().unwrap_or(min_step);
            }
            _ => {
                let Some((k, x)) = a.split_once('=') else {
                    eprintln!("unknown argument {a}");
                    std::process::exit(2);
                };
                let Some(i) = RANGES.iter().position(|r| r.0 == k) else {
                    eprintln!("unknown parameter {k}");
                    std::process::exit(2);
                };
                v[i] = x.parse().unwrap_or(v[i]);
            }
        }
    }
    c = c.with_values(v);
    if let Err(e) = c.validate() {
        eprintln!("{e}");
        std::process::exit(2);
    }
    if all_conditions {
        // The predictions: every condition's runs with this set (not part of the cost).
        let mut base = Scenario::default_scenario();
        c.apply(&mut base);
        let runs = rollout_sim::campaign::directional::commands(&base, &|| {}).unwrap_or_default();
        for r in &runs {
            let s = &r.summary;
            println!(
                "{:>4} {:>9} {:7} yaw {:8.2} lat {:8.2} path {:6.0} time {:5.1} lock {:5.2} exit {:?}",
                r.condition.runway.name(), r.condition.gust.name(), r.config.name(),
                s.max_yaw_deg, s.max_lateral_m, s.path_m, s.time_s, s.max_locked_wheel_time_s,
                s.corridor_exit_time_s
            );
        }
    }
    if do_search {
        search(c, start_step, min_step, &fixed);
    } else {
        let t0 = Instant::now();
        let runs = evaluate(std::slice::from_ref(&c)).remove(0);
        print(&c, &runs);
        println!("{:.1} s", t0.elapsed().as_secs_f64());
    }
}
