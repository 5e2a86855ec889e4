//! `rollout-sim`: the 6-DOF landing roll-out simulator that composes the rollout crates.
//!
//! (Being assembled under issue 6: airframe, aerodynamics, gusts, thrust and the integrator
//! are in place; the composition with the gear, tire, brake and control crates follows.)

mod aero;
mod aircraft;
mod error;
mod events;
mod gust;
mod integrator;
mod rigid_body;
mod thrust;
mod vec3;

pub use aero::{aero_forces, rudder_authority_nm, AeroOutput};
pub use aircraft::{
    AeroCoefficients, AircraftParams, Environment, SEA_LEVEL_DENSITY_KG_M3, STANDARD_GRAVITY_M_S2,
};
pub use error::{ScenarioError, SimError};
pub use events::{Event, EventKind, MainWheel, StopReason};
pub use gust::{
    Gust, GustParams, GustSide, DERIVED_GUST_VELOCITY_M_S, GUST_LENGTH_M, GUST_ONSET_S,
};
pub use integrator::{
    rk4_step, steps_per_period, IntegrationMethod, IntegratorSettings, OdeState,
    CONTROLLER_RATE_HZ, REFERENCE_STEP_S,
};
pub use rigid_body::{rigid_body_derivative, Attitude, MassProperties, RigidBodyState};
pub use thrust::{thrust_n, ThrustLevel, ThrustSettings, MAX_STATIC_THRUST_N, THRUST_DECAY_TIME_S};
pub use vec3::Vec3;
