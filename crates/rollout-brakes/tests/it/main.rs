//! Integration tests of `rollout-brakes` (one test binary per crate).

mod hydraulics;
mod validation;
mod wheel;
