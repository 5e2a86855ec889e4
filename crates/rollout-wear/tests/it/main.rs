//! Integration tests of `rollout-wear` (one test binary per crate).

mod bounds;
mod common;
mod cooling;
mod errors;
mod health;
mod heat;
mod integration;
mod landing;
mod limits;
mod patch;
mod props;
mod spinup;
mod wear;
