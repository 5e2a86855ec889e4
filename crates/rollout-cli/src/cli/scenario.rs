//! `rollout scenario default` prints the embedded default scenario as RON (round-trippable:
//! edit it and pass it to `rollout run`); `rollout scenario check FILE` validates a file.

use super::run::load_scenario;
use super::CliError;
use crate::cli::stdout::{out, outln};
use rollout::sim::Scenario;
use std::path::PathBuf;

/// Arguments of `rollout scenario`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// What to do.
    #[command(subcommand)]
    pub action: Action,
}

/// `rollout scenario` actions.
#[derive(Debug, clap::Subcommand)]
pub enum Action {
    /// Print the embedded default scenario as RON.
    Default,
    /// Validate a scenario file (exit 0 if valid, 2 with the offending field if not).
    Check {
        /// Scenario file (RON).
        file: PathBuf,
    },
}

/// Runs `rollout scenario`.
pub fn run(args: Args) -> Result<(), CliError> {
    match args.action {
        Action::Default => {
            out!("{}", Scenario::default_scenario().to_ron())?;
            outln!()?;
            Ok(())
        }
        Action::Check { file } => {
            let s = load_scenario(&file)?;
            outln!("{}: valid scenario `{}`", file.display(), s.name)?;
            Ok(())
        }
    }
}
