//! Integration tests of `rollout-tire` (one test binary per crate).
