//! The tire heat and wear campaign C5 (being built under issue 8).

use super::Context;
use crate::cli::CliError;

/// C5: tire heat and wear per scenario.
pub fn wear(ctx: &Context) -> Result<(), CliError> {
    Err(CliError::failed(format!(
        "campaign `wear` is not built yet (issue 8); it will write to {}",
        ctx.campaign_dir("wear").display()
    )))
}
