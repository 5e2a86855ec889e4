//! Integration tests of `rollout-wear` (one test binary per crate).
