//! Integration tests of `rollout-sim` (one test binary per crate).
