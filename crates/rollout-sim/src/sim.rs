//! The run loop: builds the model from a scenario, sets the touchdown state, and integrates
//! with the discrete controllers sampled between steps, detecting events, accumulating the
//! metrics and streaming decimated samples to an observer.

use crate::aero::{aero_forces, rudder_authority_nm};
use crate::error::SimError;
use crate::events::Event;
use crate::metrics::{Authorities, Summary};
use crate::model::{HeldCommands, ModelOutputs, Vehicle};
use crate::recorder::{HistoryRecorder, Observer, Sample};
use crate::rigid_body::{Attitude, MassProperties, RigidBodyState};
use crate::run_state::RunState;
use crate::scenario::{InitialGear, InitialWheelSpin, Scenario};
use crate::state::{AircraftState, MainPair, WorkLedger};
use crate::thrust::ThrustLevel;
use crate::tread::{TreadCoupling, Treads, CM3_PER_M3, KELVIN_AT_0_C};
use crate::vec3::Vec3;
use rollout_brakes::{project_brake_state, project_wheel_speed, AntiskidOutput, BrakeState};
use rollout_control::{
    project_rudder, project_steering, ActuatorMode, Commands, RudderActuatorState,
    SteeringActuatorState,
};
use rollout_gear::{GearLegParams, GearLegState};
use rollout_tire::TireModel;

/// Everything a run produces.
#[derive(Clone, Debug, PartialEq)]
pub struct RunOutput {
    /// Summary metrics.
    pub summary: Summary,
    /// Event log, in time order.
    pub events: Vec<Event>,
    /// Decimated time history (empty if `recorder.rate_hz` is 0).
    pub history: Vec<Sample>,
    /// The state at the end of the run.
    pub final_state: AircraftState,
}

/// Simulates a scenario with the built-in tire models it names.
///
/// Pure and `Send`: campaigns may call it from many threads at once.
///
/// ```
/// use rollout_sim::{simulate, Scenario};
/// let mut s = Scenario::default_scenario();
/// s.stop.time_cap_s = 0.5; // a short piece of the default run
/// let out = simulate(&s).unwrap();
/// assert!(out.summary.path_m > 20.0 && out.summary.path_m < 26.0); // ≈ 50 m/s for 0.5 s
/// ```
pub fn simulate(scenario: &Scenario) -> Result<RunOutput, SimError> {
    scenario.validate()?;
    let main = scenario.tires.main.main_gear_preset();
    let nose = scenario.tires.nose.nose_gear_preset();
    simulate_with_tires(scenario, &*main, &*nose)
}

/// Simulates a scenario with caller-supplied tire models for the main and nose gears (the
/// scenario's `tires.main`/`tires.nose` are then ignored): any [`TireModel`], including a
/// user's own, without touching this crate.
pub fn simulate_with_tires<M: TireModel + ?Sized, N: TireModel + ?Sized>(
    scenario: &Scenario,
    main_tire: &M,
    nose_tire: &N,
) -> Result<RunOutput, SimError> {
    let mut rec = HistoryRecorder::default();
    let (summary, final_state) = simulate_observed(scenario, main_tire, nose_tire, &mut rec)?;
    Ok(RunOutput {
        summary,
        events: rec.events,
        history: rec.samples,
        final_state,
    })
}

/// Static wheel loads from the gear geometry: (nose, each main), N.
pub fn static_wheel_loads_n(scenario: &Scenario) -> (f64, f64) {
    let w = scenario.aircraft.mass_kg * scenario.environment.gravity_m_s2;
    let xn = scenario.gear.nose.attachment_body_m[0];
    let xm = scenario.gear.main.attachment_body_m[0];
    (w * -xm / (xn - xm), 0.5 * w * xn / (xn - xm))
}

/// Airframe height h and pitch θ that put the nose and main attachment points at heights
/// `hn`, `hm` (level in roll): h + x·sinθ − z·cosθ = H for both legs.
fn height_and_pitch(nose: &GearLegParams, main: &GearLegParams, hn: f64, hm: f64) -> (f64, f64) {
    let [xn, _, zn] = nose.attachment_body_m;
    let [xm, _, zm] = main.attachment_body_m;
    let (a, b, d) = (xn - xm, zn - zm, hn - hm);
    let r = (a * a + b * b).sqrt();
    let theta = b.atan2(a) + (d / r).clamp(-1.0, 1.0).asin();
    let h = hm - xm * theta.sin() + zm * theta.cos();
    (h, theta)
}

