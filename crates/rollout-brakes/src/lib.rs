//! `rollout-brakes`: Hydraulic brakes, wheel spin dynamics and slip-ratio antiskid, with a single-wheel braking rig.
//!
//! (Being built: see the crate's issue.)
