//! Integration tests of `rollout-phm` (one test binary per crate).

mod bad_input;
mod estimator;
mod filter;
mod life;
mod limits;
mod metrics;
mod properties;
