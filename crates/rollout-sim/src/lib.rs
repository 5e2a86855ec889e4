//! `rollout-sim`: the 6-DOF landing roll-out simulator that composes the rollout crates.
//!
//! (Being assembled under issue 6: airframe, aerodynamics, gusts, thrust and the integrator
//! are in place; the composition with the gear, tire, brake and control crates follows.)

mod aero;
mod aircraft;
pub mod campaign;
mod error;
mod events;
mod gust;
mod integrator;
mod metrics;
mod model;
mod recorder;
mod rigid_body;
mod scenario;
mod sim;
mod state;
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
pub use metrics::{Authorities, AxisMoments, AxisRatios, PerWheel, Summary, Work};
pub use model::{ContactOutput, HeldCommands, ModelOutputs, Vehicle};
pub use recorder::{HistoryRecorder, NoObserver, Observer, Sample};
pub use rigid_body::{rigid_body_derivative, Attitude, MassProperties, RigidBodyState};
pub use scenario::{
    BrakeSystem, BrakingSettings, ControlSettings, Failure, GearSettings, InitialConditions,
    InitialGear, InitialWheelSpin, MetricSettings, NoseWheelMode, RecorderSettings, Runway,
    Scenario, StopConditions, TireSettings, BRAKES_ON_S, CORRIDOR_HALF_WIDTH_M, FAILURE_TIME_S,
    LOCKED_SLIP_RATIO, RECORDER_RATE_HZ, SLIP_SPEED_FLOOR_M_S, STANDBY_LATENCY_S, STOP_SPEED_M_S,
    TIME_CAP_S, TOUCHDOWN_SPEED_M_S,
};
pub use sim::{simulate, simulate_observed, simulate_with_tires, static_wheel_loads_n, RunOutput};
pub use state::{AircraftState, MainPair, TreadSlot, WorkLedger};
pub use thrust::{thrust_n, ThrustLevel, ThrustSettings, MAX_STATIC_THRUST_N, THRUST_DECAY_TIME_S};
pub use vec3::Vec3;
