//! `rollout-sim`: 6-DOF landing roll-out simulator composing the rollout crates, with scenarios and campaigns.
//!
//! (Being built: see the crate's issue.)
