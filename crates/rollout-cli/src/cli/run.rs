//! `rollout run [SCENARIO.ron] [--out DIR] [--json]`: simulate one landing roll-out (the
//! embedded default scenario without a file), print the summary and the event log, and write
//! the time history (CSV), the summary (JSON), the event log, the scenario used and the plots
//! (SVG; with the tread model on, the per-tire tread temperature, heat flux, worn volume and
//! wear rate too, as in the history's columns) into DIR. Nothing is written when the scenario is invalid or the run fails.

use super::output::{pretty_json, OutputDir, Provenance, WithProvenance};
use super::plot::{panels_svg, LineChart, Series};
use super::table::Table;
use super::CliError;
use crate::cli::stdout::{out, outln};
use rollout::sim::{
    simulate, IntegrationMethod, RunOutput, Sample, Scenario, SimError, CM3_PER_M3,
};
use std::path::{Path, PathBuf};

/// Arguments of `rollout run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Scenario file (RON); without it the embedded default (`rollout scenario default`).
    pub scenario: Option<PathBuf>,
    /// Output folder.
    #[arg(long, default_value = "out/run")]
    pub out: PathBuf,
    /// Print the summary metrics as one JSON object on stdout (instead of the table).
    #[arg(long)]
    pub json: bool,
    /// Integration mode, overriding the scenario's `integrator.method` (docs/integration.md).
    #[arg(long, value_enum)]
    pub integrator: Option<Integrator>,
}

/// The `--integrator` choice.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Integrator {
    /// Fixed-step RK4 at the scenario's step (1e-4 s), the reference.
    Reference,
    /// The fast mode: Heun–Euler 2(1) with error-controlled sub-steps per controller period (much faster: docs/integration.md).
    Fast,
}

impl Integrator {
    /// The scenario setting this choice selects.
    pub fn method(self) -> IntegrationMethod {
        match self {
            Self::Reference => IntegrationMethod::Rk4,
            Self::Fast => IntegrationMethod::Fast,
        }
    }
}

/// Reads and validates a scenario file (exit code 2 on any problem with it).
pub fn load_scenario(path: &Path) -> Result<Scenario, CliError> {
    let text = super::input::read_input(path, "scenario")?;
    Scenario::from_ron(&text).map_err(|e| CliError::input(format!("{}: {e}", path.display())))
}

/// Runs `rollout run`.
pub fn run(args: Args) -> Result<(), CliError> {
    let scenario = match &args.scenario {
        Some(path) => load_scenario(path)?,
        None => Scenario::default_scenario(),
    };
    let scenario = match args.integrator {
        Some(choice) => scenario.with_integrator(choice.method()),
        None => scenario,
    };
    // The staging folder exists from the start, so an output folder that cannot be created
    // fails before the simulation; an interrupted or failed run removes it.
    let mut dir = OutputDir::create(&args.out)?;
    let out = simulate(&scenario).map_err(|e| match e {
        SimError::Scenario(e) => CliError::input(e),
        other => CliError::failed(other),
    })?;

    // The scenario as run, written beside the outputs; its hash identifies the run (nothing
    // in a roll-out is random, so there is no seed).
    let scenario_ron = scenario.to_ron();
    let summary = WithProvenance {
        body: &out.summary,
        provenance: Provenance::of_text(&scenario_ron, None),
    };
    dir.write(
        "time_history.csv",
        history_csv(&out.history, scenario.tread.enabled),
    )?;
    dir.write("summary.json", format!("{}\n", pretty_json(&summary)?))?;
    dir.write("events.txt", event_log(&out))?;
    dir.write("scenario.ron", scenario_ron)?;
    for (name, svg) in plots(
        &out,
        scenario.metrics.corridor_half_width_m,
        scenario.tread.enabled,
    )? {
        dir.write(name, svg)?;
    }
    let written = dir.commit()?;

    if args.json {
        let line = serde_json::to_string(&summary)
            .map_err(|e| CliError::failed(format!("summary: {e}")))?;
        outln!("{line}")?;
    } else {
        outln!("{}", summary_table(&out).to_text())?;
        outln!("Events")?;
        out!("{}", event_log(&out))?;
        outln!("\nWrote {} files to {}", written.len(), args.out.display())?;
    }
    Ok(())
}

