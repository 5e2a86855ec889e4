//! `rollout tire` (being built under issue 2).

use super::CliError;

/// Arguments of `rollout tire`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout tire`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout tire` is not built yet (issue 2)",
    ))
}
