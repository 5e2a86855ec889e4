//! The directional-control campaigns C1–C4 (being built under issue 7).

use super::Context;
use crate::cli::CliError;

/// C1: command-axis authority.
pub fn authority(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(
        "campaign `authority` is not built yet (issue 7)",
    ))
}

/// C2: single command axes.
pub fn commands(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(
        "campaign `commands` is not built yet (issue 7)",
    ))
}

/// C3: failure transients against latency.
pub fn latency(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(
        "campaign `latency` is not built yet (issue 7)",
    ))
}

/// C4: the latency requirement.
pub fn latency_requirement(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(
        "campaign `latency-requirement` is not built yet (issue 7)",
    ))
}