fn summary_table(out: &RunOutput) -> Table {
    let s = &out.summary;
    let mut t = Table::new(["metric", "value", "unit"]);
    let opt = |v: Option<f64>| v.map_or_else(|| "-".to_owned(), |v| format!("{v:.3}"));
    let rows: Vec<(&str, String, &str)> = vec![
        ("scenario", s.scenario.clone(), ""),
        ("max yaw angle |ψ|", format!("{:.3}", s.max_yaw_deg), "deg"),
        (
            "max lateral displacement |y|",
            format!("{:.3}", s.max_lateral_m),
            "m",
        ),
        ("path (x at stop)", format!("{:.1}", s.path_m), "m"),
        ("time", format!("{:.2}", s.time_s), "s"),
        ("stop reason", format!("{:?}", s.stop_reason), ""),
        (
            "locked-wheel time left / right",
            format!(
                "{:.3} / {:.3}",
                s.locked_wheel_time_s.left, s.locked_wheel_time_s.right
            ),
            "s",
        ),
        (
            "corridor excursion",
            format!(
                "{} (half-width {} m)",
                if s.corridor_excursion { "yes" } else { "no" },
                s.corridor_half_width_m
            ),
            "",
        ),
        (
            "peak yaw moment: rudder",
            format!("{:.0}", s.peak_yaw_moment.rudder_nm),
            "N·m",
        ),
        (
            "peak yaw moment: steering",
            format!("{:.0}", s.peak_yaw_moment.steering_nm),
            "N·m",
        ),
        (
            "peak yaw moment: differential brakes",
            format!("{:.0}", s.peak_yaw_moment.differential_brakes_nm),
            "N·m",
        ),
        (
            "peak yaw moment: passive brakes",
            format!("{:.0}", s.peak_yaw_moment.passive_brakes_nm),
            "N·m",
        ),
        (
            "peak M_S / M_S,max",
            format!("{:.3}", s.peak_nondimensional_yaw_moment.steering),
            "-",
        ),
        (
            "peak M_DB / M_DB,max",
            format!(
                "{:.3}",
                s.peak_nondimensional_yaw_moment.differential_brakes
            ),
            "-",
        ),
        (
            "peak |δr| / δr,max",
            format!("{:.3}", s.peak_nondimensional_yaw_moment.rudder),
            "-",
        ),
        (
            "mean braking slip left / right",
            format!(
                "{:.4} / {:.4}",
                s.mean_braking_slip.left, s.mean_braking_slip.right
            ),
            "-",
        ),
        ("steering failure", opt(s.failure_time_s), "s"),
        ("stand-by activation", opt(s.standby_activation_time_s), "s"),
        (
            "brake energy",
            format!("{:.2}", s.work.brakes_j / 1e6),
            "MJ",
        ),
    ];
    for (a, b, c) in rows {
        t.push([a.to_owned(), b, c.to_owned()]);
    }
    // Tread heat and wear per tire (when the scenario's tread model is on).
    if let Some(tires) = &s.tires {
        for (name, w) in tires.named() {
            t.push([
                format!("{name} tire: worn volume / peak surface temperature / flat spot"),
                format!(
                    "{:.3} / {:.1} (at {:.3} s) / {:.4}",
                    w.worn_volume_m3 * CM3_PER_M3,
                    w.peak_surface_temp_c,
                    w.peak_surface_time_s,
                    w.flat_spot_depth_m * 1e3
                ),
                "cm³ / °C / mm".to_owned(),
            ]);
        }
    }
    t
}

