//! `rollout scenario` (being built under issue 6).

use super::CliError;

/// Arguments of `rollout scenario`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout scenario`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout scenario` is not built yet (issue 6)",
    ))
}
