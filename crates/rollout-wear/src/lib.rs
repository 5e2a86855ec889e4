//! `rollout-wear`: Tire tread thermal model and Archard wear driven by contact samples.
//!
//! (Being built: see the crate's issue.)
