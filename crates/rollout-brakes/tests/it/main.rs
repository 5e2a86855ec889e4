//! Integration tests of `rollout-brakes` (one test binary per crate).
