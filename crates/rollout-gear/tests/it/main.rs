//! Integration tests of `rollout-gear` (one test binary per crate).