/// Simulates a scenario, streaming samples and events to `observer`; returns the summary and
/// the final state. The scenario is validated first.
///
/// The loop is `crate::run_state::RunState`'s: one `step` per pass (time events, controller
/// sampling, one integration step, metrics and event detection, recording) until a stop
/// condition holds, then `finish` for the summary.
pub fn simulate_observed<M: TireModel + ?Sized, N: TireModel + ?Sized, O: Observer + ?Sized>(
    scenario: &Scenario,
    main_tire: &M,
    nose_tire: &N,
    observer: &mut O,
) -> Result<(Summary, AircraftState), SimError> {
    scenario.validate()?;
    let legs = MainLegs::of(scenario);
    let vehicle = build_vehicle(scenario, &legs, main_tire, nose_tire);
    let mut run = RunState::new(scenario, &legs, vehicle, observer)?;
    loop {
        run.step()?;
        if let Some(reason) = run.stop_reason() {
            return run.finish(reason);
        }
    }
}

/// The two main legs of the scenario: the right one as given (y made positive) and its mirror.
pub(crate) struct MainLegs {
    pub(crate) right: GearLegParams,
    pub(crate) left: GearLegParams,
}

impl MainLegs {
    fn of(sc: &Scenario) -> Self {
        let mut right = sc.gear.main.clone();
        right.attachment_body_m[1] = right.attachment_body_m[1].abs();
        let left = right.mirrored();
        Self { right, left }
    }
}

/// The aircraft model of the scenario (thrust at touchdown still 0: see [`initial_thrust_n`]).
fn build_vehicle<'a, M: TireModel + ?Sized, N: TireModel + ?Sized>(
    sc: &'a Scenario,
    legs: &'a MainLegs,
    main_tire: &'a M,
    nose_tire: &'a N,
) -> Vehicle<'a, M, N> {
    let unsprung = 2.0 * legs.right.unsprung_mass_kg + sc.gear.nose.unsprung_mass_kg;
    let a = &sc.aircraft;
    let mass = MassProperties::new(
        a.mass_kg,
        unsprung,
        a.ixx_kg_m2,
        a.iyy_kg_m2,
        a.izz_kg_m2,
        a.ixz_kg_m2,
    );
    let ctrl = &sc.control.controller;
    Vehicle {
        aircraft: a,
        env: &sc.environment,
        gust: &sc.gust,
        surface: sc.runway.surface(),
        mass,
        nose_leg: &sc.gear.nose,
        right_leg: &legs.right,
        left_leg: legs.left.clone(),
        brake: &sc.brakes.brake,
        main_wheel: &sc.brakes.main_wheel,
        steering: &ctrl.steering_actuator,
        rudder: &ctrl.rudder_actuator,
        main_tire,
        nose_tire,
        slip_speed_floor_m_s: sc.tires.slip_speed_floor_m_s,
        initial_thrust_n: 0.0,
        thrust_decay_start_s: sc.braking.brakes_on_s,
        thrust_decay_time_s: sc.thrust.decay_time_s,
        gust_onset_s: sc.gust.onset_s().unwrap_or(f64::INFINITY),
        tread: sc.tread.enabled.then_some(TreadCoupling {
            main: &sc.tread.main,
            nose: &sc.tread.nose,
            ambient_k: sc.tread.ambient_k(),
        }),
    }
}

/// The touchdown state: gear touching or in static equilibrium, the airframe at the height
/// and pitch that put the attachment points there, wheels stopped or rolling.
pub(crate) fn initial_state(sc: &Scenario, legs: &MainLegs) -> AircraftState {
    let g = sc.environment.gravity_m_s2;
    let init = &sc.initial;
    let (load_nose, load_main) = static_wheel_loads_n(sc);
    let (nose_leg0, main_leg0, hn, hm) = match init.gear {
        InitialGear::Touching => {
            let leg = |p: &GearLegParams| GearLegState {
                axle_height_m: p.tire.unloaded_radius_m,
                axle_velocity_m_s: -init.sink_rate_m_s,
                ..GearLegState::default()
            };
            (
                leg(&sc.gear.nose),
                leg(&legs.right),
                sc.gear.nose.tire.unloaded_radius_m + sc.gear.nose.extended_length_m,
                legs.right.tire.unloaded_radius_m + legs.right.extended_length_m,
            )
        }
        InitialGear::Static => {
            let en = sc.gear.nose.static_equilibrium_with_gravity(load_nose, g);
            let em = legs.right.static_equilibrium_with_gravity(load_main, g);
            let leg = |axle: f64| GearLegState {
                axle_height_m: axle,
                axle_velocity_m_s: -init.sink_rate_m_s,
                ..GearLegState::default()
            };
            (
                leg(en.axle_height_m),
                leg(em.axle_height_m),
                en.attachment_height_m,
                em.attachment_height_m,
            )
        }
    };
    let (cg_height, pitch) = height_and_pitch(&sc.gear.nose, &legs.right, hn, hm);
    let psi0 = init.heading_deg.to_radians();
    let spin0 = match init.wheel_spin {
        InitialWheelSpin::Stopped => 0.0,
        InitialWheelSpin::Rolling => init.speed_m_s / sc.brakes.main_wheel.rolling_radius_m,
    };
    AircraftState {
        body: RigidBodyState {
            position_runway_m: Vec3::new(0.0, init.lateral_offset_m, -cg_height),
            velocity_runway_m_s: Vec3::new(
                init.speed_m_s * psi0.cos(),
                init.speed_m_s * psi0.sin(),
                init.sink_rate_m_s,
            ),
            euler_rad: Vec3::new(0.0, pitch, psi0),
            rates_body_rad_s: Vec3::ZERO,
        },
        nose_leg: nose_leg0,
        main_legs: MainPair::new(main_leg0, main_leg0),
        wheel_speed_rad_s: MainPair::new(spin0, spin0),
        brakes: MainPair::new(BrakeState::default(), BrakeState::default()),
        rudder: RudderActuatorState::default(),
        steering: SteeringActuatorState::default(),
        gust_distance_m: 0.0,
        work: WorkLedger::default(),
        tread: Treads::initial(sc.tread.ambient_k()),
    }
}

