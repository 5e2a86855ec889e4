//! `rollout-brakes`: hydraulic brakes, wheel spin dynamics and slip-ratio antiskid, with a
//! single-wheel braking rig.
//!
//! # Architecture invariant
//!
//! This crate knows brake pressure dynamics, brake torque, the spin of a braked wheel with its
//! stiction at ω → 0, the antiskid controller and a quarter-aircraft braking rig. It must
//! never know which tire model supplies the friction curve: the rig takes the curve as a
//! caller-supplied closure, and the crate depends on no other `rollout-*` crate (only `serde`
//! and `thiserror`). Everything is a pure function of (parameters, state, input) or a
//! discrete controller with explicit state and explicit sample time; there is no clock, no
//! global and no I/O.
//!
//! # Models (MODEL.md §7.2–7.4)
//!
//! - [`hydraulics`]: `Ṗ = clamp((clamp(P_cmd, 0, P_max) − P)/τ_p, ±R)` with τ_p = 0.03 s,
//!   R = 60 MPa/s, P_max = 20.7 MPa (a second-order valve is an option), and the torque
//!   capacity `T_b = K_b·max(0, P − P_ret)`, K_b = 2.9e-4 N·m/Pa, P_ret = 0.3 MPa.
//! - [`wheel`]: `J·ω̇ = −Fx·Re − T_b − M_roll` on a rolling wheel, `max(0, ·)` on a stopped
//!   one, then `ω ← max(0, ω)` after each step: a brake holds a locked wheel, never spins it
//!   backwards, and nothing chatters.
//!
//! Sign conventions (docs/architecture.md): slip ratio `λ = (Vx − ω·Re)/Vx`, braking
//! positive; braking tire force `Fx < 0`; ground torque on the wheel `G = −Fx·Re`.
//!
//! # Integration contract
//!
//! [`BrakeState`] is `Copy` with `Add` and `Mul<f64>` so that a fixed-step integrator can form
//! `state + h·derivative`; [`pressure_derivative`] and [`wheel_acceleration`] are pure and safe
//! inside every RK4 stage. After each step call [`project_brake_state`] and
//! [`project_wheel_speed`].

mod error;
pub mod hydraulics;
pub mod wheel;

pub use error::BrakeError;
pub use hydraulics::{
    brake_torque_nm, pressure_derivative, project_brake_state, BrakeParams, BrakeState, ValveModel,
};
pub use wheel::{applied_brake_torque_nm, project_wheel_speed, wheel_acceleration, WheelParams};
