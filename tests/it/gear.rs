//! End-to-end tests of `rollout gear`.