/// The constant thrust at touchdown: the scenario's, or the drag at the touchdown state.
pub(crate) fn initial_thrust_n(sc: &Scenario, state: &AircraftState) -> f64 {
    match sc.thrust.level {
        ThrustLevel::Newtons(t) => t,
        ThrustLevel::DragAtTouchdown => {
            let att = Attitude::new(state.body.euler_rad);
            let v = att.runway_to_body(state.body.velocity_runway_m_s);
            (-aero_forces(
                &sc.aircraft,
                &sc.environment,
                v,
                Vec3::ZERO,
                Vec3::ZERO,
                0.0,
            )
            .force_body_n
            .x)
                .max(0.0)
        }
    }
}

/// The yaw-moment authorities of the scenario (MODEL.md §8).
pub(crate) fn authorities(sc: &Scenario, legs: &MainLegs) -> Authorities {
    let (load_nose, load_main) = static_wheel_loads_n(sc);
    let mu = sc.runway.surface().friction;
    let ht_max = legs.right.half_track_m(legs.right.strut.max_stroke_m);
    let ctrl = &sc.control.controller;
    Authorities {
        steering_nm: mu * load_nose * sc.gear.nose.attachment_body_m[0],
        differential_brakes_nm: mu * load_main * ht_max,
        rudder_at_touchdown_nm: rudder_authority_nm(
            &sc.aircraft,
            &sc.environment,
            sc.initial.speed_m_s,
            ctrl.rudder_actuator.max_angle_rad,
        ),
    }
}

/// The state after an accepted step or sub-step brought back inside its physical limits:
/// wheel spins ≥ 0, brake pressures in their range, actuators within their travel (and the
/// steering actuator following its mode).
pub(crate) fn project_state<M: ?Sized, N: ?Sized>(
    vehicle: &Vehicle<'_, M, N>,
    mode: ActuatorMode,
    mut s: AircraftState,
) -> AircraftState {
    s.wheel_speed_rad_s.left = project_wheel_speed(s.wheel_speed_rad_s.left);
    s.wheel_speed_rad_s.right = project_wheel_speed(s.wheel_speed_rad_s.right);
    s.brakes.left = project_brake_state(vehicle.brake, s.brakes.left);
    s.brakes.right = project_brake_state(vehicle.brake, s.brakes.right);
    s.steering = project_steering(vehicle.steering, s.steering, mode);
    s.rudder = project_rudder(vehicle.rudder, s.rudder);
    s
}

