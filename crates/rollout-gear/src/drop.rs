//! The drop-test rig: a rigid sprung mass on one gear leg, released at first tire contact with a
//! sink rate, integrated by a private fixed-step RK4; histories, peak load, maximum stroke,
//! shock-absorber efficiency, load factor and the energy bookkeeping.

use crate::error::{in_range, GearError};
use crate::leg::STANDARD_GRAVITY_M_S2;
use crate::leg::{leg_derivative, GearLegOutput, GearLegParams, GearLegState, LegKinematics};
use core::ops::{Add, Mul};
use serde::{Deserialize, Serialize};

/// Configuration of one drop test.
///
/// ```
/// use rollout_gear::{drop_test, DropTestConfig, GearLegParams, MAIN_STATIC_LOAD_N};
/// let main = GearLegParams::reference_main();
/// let config = DropTestConfig::for_static_load(MAIN_STATIC_LOAD_N, 3.0);
/// let result = drop_test(&main, &config).unwrap();
/// assert!(result.summary.max_stroke_m < main.strut.max_stroke_m);
/// assert!(result.summary.rebound_speed_m_s < 3.0);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DropTestConfig {
    /// Rigid (sprung) mass M riding on the attachment, kg. Default: the leg's static tire
    /// load / g \[D\] (1,928 kg main, 681 kg nose) — conservative by the unsprung mass.
    pub sprung_mass_kg: f64,
    /// Sink rate at first tire contact (downward speed of the whole leg), m/s, ≥ 0. The
    /// certification design sink rate is 3.05 m/s (10 ft/s, CS 25.473) \[S\].
    pub sink_rate_m_s: f64,
    /// Wing lift during the impact as a fraction of the dropped weight (M + m_u)·g, acting on
    /// the sprung mass, in [0, 1.5]. Default 1.0 (lift = weight, CS 25.473 / 25.723) \[S\].
    pub lift_ratio: f64,
    /// Gravity, m/s². Default 9.80665 \[S\] (docs/model.md §2).
    pub gravity_m_s2: f64,
    /// Simulated time after first contact, s. Default 0.6 \[E\]: compression, rebound and
    /// top-out of a 1–3 m/s drop of the reference legs.
    pub duration_s: f64,
    /// RK4 step, s. Default 1e-5 \[E\] (ten times finer than the simulator's reference step, so
    /// the energy audit closes to well under 0.1 %).
    pub step_s: f64,
    /// Interval between recorded samples, s. Default 5e-4 \[E\] (2,000 samples per second).
    pub record_interval_s: f64,
}

impl DropTestConfig {
    /// A drop of a sprung mass at a sink rate, with the defaults above.
    ///
    /// ```
    /// let c = rollout_gear::DropTestConfig::new(1_000.0, 2.0);
    /// assert!(c.validate().is_ok());
    /// ```
    pub fn new(sprung_mass_kg: f64, sink_rate_m_s: f64) -> Self {
        Self {
            sprung_mass_kg,
            sink_rate_m_s,
            lift_ratio: 1.0,
            gravity_m_s2: STANDARD_GRAVITY_M_S2,
            duration_s: 0.6,
            step_s: 1e-5,
            record_interval_s: 5e-4,
        }
    }

    /// A drop of the mass whose weight is a leg's static tire load, M = load / g.
    ///
    /// ```
    /// let c = rollout_gear::DropTestConfig::for_static_load(18_909.0, 3.0);
    /// assert!((c.sprung_mass_kg * 9.80665 - 18_909.0).abs() < 1e-9);
    /// ```
    pub fn for_static_load(load_n: f64, sink_rate_m_s: f64) -> Self {
        Self::new(load_n / STANDARD_GRAVITY_M_S2, sink_rate_m_s)
    }

    /// Checks mass, gravity, duration, step and record interval > 0, sink rate ≥ 0, lift
    /// ratio in [0, 1.5] and step ≤ duration.
    pub fn validate(&self) -> Result<(), GearError> {
        use crate::limits as l;
        l::DROP_SPRUNG_MASS_KG.check(self.sprung_mass_kg)?;
        l::DROP_SINK_RATE_M_S.check(self.sink_rate_m_s)?;
        l::DROP_LIFT_RATIO.check(self.lift_ratio)?;
        l::DROP_GRAVITY_M_S2.check(self.gravity_m_s2)?;
        l::DROP_DURATION_S.check(self.duration_s)?;
        l::DROP_STEP_S.check(self.step_s)?;
        in_range(
            l::DROP_STEP_S.field,
            self.step_s,
            l::DROP_STEP_S.min,
            self.duration_s,
        )?;
        l::DROP_RECORD_INTERVAL_S.check(self.record_interval_s)?;
        // Bounded work and memory: the step and the record interval must not be so fine
        // against the duration that the run would take hours or the record gigabytes.
        let steps_floor_s = self.duration_s / l::DROP_MAX_STEPS;
        if self.step_s < steps_floor_s {
            return Err(GearError::OutOfRange {
                name: l::DROP_STEP_S.field,
                value: self.step_s,
                min: steps_floor_s,
                max: self.duration_s,
            });
        }
        let record_floor_s = self.duration_s / l::DROP_MAX_SAMPLES;
        if self.record_interval_s < record_floor_s {
            return Err(GearError::OutOfRange {
                name: l::DROP_RECORD_INTERVAL_S.field,
                value: self.record_interval_s,
                min: record_floor_s,
                max: l::DROP_RECORD_INTERVAL_S.max,
            });
        }
        Ok(())
    }
}

