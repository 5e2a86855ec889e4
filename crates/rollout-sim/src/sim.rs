//! The run loop: builds the model from a scenario, sets the touchdown state, and integrates
//! with the discrete controllers sampled between steps, detecting events, accumulating the
//! metrics and streaming decimated samples to an observer.

use crate::aero::aero_forces;
use crate::aero::rudder_authority_nm;
use crate::error::{ScenarioError, SimError};
use crate::events::{Event, EventKind, MainWheel, StopReason};
use crate::fast::{aircraft_error_norm, FastStepper};
use crate::integrator::{rk4_step, steps_per_period, IntegrationMethod};
use crate::metrics::{Authorities, AxisMoments, AxisRatios, PerWheel, Summary, Work};
use crate::model::{ContactOutput, HeldCommands, ModelOutputs, Vehicle};
use crate::outcome::{
    ContactSnapshot, Outcome, OutcomeDetail, OutcomeEvent, OutcomeMonitor, OutcomeSnapshot,
    ENERGY_AUDIT_FRACTION,
};
use crate::recorder::{HistoryRecorder, Observer, Sample};
use crate::rigid_body::{Attitude, MassProperties, RigidBodyState};
use crate::scenario::{Failure, InitialGear, InitialWheelSpin, NoseWheelMode, Scenario};
use crate::state::{AircraftState, MainPair, WorkLedger};
use crate::thrust::ThrustLevel;
use crate::tread::{TreadCoupling, TreadTracker, Treads, CM3_PER_M3, KELVIN_AT_0_C};
use crate::vec3::Vec3;
use rollout_brakes::{project_brake_state, project_wheel_speed, BrakeState};
use rollout_brakes::{Antiskid, AntiskidInput, AntiskidOutput};
use rollout_control::{
    project_rudder, project_steering, ActuatorMode, Commands, DirectionalController, Measurements,
    RudderActuatorState, SteeringActuatorState,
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

/// The run's mutable discrete parts: controllers, held commands, event and metric trackers.
struct Loop<'o, O: Observer + ?Sized> {
    observer: &'o mut O,
    events: Vec<Event>,
}

impl<O: Observer + ?Sized> Loop<'_, O> {
    fn event(&mut self, time_s: f64, kind: EventKind) {
        let e = Event { time_s, kind };
        self.observer.event(&e);
        self.events.push(e);
    }
}

/// Per-wheel lock / spin-up tracking.
#[derive(Clone, Copy, Default)]
struct WheelTrack {
    spun_up: bool,
    locked: bool,
    locked_time_s: f64,
    peak_pressure_pa: f64,
    slip_sum: f64,
    slip_count: u64,
}

