//! `rollout gear` (being built under issue 3).

use super::CliError;

/// Arguments of `rollout gear`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout gear`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout gear` is not built yet (issue 3)",
    ))
}
