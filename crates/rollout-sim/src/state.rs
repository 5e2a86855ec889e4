//! The simulator's typed state: one `Copy` struct per subsystem, composed into
//! [`AircraftState`], each with the `Add`/`Mul<f64>` an integrator needs.

use crate::rigid_body::RigidBodyState;
use crate::tread::Treads;
use core::ops::{Add, Mul};
use rollout_brakes::BrakeState;
use rollout_control::{RudderActuatorState, SteeringActuatorState};
use rollout_gear::GearLegState;

use crate::fast::{not_error_controlled, wheel_speeds, ErrorControlled, Norm};

/// A left/right pair of main-gear quantities.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct MainPair<T> {
    /// Left main gear (body y < 0).
    pub left: T,
    /// Right main gear (body y > 0).
    pub right: T,
}

impl<T> MainPair<T> {
    /// A pair from its two members.
    pub const fn new(left: T, right: T) -> Self {
        Self { left, right }
    }
}

impl<T: Add<Output = T>> Add for MainPair<T> {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            left: self.left + o.left,
            right: self.right + o.right,
        }
    }
}

impl<T: Mul<f64, Output = T>> Mul<f64> for MainPair<T> {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            left: self.left * k,
            right: self.right * k,
        }
    }
}

/// Work and dissipated energy integrated alongside the state, J (for energy audits).
///
/// Dissipations are ≥ 0; `aero_j` and `thrust_j` are the signed work of those forces on the
/// aircraft (aero is negative in calm air).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct WorkLedger {
    /// Energy absorbed by the two main-wheel brakes, ∫T_b·ω dt.
    pub brakes_j: f64,
    /// Energy dissipated by tire slip at the three contacts, ∫−(F·v_slip) dt.
    pub tire_slip_j: f64,
    /// Energy dissipated by rolling resistance (main: moment·ω; nose: force·speed).
    pub rolling_resistance_j: f64,
    /// Energy dissipated in the gear legs (orifices, seal friction, tire damping, end stops,
    /// gear walk).
    pub gear_dissipation_j: f64,
    /// Work of the aerodynamic forces and moments on the airframe.
    pub aero_j: f64,
    /// Work of the thrust.
    pub thrust_j: f64,
}

impl Add for WorkLedger {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            brakes_j: self.brakes_j + o.brakes_j,
            tire_slip_j: self.tire_slip_j + o.tire_slip_j,
            rolling_resistance_j: self.rolling_resistance_j + o.rolling_resistance_j,
            gear_dissipation_j: self.gear_dissipation_j + o.gear_dissipation_j,
            aero_j: self.aero_j + o.aero_j,
            thrust_j: self.thrust_j + o.thrust_j,
        }
    }
}

impl Mul<f64> for WorkLedger {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            brakes_j: self.brakes_j * k,
            tire_slip_j: self.tire_slip_j * k,
            rolling_resistance_j: self.rolling_resistance_j * k,
            gear_dissipation_j: self.gear_dissipation_j * k,
            aero_j: self.aero_j * k,
            thrust_j: self.thrust_j * k,
        }
    }
}

