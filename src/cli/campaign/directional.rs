//! The directional-control campaigns C1–C4 (being built under issue 7).

use super::Context;
use crate::cli::CliError;

/// C1: command-axis authority.
pub fn authority(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `authority` is not built yet (issue 7); it will write to {}",
        ctx.campaign_dir("authority").display()
    )))
}

/// C2: single command axes.
pub fn commands(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `commands` is not built yet (issue 7); it will write to {}",
        ctx.campaign_dir("commands").display()
    )))
}

/// C3: failure transients against latency.
pub fn latency(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `latency` is not built yet (issue 7); it will write to {}",
        ctx.campaign_dir("latency").display()
    )))
}

/// C4: the latency requirement.
pub fn latency_requirement(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `latency-requirement` is not built yet (issue 7); it will write to {}",
        ctx.campaign_dir("latency-requirement").display()
    )))
}