/// One recorded instant of a drop test.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DropSample {
    /// Time since first tire contact, s.
    pub time_s: f64,
    /// Attachment (sprung-mass) height above the ground, m.
    pub sprung_height_m: f64,
    /// Sprung-mass vertical velocity, m/s, up positive.
    pub sprung_velocity_m_s: f64,
    /// Axle (unsprung-mass) height, m.
    pub axle_height_m: f64,
    /// Axle vertical velocity, m/s, up positive.
    pub axle_velocity_m_s: f64,
    /// Stroke, m.
    pub stroke_m: f64,
    /// Stroke rate, m/s, compression positive.
    pub stroke_rate_m_s: f64,
    /// Total strut force, N (compression positive).
    pub strut_force_n: f64,
    /// Air-spring force, N.
    pub air_force_n: f64,
    /// Orifice damping force, N.
    pub orifice_force_n: f64,
    /// Seal-friction force, N.
    pub friction_force_n: f64,
    /// End-stop force, N.
    pub end_stop_force_n: f64,
    /// Tire normal load (ground reaction), N.
    pub tire_load_n: f64,
    /// Tire deflection, m.
    pub tire_deflection_m: f64,
    /// Elastic energy stored in the leg (gas, stops, tire), J.
    pub spring_energy_j: f64,
    /// Energy dissipated by the orifice since contact, J.
    pub orifice_energy_j: f64,
    /// Energy dissipated by seal friction since contact, J.
    pub friction_energy_j: f64,
    /// Energy dissipated by tire damping since contact, J.
    pub tire_damping_energy_j: f64,
    /// Energy dissipated by end-stop damping since contact, J.
    pub end_stop_energy_j: f64,
    /// Work done on the strut, ∫F_s·ṡ dt since contact, J.
    pub strut_work_j: f64,
    /// Kinetic + potential (gravity and lift) energy lost since contact, J.
    pub mechanical_energy_lost_j: f64,
}

/// The figures of merit of a drop test.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct DropSummary {
    /// Sprung mass, kg.
    pub sprung_mass_kg: f64,
    /// Sink rate at contact, m/s.
    pub impact_speed_m_s: f64,
    /// Lift on the sprung mass, N.
    pub lift_n: f64,
    /// Peak strut force, N (the efficiency's "peak load").
    pub peak_strut_force_n: f64,
    /// Peak tire normal load (ground reaction), N.
    pub peak_tire_load_n: f64,
    /// Maximum stroke, m.
    pub max_stroke_m: f64,
    /// Minimum stroke, m (≤ 0 only by extension-stop penetration).
    pub min_stroke_m: f64,
    /// Time of the maximum stroke after contact, s.
    pub time_of_max_stroke_s: f64,
    /// Maximum tire deflection, m.
    pub max_tire_deflection_m: f64,
    /// Energy absorbed by the strut up to the maximum stroke, ∫F_s ds, J.
    pub absorbed_energy_j: f64,
    /// Shock-absorber efficiency = absorbed energy / (peak strut force × max stroke), -.
    pub efficiency: f64,
    /// Gear load factor = peak tire load / (M·g), -.
    pub load_factor: f64,
    /// Largest upward speed of the sprung mass after the impact, m/s (0 if it never rises).
    pub rebound_speed_m_s: f64,
    /// Kinetic + potential (gravity and lift) energy lost over the run, J.
    pub mechanical_energy_lost_j: f64,
    /// Energy dissipated (orifice + friction + tire damping + end stops), J.
    pub dissipated_energy_j: f64,
    /// Elastic energy stored at the end minus at contact, J.
    pub stored_energy_gain_j: f64,
    /// Energy-balance residual: lost − dissipated − stored gain, J (≈ 0).
    pub energy_balance_error_j: f64,
}

/// Histories and summary of a drop test.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct DropTestResult {
    /// Recorded samples, from contact (t = 0) to the end of the run.
    pub samples: Vec<DropSample>,
    /// Figures of merit.
    pub summary: DropSummary,
}

