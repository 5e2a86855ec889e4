//! `rollout campaign` (being built under issue 7).

use super::CliError;

/// Arguments of `rollout campaign`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout campaign`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout campaign` is not built yet (issue 7)",
    ))
}
