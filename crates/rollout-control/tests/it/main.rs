//! Integration tests of `rollout-control` (one test binary per crate).

mod actuators;
mod closed_loop;
mod common;
mod failures;
mod limits;
mod properties;
mod schedule;
mod symmetry;
mod validation;
