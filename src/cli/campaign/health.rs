//! The tire-health campaigns C5–C7 (being built under issues 8 and 9).

use super::Context;
use crate::cli::CliError;

/// C5: tire heat and wear per scenario.
pub fn wear(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `wear` is not built yet (issue 8); it will write to {}",
        ctx.campaign_dir("wear").display()
    )))
}

/// C6: PHM estimate against the physical simulation.
pub fn phm(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `phm` is not built yet (issue 9); it will write to {}",
        ctx.campaign_dir("phm").display()
    )))
}

/// C7: remaining useful life.
pub fn life(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `life` is not built yet (issue 9); it will write to {}",
        ctx.campaign_dir("life").display()
    )))
}
