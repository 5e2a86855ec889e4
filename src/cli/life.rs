//! `rollout life` (being built under issue 9).

use super::CliError;

/// Arguments of `rollout life`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `rollout life`.
pub fn run(_args: Args) -> Result<(), CliError> {
    Err(CliError::failed(
        "`rollout life` is not built yet (issue 9)",
    ))
}
