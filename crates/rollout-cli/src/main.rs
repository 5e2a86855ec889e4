//! The `rollout` command-line program: argument parsing, progress bars, files and plots.
//!
//! Every subcommand lives in its own module under `cli/`; the physics they call is library
//! code. Exit codes: 0 success, 1 the simulation or computation failed (e.g. a numerical
//! blow-up), 2 bad input (arguments, scenario or parameter values), 3 an output file could not
//! be written.

mod cli;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

/// Landing roll-out simulation of a light business jet: directional control and tire health.
#[derive(Debug, Parser)]
#[command(name = "rollout", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Simulate one landing roll-out (the embedded default scenario without a file).
    Run(cli::run::Args),
    /// Print the default scenario or check a scenario file.
    Scenario(cli::scenario::Args),
    /// Run a simulation campaign (tables, CSV, Markdown and SVG figures).
    Campaign(cli::campaign::Args),
    /// Simulate a jet life of landings and estimate the tires' Remaining Useful Life.
    Life(cli::life::Args),
    /// Tire-force curves (thesis comparisons) or one force evaluation.
    Tire(cli::tire::Args),
    /// Landing-gear static equilibrium and drop tests.
    Gear(cli::gear::Args),
    /// Single-wheel braking rig with antiskid.
    Brakes(cli::brakes::Args),
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run(args) => cli::run::run(args),
        Command::Scenario(args) => cli::scenario::run(args),
        Command::Campaign(args) => cli::campaign::run(args),
        Command::Life(args) => cli::life::run(args),
        Command::Tire(args) => cli::tire::run(args),
        Command::Gear(args) => cli::gear::run(args),
        Command::Brakes(args) => cli::brakes::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(err) if err.is_closed_pipe() => ExitCode::SUCCESS,
        Err(err) => {
            eprintln!("error: {}", err.message);
            ExitCode::from(err.code as u8)
        }
    }
}
