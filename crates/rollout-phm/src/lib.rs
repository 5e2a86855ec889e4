//! `rollout-phm`: On-board PHM tire-wear estimation and Remaining Useful Life prognostics.
//!
//! (Being built: see the crate's issue.)
