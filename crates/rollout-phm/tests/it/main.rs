//! Integration tests of `rollout-phm` (one test binary per crate).