#[allow(clippy::too_many_arguments)]
pub(crate) fn make_sample(
    t: f64,
    s: &AircraftState,
    o: &ModelOutputs,
    held: &HeldCommands,
    c: Option<&Commands>,
    skid: &MainPair<Option<AntiskidOutput>>,
    db_active: bool,
) -> Sample {
    let b = &s.body;
    let v_body = Attitude::new(b.euler_rad).runway_to_body(b.velocity_runway_m_s);
    let (l, r) = (&o.main.left, &o.main.right);
    let brake_moment = o.brake_yaw_moment_nm;
    Sample {
        time_s: t,
        x_m: b.position_runway_m.x,
        y_m: b.position_runway_m.y,
        cg_height_m: -b.position_runway_m.z,
        ground_speed_m_s: o.ground_speed_m_s,
        longitudinal_speed_m_s: v_body.x,
        airspeed_m_s: o.aero.airspeed_m_s,
        sideslip_deg: o.aero.sideslip_rad().to_degrees(),
        gust_m_s: o.gust_m_s,
        yaw_deg: b.euler_rad.z.to_degrees(),
        pitch_deg: b.euler_rad.y.to_degrees(),
        roll_deg: b.euler_rad.x.to_degrees(),
        yaw_rate_deg_s: b.rates_body_rad_s.z.to_degrees(),
        rudder_deg: s.rudder.angle_rad.to_degrees(),
        steering_deg: s.steering.angle_rad.to_degrees(),
        steering_command_deg: held.steering_rad.to_degrees(),
        differential_slip: c.map_or(0.0, |c| c.differential_slip),
        yaw_moment_demand_nm: c.map_or(0.0, |c| c.yaw_moment_demand_nm),
        slip_left: l.slip_ratio,
        slip_right: r.slip_ratio,
        slip_target_left: skid.left.map_or(0.0, |a| a.slip_target),
        slip_target_right: skid.right.map_or(0.0, |a| a.slip_target),
        slip_angle_nose_deg: o.nose.slip_angle_rad.to_degrees(),
        slip_angle_left_deg: l.slip_angle_rad.to_degrees(),
        slip_angle_right_deg: r.slip_angle_rad.to_degrees(),
        pressure_left_pa: s.brakes.left.pressure_pa,
        pressure_right_pa: s.brakes.right.pressure_pa,
        pressure_command_left_pa: held.pressure_command_pa.left,
        pressure_command_right_pa: held.pressure_command_pa.right,
        wheel_speed_left_rad_s: s.wheel_speed_rad_s.left,
        wheel_speed_right_rad_s: s.wheel_speed_rad_s.right,
        load_nose_n: o.nose.load_n,
        load_left_n: l.load_n,
        load_right_n: r.load_n,
        fx_nose_n: o.nose.fx_n,
        fx_left_n: l.fx_n,
        fx_right_n: r.fx_n,
        fy_nose_n: o.nose.fy_n,
        fy_left_n: l.fy_n,
        fy_right_n: r.fy_n,
        brake_torque_left_nm: l.brake_torque_nm,
        brake_torque_right_nm: r.brake_torque_nm,
        stroke_nose_m: o.nose.stroke_m,
        stroke_left_m: l.stroke_m,
        stroke_right_m: r.stroke_m,
        half_track_left_m: l.half_track_m,
        half_track_right_m: r.half_track_m,
        contact_y_nose_m: o.nose.contact_runway_m.y,
        contact_y_left_m: l.contact_runway_m.y,
        contact_y_right_m: r.contact_runway_m.y,
        thrust_n: o.thrust_n,
        yaw_moment_rudder_nm: o.aero.rudder_yaw_moment_nm,
        yaw_moment_steering_nm: o.steering_yaw_moment_nm,
        yaw_moment_differential_brakes_nm: if db_active { brake_moment } else { 0.0 },
        yaw_moment_passive_brakes_nm: if db_active { 0.0 } else { brake_moment },
        yaw_moment_aero_nm: o.aero.moment_body_nm.z,
        differential_brakes_active: if db_active { 1.0 } else { 0.0 },
        tread_temp_nose_c: s.tread.nose.surface_temp_k - KELVIN_AT_0_C,
        tread_temp_left_c: s.tread.main.left.surface_temp_k - KELVIN_AT_0_C,
        tread_temp_right_c: s.tread.main.right.surface_temp_k - KELVIN_AT_0_C,
        tread_bulk_temp_nose_c: s.tread.nose.bulk_temp_k - KELVIN_AT_0_C,
        tread_bulk_temp_left_c: s.tread.main.left.bulk_temp_k - KELVIN_AT_0_C,
        tread_bulk_temp_right_c: s.tread.main.right.bulk_temp_k - KELVIN_AT_0_C,
        heat_flux_nose_w_m2: o.tread.nose.heat_flux_w_m2,
        heat_flux_left_w_m2: o.tread.left.heat_flux_w_m2,
        heat_flux_right_w_m2: o.tread.right.heat_flux_w_m2,
        worn_volume_nose_cm3: s.tread.nose.worn_volume_m3 * CM3_PER_M3,
        worn_volume_left_cm3: s.tread.main.left.worn_volume_m3 * CM3_PER_M3,
        worn_volume_right_cm3: s.tread.main.right.worn_volume_m3 * CM3_PER_M3,
        wear_rate_nose_cm3_s: o.tread.nose.wear_rate_m3_s * CM3_PER_M3,
        wear_rate_left_cm3_s: o.tread.left.wear_rate_m3_s * CM3_PER_M3,
        wear_rate_right_cm3_s: o.tread.right.wear_rate_m3_s * CM3_PER_M3,
    }
}
