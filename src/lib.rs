//! `rollout`: landing roll-out simulation of a light business jet, from touchdown to taxi speed.
//!
//! This is the front door of the workspace: a thin facade that re-exports the focused crates
//! under short names, so a user can depend on `rollout` alone, plus the compositions that span
//! several crates (the jet life: simulator + PHM). The focused crates can also be used on
//! their own — `rollout-tire` in someone else's vehicle simulator, for instance — and pull in
//! nothing but `serde` and `thiserror`.
//!
//! | module | crate | what it models |
//! |---|---|---|
//! | [`tire`] | `rollout-tire` | tire-force models behind the swappable `TireModel` trait |
//! | [`gear`] | `rollout-gear` | oleo-pneumatic shock absorber, tire vertical spring, gear leg |
//! | [`brakes`] | `rollout-brakes` | hydraulic brakes, wheel spin, antiskid, single-wheel rig |
//! | [`control`] | `rollout-control` | directional control laws, actuators, failures, stand-by |
//! | [`wear`] | `rollout-wear` | tread heating and Archard wear |
//! | [`phm`] | `rollout-phm` | on-board wear estimation and Remaining Useful Life |
//! | [`sim`] | `rollout-sim` | the 6-DOF aircraft roll-out that composes them, and campaigns |
//!
//! Only the `rollout` binary does file I/O; everything here is pure library code.

pub mod life;

pub use rollout_brakes as brakes;
pub use rollout_control as control;
pub use rollout_gear as gear;
pub use rollout_phm as phm;
pub use rollout_sim as sim;
pub use rollout_tire as tire;
pub use rollout_wear as wear;
