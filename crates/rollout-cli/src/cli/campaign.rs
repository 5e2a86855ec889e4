//! `rollout campaign <name>`: runs one of the simulation campaigns of docs/campaigns.md (or all of
//! them), in parallel, with a progress bar on stderr; prints each campaign's table and writes
//! it (CSV and Markdown) with its SVG figures into `<out>/<campaign>/`.

mod directional;
mod prognostics;
mod wear;

use super::run::Integrator;
use super::CliError;
use clap::ValueEnum;
use rollout::sim::{IntegrationMethod, Scenario};
use std::path::PathBuf;

/// The campaigns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Which {
    /// C1: yaw moment of each command axis against speed, with the authority lines.
    Authority,
    /// C2: single and combined command axes in the four conditions (thesis Table 3.1).
    Commands,
    /// C3: steering-jam transients against the stand-by latency (thesis Tables 3.2, 3.3).
    Latency,
    /// C4: the largest admissible stand-by latency, by bisection.
    LatencyRequirement,
    /// C5: tire heat and wear per scenario.
    Wear,
    /// C6: the on-board PHM estimate against the physical simulation.
    Phm,
    /// C7: remaining useful life over a jet life.
    Life,
    /// Every campaign above, in that order.
    All,
}

/// Arguments of `rollout campaign`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which campaign to run.
    #[arg(value_enum)]
    pub campaign: Which,
    /// Output folder; each campaign writes into a subfolder named after it.
    #[arg(long, default_value = "out/campaign")]
    pub out: PathBuf,
    /// Worker threads (default: all cores; at most 4 per core). Results are identical for any
    /// thread count.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Integration mode of every run: the fast mode (default; agrees with the reference within
    /// the tolerances of docs/integration.md) or the RK4 reference.
    #[arg(long, value_enum, default_value = "fast")]
    pub integrator: Integrator,
}

/// What every campaign runner receives.
#[derive(Debug, Clone)]
pub struct Context {
    /// Root output folder (`<out>`); a campaign writes into `<out>/<campaign>/`.
    pub out: PathBuf,
    /// Integration mode of every run.
    pub integrator: IntegrationMethod,
}

impl Context {
    /// The folder campaign `name` writes into.
    pub fn campaign_dir(&self, name: &str) -> PathBuf {
        self.out.join(name)
    }

    /// The scenario every campaign starts from: the calibrated default with the chosen
    /// integration mode.
    pub fn base_scenario(&self) -> Scenario {
        Scenario::default_scenario().with_integrator(self.integrator)
    }
}

/// Runs `rollout campaign`.
pub fn run(args: Args) -> Result<(), CliError> {
    if let Some(n) = args.threads {
        super::input::check_threads(n)?;
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .map_err(|e| CliError::failed(format!("cannot start {n} worker threads: {e}")))?;
    }
    let ctx = Context {
        out: args.out,
        integrator: args.integrator.method(),
    };
    let order: &[Which] = match args.campaign {
        Which::All => &[
            Which::Authority,
            Which::Commands,
            Which::Latency,
            Which::LatencyRequirement,
            Which::Wear,
            Which::Phm,
            Which::Life,
        ],
        one => std::slice::from_ref(match one {
            Which::Authority => &Which::Authority,
            Which::Commands => &Which::Commands,
            Which::Latency => &Which::Latency,
            Which::LatencyRequirement => &Which::LatencyRequirement,
            Which::Wear => &Which::Wear,
            Which::Phm => &Which::Phm,
            Which::Life => &Which::Life,
            Which::All => unreachable!("handled above"),
        }),
    };
    for which in order {
        match which {
            Which::Authority => directional::authority(&ctx)?,
            Which::Commands => directional::commands(&ctx)?,
            Which::Latency => directional::latency(&ctx)?,
            Which::LatencyRequirement => directional::latency_requirement(&ctx)?,
            Which::Wear => wear::wear(&ctx)?,
            Which::Phm => prognostics::phm(&ctx)?,
            Which::Life => prognostics::life(&ctx)?,
            Which::All => {}
        }
    }
    Ok(())
}
