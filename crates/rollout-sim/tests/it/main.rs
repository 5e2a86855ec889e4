//! Integration tests of `rollout-sim` (one test binary per crate).

mod aero;
mod gust;
mod integrator;
mod rigid_body;
