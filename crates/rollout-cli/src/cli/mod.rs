//! The subcommands of the `rollout` binary, and what they share: errors with exit codes,
//! atomic output folders, tables and SVG charts.
//!
//! Each subcommand module exposes `Args` (clap) and `run(Args) -> Result<(), CliError>`.

pub mod args;
pub mod data;
pub mod error;
pub mod input;
pub mod interrupt;
pub mod output;
pub mod plot;
pub mod progress;
pub mod table;

pub mod brakes;
pub mod campaign;
pub mod gear;
pub mod life;
pub mod run;
pub mod scenario;
pub mod stdout;
pub mod tire;

pub use error::CliError;
