//! `rollout-control`: Ground directional control laws: nested loops, allocation, actuators, failures and stand-by reconfiguration.
//!
//! (Being built: see the crate's issue.)
