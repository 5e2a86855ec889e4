//! `rollout brakes` (being built under issue 4).

use super::CliError;

/// Arguments of `rollout brakes`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout brakes`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout brakes` is not built yet (issue 4)",
    ))
}
