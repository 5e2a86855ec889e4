//! Integration tests of `rollout-control` (one test binary per crate).
