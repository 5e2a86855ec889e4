//! `rollout-gear`: Landing gear: oleo-pneumatic shock absorber, tire vertical spring, gear leg, tripod track, gear walk.
//!
//! (Being built: see the crate's issue.)
