//! `rollout-tire`: Tire-force models (Magic Formula, nose cornering, Dugoff) behind one swappable TireModel trait.
//!
//! (Being built: see the crate's issue.)
