//! Simulation campaigns (CAMPAIGNS.md): the scenario sets, their parallel runs and their
//! result tables, as library code — the binary only prints and writes them.
//!
//! Runs are independent and executed with rayon; results are collected in scenario order, so
//! a campaign's table is identical whatever the number of threads.

pub mod directional;
pub mod wear;
