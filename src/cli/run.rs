//! `rollout run` (being built under issue 6).

use super::CliError;

/// Arguments of `rollout run`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout run`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed("`rollout run` is not built yet (issue 6)"))
}