/// Rig state: sprung mass, leg, and the running integrals of the dissipated powers.
#[derive(Clone, Copy, Debug, Default)]
struct RigState {
    height_m: f64,
    velocity_m_s: f64,
    leg: GearLegState,
    orifice_j: f64,
    friction_j: f64,
    tire_j: f64,
    stop_j: f64,
    strut_work_j: f64,
}

impl Add for RigState {
    type Output = Self;
    fn add(self, r: Self) -> Self {
        Self {
            height_m: self.height_m + r.height_m,
            velocity_m_s: self.velocity_m_s + r.velocity_m_s,
            leg: self.leg + r.leg,
            orifice_j: self.orifice_j + r.orifice_j,
            friction_j: self.friction_j + r.friction_j,
            tire_j: self.tire_j + r.tire_j,
            stop_j: self.stop_j + r.stop_j,
            strut_work_j: self.strut_work_j + r.strut_work_j,
        }
    }
}

impl Mul<f64> for RigState {
    type Output = Self;
    fn mul(self, k: f64) -> Self {
        Self {
            height_m: self.height_m * k,
            velocity_m_s: self.velocity_m_s * k,
            leg: self.leg * k,
            orifice_j: self.orifice_j * k,
            friction_j: self.friction_j * k,
            tire_j: self.tire_j * k,
            stop_j: self.stop_j * k,
            strut_work_j: self.strut_work_j * k,
        }
    }
}

/// The rig's physics: the leg below a rigid mass with gravity and a constant lift.
struct Rig<'a> {
    leg: &'a GearLegParams,
    mass_kg: f64,
    lift_n: f64,
    gravity_m_s2: f64,
}

impl Rig<'_> {
    fn leg_output(&self, s: &RigState) -> GearLegOutput {
        let kin = LegKinematics {
            attachment_height_m: s.height_m,
            attachment_velocity_m_s: s.velocity_m_s,
            longitudinal_force_n: 0.0,
        };
        leg_derivative(self.leg, &s.leg, &kin, self.gravity_m_s2)
    }

    fn derivative(&self, s: &RigState) -> RigState {
        let out = self.leg_output(s);
        RigState {
            height_m: s.velocity_m_s,
            velocity_m_s: (out.strut_force_n + self.lift_n - self.mass_kg * self.gravity_m_s2)
                / self.mass_kg,
            leg: out.derivative,
            orifice_j: out.orifice_power_w,
            friction_j: out.friction_power_w,
            tire_j: out.tire_damping_power_w,
            stop_j: out.end_stop_power_w,
            strut_work_j: out.strut_force_n * out.stroke_rate_m_s,
        }
    }

    fn rk4_step(&self, s: RigState, h: f64) -> RigState {
        let k1 = self.derivative(&s);
        let k2 = self.derivative(&(s + k1 * (0.5 * h)));
        let k3 = self.derivative(&(s + k2 * (0.5 * h)));
        let k4 = self.derivative(&(s + k3 * h));
        s + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0)
    }

    /// Kinetic + gravitational + lift potential energy (heights from the ground), J.
    fn mechanical_energy_j(&self, s: &RigState) -> f64 {
        let m_u = self.leg.unsprung_mass_kg;
        0.5 * self.mass_kg * s.velocity_m_s * s.velocity_m_s
            + 0.5 * m_u * s.leg.axle_velocity_m_s * s.leg.axle_velocity_m_s
            + (self.mass_kg * self.gravity_m_s2 - self.lift_n) * s.height_m
            + m_u * self.gravity_m_s2 * s.leg.axle_height_m
    }

    fn sample(&self, time_s: f64, s: &RigState, out: &GearLegOutput, e0: f64) -> DropSample {
        DropSample {
            time_s,
            sprung_height_m: s.height_m,
            sprung_velocity_m_s: s.velocity_m_s,
            axle_height_m: s.leg.axle_height_m,
            axle_velocity_m_s: s.leg.axle_velocity_m_s,
            stroke_m: out.stroke_m,
            stroke_rate_m_s: out.stroke_rate_m_s,
            strut_force_n: out.strut_force_n,
            air_force_n: out.strut_forces.air_n,
            orifice_force_n: out.strut_forces.orifice_n,
            friction_force_n: out.strut_forces.friction_n,
            end_stop_force_n: out.strut_forces.end_stop_n,
            tire_load_n: out.tire_normal_load_n,
            tire_deflection_m: out.tire_deflection_m,
            spring_energy_j: out.spring_energy_j,
            orifice_energy_j: s.orifice_j,
            friction_energy_j: s.friction_j,
            tire_damping_energy_j: s.tire_j,
            end_stop_energy_j: s.stop_j,
            strut_work_j: s.strut_work_j,
            mechanical_energy_lost_j: e0 - self.mechanical_energy_j(s),
        }
    }
}