/// Declares [`AircraftState`] from one list of its fields, and from that same list its
/// `Add`, its `Mul<f64>` and the fast mode's error norm: every field names the function that
/// adds its error-estimate contribution to the norm (`ErrorControlled::accumulate`, a
/// tolerance-specific one, or `not_error_controlled` with the reason in the field's docs), so a
/// new state field cannot join the arithmetic without a decision on its error control.
macro_rules! aircraft_state {
    ($($(#[doc = $doc:literal])+ $name:ident: $ty:ty => $norm:path),+ $(,)?) => {
        /// The complete integrated state of the aircraft on the runway.
        #[derive(Clone, Copy, Debug, PartialEq, Default)]
        pub struct AircraftState {
            $($(#[doc = $doc])+ pub $name: $ty,)+
        }

        impl Add for AircraftState {
            type Output = Self;
            #[inline]
            fn add(self, o: Self) -> Self {
                Self { $($name: self.$name + o.$name,)+ }
            }
        }

        impl Mul<f64> for AircraftState {
            type Output = Self;
            #[inline]
            fn mul(self, k: f64) -> Self {
                Self { $($name: self.$name * k,)+ }
            }
        }

        impl AircraftState {
            /// Adds every field's scaled error `high − low` of a sub-step from `y0` to the
            /// running max-norm `n` (the fast mode, `crate::fast`).
            #[inline]
            pub(crate) fn accumulate_error(low: &Self, high: &Self, y0: &Self, n: &mut Norm) {
                $($norm(&low.$name, &high.$name, &y0.$name, n);)+
            }
        }
    };
}

aircraft_state! {
    /// Rigid airframe.
    body: RigidBodyState => ErrorControlled::accumulate,
    /// Nose gear leg (unsprung mass height and velocity).
    nose_leg: GearLegState => ErrorControlled::accumulate,
    /// Main gear legs.
    main_legs: MainPair<GearLegState> => ErrorControlled::accumulate,
    /// Main-wheel spin rates ω, rad/s (the nose wheel's spin is not a state: it rolls freely).
    wheel_speed_rad_s: MainPair<f64> => wheel_speeds,
    /// Main-wheel brake hydraulics.
    brakes: MainPair<BrakeState> => ErrorControlled::accumulate,
    /// Rudder actuator.
    rudder: RudderActuatorState => ErrorControlled::accumulate,
    /// Nose-wheel steering actuator.
    steering: SteeringActuatorState => ErrorControlled::accumulate,
    /// Distance penetrated into the gust since its onset, s = ∫V dt, m (not error-controlled:
    /// it is the integral of the error-controlled ground speed).
    gust_distance_m: f64 => not_error_controlled,
    /// Integrated work and dissipation (not error-controlled: bookkeeping integrals of the
    /// controlled states, carried along to second order).
    work: WorkLedger => not_error_controlled,
    /// Per-tire tread heat and wear states (`rollout-wear`, see [`crate::Treads`]).
    tread: Treads => ErrorControlled::accumulate,
}

fn leg_finite(s: &GearLegState) -> bool {
    s.axle_height_m.is_finite()
        && s.axle_velocity_m_s.is_finite()
        && s.walk_m.is_finite()
        && s.walk_rate_m_s.is_finite()
}

impl AircraftState {
    /// The first subsystem whose state is not finite, if any.
    pub fn non_finite_subsystem(&self) -> Option<&'static str> {
        if !self.body.is_finite() {
            return Some("rigid body");
        }
        if !leg_finite(&self.nose_leg) {
            return Some("nose gear leg");
        }
        if !leg_finite(&self.main_legs.left) {
            return Some("left main gear leg");
        }
        if !leg_finite(&self.main_legs.right) {
            return Some("right main gear leg");
        }
        if !self.wheel_speed_rad_s.left.is_finite() {
            return Some("left main wheel");
        }
        if !self.wheel_speed_rad_s.right.is_finite() {
            return Some("right main wheel");
        }
        let b = &self.brakes;
        if !(b.left.pressure_pa.is_finite() && b.left.pressure_rate_pa_s.is_finite()) {
            return Some("left brake");
        }
        if !(b.right.pressure_pa.is_finite() && b.right.pressure_rate_pa_s.is_finite()) {
            return Some("right brake");
        }
        if !self.rudder.angle_rad.is_finite() {
            return Some("rudder actuator");
        }
        if !(self.steering.angle_rad.is_finite() && self.steering.rate_rad_s.is_finite()) {
            return Some("steering actuator");
        }
        if !self.gust_distance_m.is_finite() {
            return Some("gust");
        }
        if !self.tread.is_finite() {
            return Some("tire tread");
        }
        None
    }
}
