//! End-to-end tests of `rollout scenario`.