/// Runs a drop test of one leg.
///
/// At t = 0 the tire just touches the ground (δ = 0) and the whole leg descends at the sink
/// rate, the strut hanging at its extension stop in the internal equilibrium of the falling
/// system (strut force −m_u·L/(M + m_u), ṡ = 0). The sprung mass obeys
/// M·ḧ = F_s + L − M·g, the leg [`leg_derivative`]; fixed-step RK4 at `config.step_s`.
///
/// Errors: invalid leg parameters or configuration; [`GearError::Diverged`] if the
/// integration produces a non-finite value.
pub fn drop_test(
    params: &GearLegParams,
    config: &DropTestConfig,
) -> Result<DropTestResult, GearError> {
    params.validate()?;
    config.validate()?;
    let m_u = params.unsprung_mass_kg;
    let total_mass = config.sprung_mass_kg + m_u;
    let lift = config.lift_ratio * total_mass * config.gravity_m_s2;
    let rig = Rig {
        leg: params,
        mass_kg: config.sprung_mass_kg,
        lift_n: lift,
        gravity_m_s2: config.gravity_m_s2,
    };
    let initial_strut_force = -m_u * lift / total_mass;
    let s0 = params.strut.static_stroke_m(initial_strut_force);
    let axle0 = params.tire.unloaded_radius_m;
    let mut state = RigState {
        height_m: axle0 + params.extended_length_m - s0,
        velocity_m_s: -config.sink_rate_m_s,
        leg: GearLegState {
            axle_height_m: axle0,
            axle_velocity_m_s: -config.sink_rate_m_s,
            ..GearLegState::default()
        },
        ..RigState::default()
    };

    let steps = (config.duration_s / config.step_s).round().max(1.0) as usize;
    let record_every = (config.record_interval_s / config.step_s).round().max(1.0) as usize;
    let e0 = rig.mechanical_energy_j(&state);
    let out0 = rig.leg_output(&state);
    let stored0 = out0.spring_energy_j;
    let mut samples = Vec::with_capacity(steps / record_every + 2);
    samples.push(rig.sample(0.0, &state, &out0, e0));

    let mut peak_strut: f64 = out0.strut_force_n;
    let mut peak_tire: f64 = out0.tire_normal_load_n;
    let mut max_stroke = out0.stroke_m;
    let mut min_stroke = out0.stroke_m;
    let mut t_max_stroke = 0.0;
    let mut work_at_max = 0.0;
    let mut max_deflection = out0.tire_deflection_m;
    let mut rebound: f64 = 0.0;
    let mut out = out0;
    for i in 1..=steps {
        state = rig.rk4_step(state, config.step_s);
        let t = i as f64 * config.step_s;
        out = rig.leg_output(&state);
        if !(state.height_m.is_finite()
            && state.velocity_m_s.is_finite()
            && state.leg.axle_height_m.is_finite()
            && state.leg.axle_velocity_m_s.is_finite()
            && out.strut_force_n.is_finite())
        {
            return Err(GearError::Diverged { time_s: t });
        }
        peak_strut = peak_strut.max(out.strut_force_n);
        peak_tire = peak_tire.max(out.tire_normal_load_n);
        if out.stroke_m > max_stroke {
            max_stroke = out.stroke_m;
            t_max_stroke = t;
            work_at_max = state.strut_work_j;
        }
        min_stroke = min_stroke.min(out.stroke_m);
        max_deflection = max_deflection.max(out.tire_deflection_m);
        rebound = rebound.max(state.velocity_m_s);
        if i % record_every == 0 || i == steps {
            samples.push(rig.sample(t, &state, &out, e0));
        }
    }

    let lost = e0 - rig.mechanical_energy_j(&state);
    let dissipated = state.orifice_j + state.friction_j + state.tire_j + state.stop_j;
    let stored_gain = out.spring_energy_j - stored0;
    let efficiency = if peak_strut > 0.0 && max_stroke > 0.0 {
        work_at_max / (peak_strut * max_stroke)
    } else {
        0.0
    };
    let summary = DropSummary {
        sprung_mass_kg: config.sprung_mass_kg,
        impact_speed_m_s: config.sink_rate_m_s,
        lift_n: lift,
        peak_strut_force_n: peak_strut,
        peak_tire_load_n: peak_tire,
        max_stroke_m: max_stroke,
        min_stroke_m: min_stroke,
        time_of_max_stroke_s: t_max_stroke,
        max_tire_deflection_m: max_deflection,
        absorbed_energy_j: work_at_max,
        efficiency,
        load_factor: peak_tire / (config.sprung_mass_kg * config.gravity_m_s2),
        rebound_speed_m_s: rebound,
        mechanical_energy_lost_j: lost,
        dissipated_energy_j: dissipated,
        stored_energy_gain_j: stored_gain,
        energy_balance_error_j: lost - dissipated - stored_gain,
    };
    Ok(DropTestResult { samples, summary })
}
