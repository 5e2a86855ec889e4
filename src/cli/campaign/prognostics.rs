//! The prognostics campaigns C6 (PHM verification) and C7 (remaining useful life), being built
//! under issue 9.

use super::Context;
use crate::cli::CliError;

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