/// Simulates a scenario, streaming samples and events to `observer`; returns the summary and
/// the final state. The scenario is validated first.
pub fn simulate_observed<M: TireModel + ?Sized, N: TireModel + ?Sized, O: Observer + ?Sized>(
    scenario: &Scenario,
    main_tire: &M,
    nose_tire: &N,
    observer: &mut O,
) -> Result<(Summary, AircraftState), SimError> {
    scenario.validate()?;
    let sc = scenario;
    let method = sc.integrator.method;
    // The fast mode's macro step is one controller period (sub-steps are its own business).
    let h = sc.integrator.loop_step_s();
    let mut fast = FastStepper::new();
    let ctrl_steps = steps_per_period(h, sc.integrator.controller_rate_hz).ok_or_else(|| {
        ScenarioError::invalid(
            "integrator.controller_rate_hz",
            "not a whole number of steps",
        )
    })?;
    let ctrl_dt = ctrl_steps as f64 * h;
    let rec_steps = if sc.recorder.rate_hz > 0.0 {
        steps_per_period(h, sc.recorder.rate_hz)
    } else {
        None
    };

    // Model.
    let mut right_leg = sc.gear.main.clone();
    right_leg.attachment_body_m[1] = right_leg.attachment_body_m[1].abs();
    let left_leg = right_leg.mirrored();
    let unsprung = 2.0 * right_leg.unsprung_mass_kg + sc.gear.nose.unsprung_mass_kg;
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
    let gust_onset_s = sc.gust.onset_s().unwrap_or(f64::INFINITY);
    let mut vehicle = Vehicle {
        aircraft: a,
        env: &sc.environment,
        gust: &sc.gust,
        surface: sc.runway.surface(),
        mass,
        nose_leg: &sc.gear.nose,
        right_leg: &right_leg,
        left_leg,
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
        gust_onset_s,
        tread: sc.tread.enabled.then_some(TreadCoupling {
            main: &sc.tread.main,
            nose: &sc.tread.nose,
            ambient_k: sc.tread.ambient_k(),
        }),
    };

    // Touchdown state.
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
                leg(&right_leg),
                sc.gear.nose.tire.unloaded_radius_m + sc.gear.nose.extended_length_m,
                right_leg.tire.unloaded_radius_m + right_leg.extended_length_m,
            )
        }
        InitialGear::Static => {
            let en = sc.gear.nose.static_equilibrium_with_gravity(load_nose, g);
            let em = right_leg.static_equilibrium_with_gravity(load_main, g);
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
    let (cg_height, pitch) = height_and_pitch(&sc.gear.nose, &right_leg, hn, hm);
    let psi0 = init.heading_deg.to_radians();
    let spin0 = match init.wheel_spin {
        InitialWheelSpin::Stopped => 0.0,
        InitialWheelSpin::Rolling => init.speed_m_s / sc.brakes.main_wheel.rolling_radius_m,
    };
    let mut state = AircraftState {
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
    };
    vehicle.initial_thrust_n = match sc.thrust.level {
        ThrustLevel::Newtons(t) => t,
        ThrustLevel::DragAtTouchdown => {
            let att = Attitude::new(state.body.euler_rad);
            let v = att.runway_to_body(state.body.velocity_runway_m_s);
            (-aero_forces(a, &sc.environment, v, Vec3::ZERO, Vec3::ZERO, 0.0)
                .force_body_n
                .x)
                .max(0.0)
        }
    };

    // Discrete controllers.
    let axes = sc.control.axes;
    let (schedule, standby) = match &sc.control.failure {
        Failure::None => (None, None),
        Failure::Steering { schedule, standby } => (Some(*schedule), *standby),
    };
    let mut controller = DirectionalController::new(ctrl.clone(), axes, schedule, standby)
        .map_err(|e| ScenarioError::invalid("control", e.to_string()))?;
    let mut antiskid = MainPair::new(
        Antiskid::new(sc.brakes.antiskid.clone())
            .map_err(|e| ScenarioError::invalid("brakes.antiskid", e.to_string()))?,
        Antiskid::new(sc.brakes.antiskid.clone())
            .map_err(|e| ScenarioError::invalid("brakes.antiskid", e.to_string()))?,
    );
    let mut held = HeldCommands::default();
    let default_mode = if !axes.steering && sc.control.nose_wheel == NoseWheelMode::FreeCaster {
        ActuatorMode::FreeCaster
    } else {
        ActuatorMode::Normal
    };
    held.steering_mode = default_mode;
    let mut commands: Option<Commands> = None;
    let mut skid_out: MainPair<Option<AntiskidOutput>> = MainPair::default();
    let mut angle_at_failure: Option<f64> = None;

    // Authorities (MODEL.md §8).
    let mu = sc.runway.surface().friction;
    let ht_max = right_leg.half_track_m(right_leg.strut.max_stroke_m);
    let authority = Authorities {
        steering_nm: mu * load_nose * sc.gear.nose.attachment_body_m[0],
        differential_brakes_nm: mu * load_main * ht_max,
        rudder_at_touchdown_nm: rudder_authority_nm(
            a,
            &sc.environment,
            init.speed_m_s,
            ctrl.rudder_actuator.max_angle_rad,
        ),
    };
    let rudder_max = ctrl
        .rudder_actuator
        .max_angle_rad
        .abs()
        .max(ctrl.rudder_actuator.min_angle_rad.abs());

    // Trackers.
    let mut lp = Loop {
        observer,
        events: Vec::new(),
    };
    lp.event(0.0, EventKind::Touchdown);
    let m = &sc.metrics;
    let mut wheels = MainPair::new(WheelTrack::default(), WheelTrack::default());
    let mut max_yaw: f64 = 0.0;
    let mut max_lat: f64 = 0.0;
    let mut max_steer: f64 = 0.0;
    let mut peaks = AxisMoments::default();
    let mut ratios = AxisRatios::default();
    let mut outside = false;
    let mut exit_time: Option<f64> = None;
    let mut brakes_on_seen = false;
    let mut gust_seen = false;
    let mut failure_seen = false;
    let mut standby_seen = false;
    let mut initial_energy: Option<f64> = None;
    let brakes_on_s = sc.braking.brakes_on_s;
    let mut tread_tracker = TreadTracker::new(&state.tread);
    let mut monitor = OutcomeMonitor::new(&sc.outcomes);
    let mut terminal: Option<OutcomeEvent> = None;
    let limits = [
        (
            sc.gear.nose.strut.max_stroke_m,
            sc.outcomes.nose_gear_limit_load_n,
        ),
        (
            right_leg.strut.max_stroke_m,
            sc.outcomes.main_gear_limit_load_n,
        ),
    ];

    let mut k: u64 = 0;
    let stop_reason;
    loop {
        let t = k as f64 * h;
        let ground_speed = state.body.ground_speed_m_s();

        // Time events and the steering actuator mode.
        if !brakes_on_seen && t >= brakes_on_s - 1e-9 {
            brakes_on_seen = true;
            lp.event(t, EventKind::BrakesOn);
        }
        if !gust_seen && t >= gust_onset_s - 1e-9 {
            gust_seen = true;
            lp.event(t, EventKind::GustOnset);
        }
        if let Some(f) = schedule {
            if f.has_failed(t) {
                let angle = *angle_at_failure.get_or_insert(state.steering.angle_rad);
                held.steering_mode = f.actuator_mode(t, angle);
                if !failure_seen {
                    failure_seen = true;
                    lp.event(t, EventKind::SteeringFailure);
                }
            }
        }

        // Discrete controllers (zero-order hold until the next sample).
        if k.is_multiple_of(ctrl_steps) {
            let att = Attitude::new(state.body.euler_rad);
            let v_body = att.runway_to_body(state.body.velocity_runway_m_s);
            let gust = if t >= gust_onset_s {
                sc.gust.lateral_wind_m_s(state.gust_distance_m)
            } else {
                0.0
            };
            let airspeed = (v_body - att.runway_to_body(Vec3::new(0.0, gust, 0.0))).norm();
            let c = controller.update(&Measurements {
                time_s: t,
                lateral_offset_m: state.body.position_runway_m.y,
                lateral_velocity_m_s: state.body.velocity_runway_m_s.y,
                heading_rad: state.body.euler_rad.z,
                yaw_rate_rad_s: state.body.rates_body_rad_s.z,
                ground_speed_m_s: ground_speed,
                airspeed_m_s: airspeed,
                steering_angle_rad: state.steering.angle_rad,
            });
            held.rudder_rad = c.rudder_rad;
            held.steering_rad = if axes.steering { c.steering_rad } else { 0.0 };
            let brakes_on = t >= brakes_on_s - 1e-9;
            let dl = c.differential_slip;
            let db = c.active_axes.differential_brakes;
            let w = state.wheel_speed_rad_s;
            let input = |omega: f64, pair: f64, offset: f64| AntiskidInput {
                time_s: t,
                wheel_speed_rad_s: omega,
                pair_wheel_speed_rad_s: pair,
                ground_speed_m_s: ground_speed,
                brakes_on,
                demand_pa: sc.braking.demand_pa,
                slip_offset: offset,
                differential_active: db,
            };
            let ol = antiskid.left.update(&input(w.left, w.right, -dl), ctrl_dt);
            let or = antiskid.right.update(&input(w.right, w.left, dl), ctrl_dt);
            held.pressure_command_pa =
                MainPair::new(ol.pressure_command_pa, or.pressure_command_pa);
            skid_out = MainPair::new(Some(ol), Some(or));
            commands = Some(c);
            if !standby_seen && controller.standby_activation_time_s().is_some() {
                standby_seen = true;
                lp.event(t, EventKind::StandbyActivated);
            }
        }

        // One RK4 step; the outputs are those of the first stage, at (t, state).
        let (mut next, out) = match method {
            IntegrationMethod::Rk4 => rk4_step(t, state, h, |tt, ss: &AircraftState| {
                vehicle.derivative(tt, ss, &held)
            }),
            IntegrationMethod::Fast => {
                let brake = vehicle.brake;
                let mode = held.steering_mode;
                let project = |mut s: AircraftState| {
                    s.wheel_speed_rad_s.left = project_wheel_speed(s.wheel_speed_rad_s.left);
                    s.wheel_speed_rad_s.right = project_wheel_speed(s.wheel_speed_rad_s.right);
                    s.brakes.left = project_brake_state(brake, s.brakes.left);
                    s.brakes.right = project_brake_state(brake, s.brakes.right);
                    s.steering = project_steering(vehicle.steering, s.steering, mode);
                    s.rudder = project_rudder(vehicle.rudder, s.rudder);
                    s
                };
                fast.step(
                    t,
                    state,
                    h,
                    |tt, ss: &AircraftState| vehicle.derivative(tt, ss, &held),
                    &aircraft_error_norm,
                    &project,
                )
            }
        };
        let db_active = commands.is_some_and(|c| c.active_axes.differential_brakes);
        let e0 = *initial_energy.get_or_insert(out.mechanical_energy_j);

        // Once per controller period: the energy audit and the run outcome (docs/model.md §9.1).
        if k.is_multiple_of(ctrl_steps) {
            audit_energy(t, e0, out.mechanical_energy_j, &state.work)?;
            if terminal.is_none() {
                let snapshot = contact_snapshots(&out, limits);
                if let Some(e) = monitor.update(&OutcomeSnapshot {
                    time_s: t,
                    heading_rad: state.body.euler_rad.z,
                    bank_rad: state.body.euler_rad.x,
                    contacts: &snapshot,
                }) {
                    lp.event(
                        t,
                        EventKind::TerminalOutcome {
                            outcome: e.outcome,
                            value: e.detail.value,
                            threshold: e.detail.threshold,
                        },
                    );
                    terminal = Some(e);
                    if !sc.outcomes.continue_after_terminal {
                        stop_reason = StopReason::TerminalOutcome;
                        break;
                    }
                }
            }
        }

        // Metrics at (t, state).
        let y = state.body.position_runway_m.y;
        max_yaw = max_yaw.max(state.body.euler_rad.z.abs());
        max_lat = max_lat.max(y.abs());
        max_steer = max_steer.max(state.steering.angle_rad.abs());
        peaks.rudder_nm = peaks.rudder_nm.max(out.aero.rudder_yaw_moment_nm.abs());
        peaks.steering_nm = peaks.steering_nm.max(out.steering_yaw_moment_nm.abs());
        let mb = out.brake_yaw_moment_nm.abs();
        if db_active {
            peaks.differential_brakes_nm = peaks.differential_brakes_nm.max(mb);
        } else {
            peaks.passive_brakes_nm = peaks.passive_brakes_nm.max(mb);
        }
        if rudder_max > 0.0 {
            ratios.rudder = ratios.rudder.max(state.rudder.angle_rad.abs() / rudder_max);
        }
        if outside != (y.abs() > m.corridor_half_width_m) {
            outside = !outside;
            if outside {
                exit_time.get_or_insert(t);
                lp.event(t, EventKind::CorridorExit { lateral_m: y });
            } else {
                lp.event(t, EventKind::CorridorReentry);
            }
        }
        for (wheel, track, c, p) in [
            (
                MainWheel::Left,
                &mut wheels.left,
                &out.main.left,
                state.brakes.left.pressure_pa,
            ),
            (
                MainWheel::Right,
                &mut wheels.right,
                &out.main.right,
                state.brakes.right.pressure_pa,
            ),
        ] {
            track.peak_pressure_pa = track.peak_pressure_pa.max(p);
            if !track.spun_up && c.load_n > 0.0 && c.slip_ratio < m.spin_up_slip_ratio {
                track.spun_up = true;
                lp.event(t, EventKind::SpinUp { wheel });
            }
            let locked = track.spun_up
                && c.slip_ratio > m.locked_slip_ratio
                && ground_speed > m.locked_wheel_min_speed_m_s;
            if locked {
                track.locked_time_s += h;
            }
            if locked != track.locked {
                track.locked = locked;
                lp.event(
                    t,
                    if locked {
                        EventKind::WheelLocked { wheel }
                    } else {
                        EventKind::WheelUnlocked { wheel }
                    },
                );
            }
            if t >= brakes_on_s + 1.0 && ground_speed > 10.0 {
                track.slip_sum += c.slip_ratio;
                track.slip_count += 1;
            }
        }

        // Recording.
        if rec_steps.is_some_and(|n| k.is_multiple_of(n)) {
            let s = make_sample(
                t,
                &state,
                &out,
                &held,
                commands.as_ref(),
                &skid_out,
                db_active,
            );
            lp.observer.sample(&s);
        }

        // Projections after the step, blow-up check.
        next.wheel_speed_rad_s.left = project_wheel_speed(next.wheel_speed_rad_s.left);
        next.wheel_speed_rad_s.right = project_wheel_speed(next.wheel_speed_rad_s.right);
        next.brakes.left = project_brake_state(vehicle.brake, next.brakes.left);
        next.brakes.right = project_brake_state(vehicle.brake, next.brakes.right);
        if let Some(sub) = next.non_finite_subsystem() {
            return Err(SimError::NonFinite {
                time_s: t + h,
                subsystem: sub,
            });
        }
        next.steering = project_steering(vehicle.steering, next.steering, held.steering_mode);
        next.rudder = project_rudder(vehicle.rudder, next.rudder);
        state = next;
        k += 1;
        if sc.tread.enabled {
            tread_tracker.update(k as f64 * h, &state.tread);
        }

        let t_next = k as f64 * h;
        if state.body.ground_speed_m_s() < sc.stop.speed_m_s {
            stop_reason = StopReason::TaxiSpeed;
            break;
        }
        if t_next >= sc.stop.time_cap_s - 0.5 * h {
            stop_reason = StopReason::TimeCap;
            break;
        }
    }

    // Final instant.
    let t_end = k as f64 * h;
    let (_, out) = vehicle.derivative(t_end, &state, &held);
    let e0 = initial_energy.unwrap_or(out.mechanical_energy_j);
    audit_energy(t_end, e0, out.mechanical_energy_j, &state.work)?;
    let outcome = terminal.unwrap_or_else(|| match stop_reason {
        StopReason::TimeCap => OutcomeEvent {
            outcome: Outcome::TimeCap,
            time_s: t_end,
            detail: OutcomeDetail {
                quantity: "time".to_owned(),
                value: t_end,
                threshold: sc.stop.time_cap_s,
                unit: "s",
            },
        },
        _ => OutcomeEvent {
            outcome: Outcome::Stopped,
            time_s: t_end,
            detail: OutcomeDetail {
                quantity: "ground speed".to_owned(),
                value: state.body.ground_speed_m_s(),
                threshold: sc.stop.speed_m_s,
                unit: "m/s",
            },
        },
    });
    let y = state.body.position_runway_m.y;
    max_yaw = max_yaw.max(state.body.euler_rad.z.abs());
    max_lat = max_lat.max(y.abs());
    if rec_steps.is_some() {
        let db_active = commands.is_some_and(|c| c.active_axes.differential_brakes);
        let s = make_sample(
            t_end,
            &state,
            &out,
            &held,
            commands.as_ref(),
            &skid_out,
            db_active,
        );
        lp.observer.sample(&s);
    }
    lp.event(
        t_end,
        EventKind::Stop {
            reason: stop_reason,
        },
    );

    ratios.steering = peaks.steering_nm / authority.steering_nm;
    ratios.differential_brakes = peaks.differential_brakes_nm / authority.differential_brakes_nm;
    ratios.passive_brakes = peaks.passive_brakes_nm / authority.differential_brakes_nm;
    let locked = PerWheel {
        left: wheels.left.locked_time_s,
        right: wheels.right.locked_time_s,
    };
    let mean = |w: &WheelTrack| {
        if w.slip_count > 0 {
            w.slip_sum / w.slip_count as f64
        } else {
            0.0
        }
    };
    let summary = Summary {
        scenario: sc.name.clone(),
        max_yaw_deg: max_yaw.to_degrees(),
        max_lateral_m: max_lat,
        path_m: state.body.position_runway_m.x,
        time_s: t_end,
        stop_reason,
        outcome: outcome.outcome,
        outcome_time_s: outcome.time_s,
        outcome_detail: outcome.detail,
        final_speed_m_s: state.body.ground_speed_m_s(),
        final_lateral_m: y,
        max_locked_wheel_time_s: locked.max(),
        locked_wheel_time_s: locked,
        corridor_excursion: exit_time.is_some(),
        corridor_exit_time_s: exit_time,
        corridor_half_width_m: m.corridor_half_width_m,
        peak_yaw_moment: peaks,
        peak_nondimensional_yaw_moment: ratios,
        authority,
        max_steering_deg: max_steer.to_degrees(),
        peak_brake_pressure_pa: PerWheel {
            left: wheels.left.peak_pressure_pa,
            right: wheels.right.peak_pressure_pa,
        },
        mean_braking_slip: PerWheel {
            left: mean(&wheels.left),
            right: mean(&wheels.right),
        },
        failure_time_s: schedule.map(|f| f.time_s).filter(|_| failure_seen),
        standby_activation_time_s: controller.standby_activation_time_s(),
        work: Work::new(e0, out.mechanical_energy_j, &state.work),
        tires: sc
            .tread
            .enabled
            .then(|| tread_tracker.summary(&state.tread, &sc.tread)),
    };
    Ok((summary, state))
}