fn event_log(out: &RunOutput) -> String {
    out.events.iter().map(|e| format!("{e}\n")).collect()
}

/// The time history as CSV; the tread model's columns only when it is on (`tread`).
fn history_csv(history: &[Sample], tread: bool) -> String {
    let mut s = Sample::columns(tread).join(",");
    s.push('\n');
    for row in history {
        let cells: Vec<String> = row
            .values_for(tread)
            .iter()
            .map(|v| format!("{v}"))
            .collect();
        s.push_str(&cells.join(","));
        s.push('\n');
    }
    s
}

fn series(
    history: &[Sample],
    x: impl Fn(&Sample) -> f64,
    y: impl Fn(&Sample) -> f64,
) -> Vec<(f64, f64)> {
    history.iter().map(|s| (x(s), y(s))).collect()
}

/// The run's plots; the tread model's (temperatures, heat flux, worn volume, wear rate) only
/// when it is on (`tread`).
fn plots(
    out: &RunOutput,
    corridor_m: f64,
    tread: bool,
) -> Result<Vec<(&'static str, String)>, CliError> {
    let h = &out.history;
    let t = |s: &Sample| s.time_s;
    let x_end = h.last().map_or(1.0, |s| s.x_m.max(1.0));
    let trajectory = LineChart::new(
        "Trajectory",
        "x along the runway [m]",
        "lateral offset y [m]",
    )
    .with(Series::line("CG path", series(h, |s| s.x_m, |s| s.y_m)))
    .with(Series::dashed("corridor", vec![(0.0, corridor_m), (x_end, corridor_m)]).with_color(6))
    .with(Series::dashed("", vec![(0.0, -corridor_m), (x_end, -corridor_m)]).with_color(6));
    let yaw = LineChart::new("Yaw angle", "time [s]", "ψ [deg]")
        .with(Series::line("yaw angle ψ", series(h, t, |s| s.yaw_deg)));
    let a = &out.summary.authority;
    let v_max = h
        .iter()
        .map(|s| s.longitudinal_speed_m_s)
        .fold(1.0, f64::max);
    let rudder_line: Vec<(f64, f64)> = (0..=50)
        .map(|i| {
            let v = v_max * i as f64 / 50.0;
            (v, a.rudder_at_touchdown_nm * (v / v_max).powi(2))
        })
        .collect();
    let moments = LineChart::new(
        "Yaw moment per command axis",
        "longitudinal speed [m/s]",
        "|yaw moment| [N·m]",
    )
    .with(
        Series::line(
            "rudder",
            series(
                h,
                |s| s.longitudinal_speed_m_s,
                |s| s.yaw_moment_rudder_nm.abs(),
            ),
        )
        .with_color(0),
    )
    .with(
        Series::line(
            "steering",
            series(
                h,
                |s| s.longitudinal_speed_m_s,
                |s| s.yaw_moment_steering_nm.abs(),
            ),
        )
        .with_color(1),
    )
    .with(
        Series::line(
            "differential brakes",
            series(
                h,
                |s| s.longitudinal_speed_m_s,
                |s| s.yaw_moment_differential_brakes_nm.abs(),
            ),
        )
        .with_color(2),
    )
    .with(
        Series::line(
            "passive brakes",
            series(
                h,
                |s| s.longitudinal_speed_m_s,
                |s| s.yaw_moment_passive_brakes_nm.abs(),
            ),
        )
        .with_color(3),
    )
    .with(Series::dashed("rudder authority", rudder_line).with_color(0))
    .with(
        Series::dashed(
            "steering authority",
            vec![(0.0, a.steering_nm), (v_max, a.steering_nm)],
        )
        .with_color(1),
    )
    .with(
        Series::dashed(
            "diff. brake authority",
            vec![
                (0.0, a.differential_brakes_nm),
                (v_max, a.differential_brakes_nm),
            ],
        )
        .with_color(2),
    );
    let slips = LineChart::new("Main-wheel slip ratios", "time [s]", "slip ratio λ [-]")
        .with(Series::line("left", series(h, t, |s| s.slip_left)))
        .with(Series::line("right", series(h, t, |s| s.slip_right)))
        .with(Series::dashed("left target", series(h, t, |s| s.slip_target_left)).with_color(0))
        .with(Series::dashed("right target", series(h, t, |s| s.slip_target_right)).with_color(1))
        .y_range(-0.1, 1.05);
    let pressures = LineChart::new("Brake pressures", "time [s]", "pressure [MPa]")
        .with(Series::line(
            "left",
            series(h, t, |s| s.pressure_left_pa / 1e6),
        ))
        .with(Series::line(
            "right",
            series(h, t, |s| s.pressure_right_pa / 1e6),
        ));
    let loads = LineChart::new("Tire normal loads", "time [s]", "normal load [kN]")
        .with(Series::line("nose", series(h, t, |s| s.load_nose_n / 1e3)))
        .with(Series::line(
            "left main",
            series(h, t, |s| s.load_left_n / 1e3),
        ))
        .with(Series::line(
            "right main",
            series(h, t, |s| s.load_right_n / 1e3),
        ));
    let steering = LineChart::new("Nose-wheel steering", "time [s]", "angle [deg]")
        .with(Series::line(
            "steering angle δn",
            series(h, t, |s| s.steering_deg),
        ))
        .with(Series::dashed(
            "command",
            series(h, t, |s| s.steering_command_deg),
        ));
    let per_tire = |title: &str, y_label: &str, f: [fn(&Sample) -> f64; 3]| {
        ["nose", "left main", "right main"].iter().zip(f).fold(
            LineChart::new(title, "time [s]", y_label),
            |chart, (name, f)| chart.with(Series::line(*name, series(h, t, f))),
        )
    };
    let temperatures = per_tire(
        "Tread surface temperature",
        "temperature [°C]",
        [
            |s| s.tread_temp_nose_c,
            |s| s.tread_temp_left_c,
            |s| s.tread_temp_right_c,
        ],
    );
    let heat_flux = per_tire(
        "Heat flux into the tread",
        "heat flux [kW/m²]",
        [
            |s| s.heat_flux_nose_w_m2 / 1e3,
            |s| s.heat_flux_left_w_m2 / 1e3,
            |s| s.heat_flux_right_w_m2 / 1e3,
        ],
    );
    let worn = per_tire(
        "Worn tread volume",
        "worn volume [cm³]",
        [
            |s| s.worn_volume_nose_cm3,
            |s| s.worn_volume_left_cm3,
            |s| s.worn_volume_right_cm3,
        ],
    );
    let wear_rate = per_tire(
        "Tread wear rate",
        "wear rate [cm³/s]",
        [
            |s| s.wear_rate_nose_cm3_s,
            |s| s.wear_rate_left_cm3_s,
            |s| s.wear_rate_right_cm3_s,
        ],
    );
    let mut plots = vec![
        ("trajectory.svg", trajectory.to_svg()?),
        ("yaw.svg", yaw.to_svg()?),
        ("yaw_moments.svg", moments.to_svg()?),
        ("slip_ratios.svg", slips.to_svg()?),
        ("brake_pressures.svg", pressures.to_svg()?),
        ("normal_loads.svg", loads.to_svg()?),
        ("steering.svg", steering.to_svg()?),
        (
            "overview.svg",
            panels_svg(&[yaw, slips, pressures, loads], 2)?,
        ),
    ];
    if tread {
        plots.extend([
            ("tread_temperatures.svg", temperatures.to_svg()?),
            ("heat_flux.svg", heat_flux.to_svg()?),
            ("worn_volume.svg", worn.to_svg()?),
            ("wear_rate.svg", wear_rate.to_svg()?),
        ]);
    }
    Ok(plots)
}
