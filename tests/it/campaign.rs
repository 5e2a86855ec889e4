//! End-to-end tests of `rollout campaign`.