/// Fails the run if its energy books do not close (docs/model.md §9.1): |residual| beyond
/// [`ENERGY_AUDIT_FRACTION`] of the initial energy `e0_j`, or a non-finite residual.
fn audit_energy(t: f64, e0_j: f64, energy_j: f64, ledger: &WorkLedger) -> Result<(), SimError> {
    let residual = Work::new(e0_j, energy_j, ledger).residual_j();
    if residual.abs() <= ENERGY_AUDIT_FRACTION * e0_j.abs() {
        return Ok(());
    }
    Err(SimError::EnergyAudit {
        time_s: t,
        residual_j: residual,
        initial_energy_j: e0_j,
        allowed_fraction: ENERGY_AUDIT_FRACTION,
    })
}

/// The outcome monitor's view of the three contacts; `limits` is (max stroke, limit load) of
/// the nose and of the main legs.
fn contact_snapshots(out: &ModelOutputs, limits: [(f64, f64); 2]) -> [ContactSnapshot<'static>; 3] {
    let snap = |name, main_gear, c: &ContactOutput, (max_stroke_m, limit_load_n): (f64, f64)| {
        ContactSnapshot {
            name,
            main_gear,
            lateral_runway_m: c.contact_runway_m.y,
            load_n: c.load_n,
            stroke_m: c.stroke_m,
            max_stroke_m,
            limit_load_n,
        }
    };
    [
        snap("nose", false, &out.nose, limits[0]),
        snap("left main", true, &out.main.left, limits[1]),
        snap("right main", true, &out.main.right, limits[1]),
    ]
}

#[allow(clippy::too_many_arguments)]
fn make_sample(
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
