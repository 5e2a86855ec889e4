//! One gear leg: airframe attachment → strut → unsprung mass → tire spring → ground, along the
//! vertical strut axis; its presets, static equilibrium and pure derivative function.

use crate::error::GearError;
use crate::strut::{StrutForces, StrutParams};
use crate::tire::TireSpringParams;
use crate::track::{TrackGeometry, MAIN_HALF_TRACK_EXTENDED_M};
use crate::walk::GearWalkParams;
use core::ops::{Add, Mul};
use serde::{Deserialize, Serialize};

/// CG height above the ground with the struts fully extended and the tires just touching
/// (unloaded), m \[E\] (docs/model.md §2).
pub const CG_HEIGHT_STRUTS_EXTENDED_M: f64 = 1.40;
/// Depth of every gear attachment (trunnion) below the CG, body z, m \[E\]: at the lower skin of
/// a low wing / the fuselage keel of a light business jet. With
/// [`CG_HEIGHT_STRUTS_EXTENDED_M`] it fixes the extended lengths (see
/// [`GearLegParams::reference_main`]).
pub const ATTACHMENT_DEPTH_BELOW_CG_M: f64 = 0.40;
/// Nose-gear distance ahead of the CG, ln, m \[T\] (docs/model.md §2).
pub const NOSE_GEAR_AHEAD_OF_CG_M: f64 = 4.19;
/// Main-gear distance behind the CG, lm, m \[D\] (docs/model.md §2, static moment balance).
pub const MAIN_GEAR_BEHIND_CG_M: f64 = 0.740;
/// Main-gear unsprung mass (strut lower part, wheel, tire, brake), kg \[E\] (docs/model.md §7.1).
pub const MAIN_UNSPRUNG_MASS_KG: f64 = 40.0;
/// Nose-gear unsprung mass, kg \[E\] (docs/model.md §7.1).
pub const NOSE_UNSPRUNG_MASS_KG: f64 = 15.0;
/// Static normal load on each main wheel, N \[T\] (docs/model.md §2).
pub const MAIN_STATIC_LOAD_N: f64 = 18_909.0;
/// Static normal load on the nose wheel, N \[T\] (docs/model.md §2).
pub const NOSE_STATIC_LOAD_N: f64 = 6_679.0;
/// Standard gravity, m/s² (docs/model.md §2).
pub const STANDARD_GRAVITY_M_S2: f64 = 9.80665;

/// Parameters of one gear leg.
///
/// Geometry along the (vertical) strut axis, heights above the ground, up positive:
/// stroke s = `extended_length_m` − (attachment height − axle height), tire deflection
/// δ = `tire.unloaded_radius_m` − axle height.
///
/// ```
/// use rollout_gear::GearLegParams;
/// let main = GearLegParams::reference_main();
/// main.validate().unwrap();
/// // Struts extended, tire touching: the CG is 1.40 m up and the attachment 0.40 m below it.
/// let attachment_height = main.tire.unloaded_radius_m + main.extended_length_m;
/// assert!((attachment_height + main.attachment_body_m[2] - 1.40).abs() < 1e-12);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearLegParams {
    /// The oleo-pneumatic strut.
    pub strut: StrutParams,
    /// The tire's vertical spring-damper and unloaded radius.
    pub tire: TireSpringParams,
    /// Unsprung mass between strut and tire, kg. Main 40, nose 15 \[E\] (docs/model.md §7.1).
    pub unsprung_mass_kg: f64,
    /// Attachment point from the CG in body axes (x forward, y right, z down), m.
    /// Main (right leg) [−0.740, +1.255, 0.40], nose [4.19, 0, 0.40]: x from ln \[T\] / lm \[D\],
    /// y the extended half-track \[T\], z = [`ATTACHMENT_DEPTH_BELOW_CG_M`] \[E\].
    pub attachment_body_m: [f64; 3],
    /// Attachment point to axle at full extension, along the strut, m. Main 0.7205, nose 0.797
    /// \[D\]: 1.40 (CG height, struts extended) − 0.40 (attachment depth) − tire radius.
    pub extended_length_m: f64,
    /// Half-track as a function of stroke. Main: tripod 1.255 → 1.605 m \[T\]; nose: fixed 0.
    pub track: TrackGeometry,
    /// Fore-aft gear-walk compliance of the axle; `None` (default) = rigid fore-aft.
    pub gear_walk: Option<GearWalkParams>,
}

/// The state of one leg (integrated by the caller): heights above the ground, up positive.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GearLegState {
    /// Axle (unsprung-mass) height above the ground, m.
    pub axle_height_m: f64,
    /// Axle vertical velocity, m/s, up positive.
    pub axle_velocity_m_s: f64,
    /// Gear-walk fore-aft axle displacement relative to the strut, m, forward positive
    /// (stays 0 without gear walk).
    pub walk_m: f64,
    /// Gear-walk displacement rate, m/s, forward positive.
    pub walk_rate_m_s: f64,
}

impl Add for GearLegState {
    type Output = Self;
    #[inline]
    fn add(self, rhs: Self) -> Self {
        Self {
            axle_height_m: self.axle_height_m + rhs.axle_height_m,
            axle_velocity_m_s: self.axle_velocity_m_s + rhs.axle_velocity_m_s,
            walk_m: self.walk_m + rhs.walk_m,
            walk_rate_m_s: self.walk_rate_m_s + rhs.walk_rate_m_s,
        }
    }
}

impl Mul<f64> for GearLegState {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            axle_height_m: self.axle_height_m * k,
            axle_velocity_m_s: self.axle_velocity_m_s * k,
            walk_m: self.walk_m * k,
            walk_rate_m_s: self.walk_rate_m_s * k,
        }
    }
}

/// Motion of the airframe attachment point and the ground force that drives gear walk.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct LegKinematics {
    /// Attachment-point height above the ground, m.
    pub attachment_height_m: f64,
    /// Attachment-point vertical velocity, m/s, up positive.
    pub attachment_velocity_m_s: f64,
    /// Longitudinal ground force on the tire, body x, N (braking < 0); drives gear walk and
    /// is passed through unchanged to [`GearLegOutput::longitudinal_force_on_airframe_n`]
    /// when gear walk is off. The caller sets it to 0 when the tire is off the ground.
    pub longitudinal_force_n: f64,
}

/// Everything the leg produces at one instant.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct GearLegOutput {
    /// Time derivative of the state.
    pub derivative: GearLegState,
    /// Strut force on the airframe at the attachment, N, up positive (= compressive force).
    pub strut_force_n: f64,
    /// Normal load at the tire contact, N, ≥ 0.
    pub tire_normal_load_n: f64,
    /// Stroke from full extension, m (slightly outside [0, s_max] only by end-stop penetration).
    pub stroke_m: f64,
    /// Stroke rate, m/s, compression positive.
    pub stroke_rate_m_s: f64,
    /// Tire deflection, m (negative = tire off the ground by that gap).
    pub tire_deflection_m: f64,
    /// Half-track at this stroke, m.
    pub half_track_m: f64,
    /// Orifice dissipation, W (≥ 0).
    pub orifice_power_w: f64,
    /// Seal-friction dissipation, W (≥ 0).
    pub friction_power_w: f64,
    /// Tire vertical damping dissipation, W (≥ 0).
    pub tire_damping_power_w: f64,
    /// End-stop damping dissipation, W (≥ 0; zero away from the stops).
    pub end_stop_power_w: f64,
    /// Gear-walk damping dissipation, W (≥ 0; zero without gear walk).
    pub walk_damping_power_w: f64,
    /// Fore-aft axle velocity relative to the airframe from gear walk, m/s (0 if off).
    pub walk_velocity_m_s: f64,
    /// Fore-aft force the leg applies to the airframe, body x, N: the gear-walk spring and
    /// damper force with gear walk, else the ground force itself.
    pub longitudinal_force_on_airframe_n: f64,
    /// Elastic energy stored in the leg (gas spring from full extension, end stops, tire,
    /// gear-walk spring), J — for energy audits ([`leg_derivative`]; NaN from [`leg_dynamics`]).
    pub spring_energy_j: f64,
    /// The strut force split into air, orifice, friction and end-stop parts.
    pub strut_forces: StrutForces,
}

/// The static equilibrium of a leg on the ground under a given tire load.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct StaticEquilibrium {
    /// Normal load at the tire contact, N.
    pub tire_load_n: f64,
    /// Strut force = tire load − unsprung weight, N.
    pub strut_force_n: f64,
    /// Static stroke, m.
    pub stroke_m: f64,
    /// Gas pressure at that stroke, Pa.
    pub air_pressure_pa: f64,
    /// Tire deflection F/k_t, m.
    pub tire_deflection_m: f64,
    /// Axle height above the ground, m.
    pub axle_height_m: f64,
    /// Attachment height above the ground, m.
    pub attachment_height_m: f64,
    /// Half-track at the static stroke, m.
    pub half_track_m: f64,
}

impl GearLegParams {
    /// The reference aircraft's right main gear (docs/model.md §2, §7.1, §7.2): the main strut,
    /// the 22x5.75-12 tire, 40 kg unsprung, tripod track 1.255 → 1.605 m, no gear walk.
    ///
    /// Geometry derivation \[D\]: struts extended and tires touching unloaded, the CG is
    /// 1.40 m \[E\] above the ground and the attachment 0.40 m \[E\] below the CG, i.e. 1.00 m up;
    /// the axle is at the unloaded tire radius 0.2795 m, so the extended length is
    /// 1.00 − 0.2795 = 0.7205 m. The nose leg uses the same attachment depth, so the aircraft
    /// stands level on extended struts; in static equilibrium the main attachment sinks by
    /// 0.177 m (stroke) + 0.024 m (tire) and the nose one by 0.176 + 0.019 m, so it stays
    /// within 0.1° of level (pitch over the 4.93 m wheelbase).
    ///
    /// ```
    /// let main = rollout_gear::GearLegParams::reference_main();
    /// assert!((main.extended_length_m - (1.40 - 0.40 - 0.559 / 2.0)).abs() < 1e-12);
    /// ```
    pub fn reference_main() -> Self {
        let tire = TireSpringParams::reference_main();
        Self {
            strut: StrutParams::reference_main(),
            extended_length_m: extended_length_for(&tire),
            tire,
            unsprung_mass_kg: MAIN_UNSPRUNG_MASS_KG,
            attachment_body_m: [
                -MAIN_GEAR_BEHIND_CG_M,
                MAIN_HALF_TRACK_EXTENDED_M,
                ATTACHMENT_DEPTH_BELOW_CG_M,
            ],
            track: TrackGeometry::reference_tripod(),
            gear_walk: None,
        }
    }

    /// The reference aircraft's nose gear: nose strut, 16x4.4 tire, 15 kg unsprung, on the
    /// centreline 4.19 m ahead of the CG; extended length 1.00 − 0.203 = 0.797 m \[D\] (see
    /// [`reference_main`](Self::reference_main)).
    ///
    /// ```
    /// let nose = rollout_gear::GearLegParams::reference_nose();
    /// assert!(nose.validate().is_ok());
    /// assert_eq!(nose.half_track_m(0.1).to_bits(), 0.0_f64.to_bits());
    /// ```
    pub fn reference_nose() -> Self {
        let tire = TireSpringParams::reference_nose();
        Self {
            strut: StrutParams::reference_nose(),
            extended_length_m: extended_length_for(&tire),
            tire,
            unsprung_mass_kg: NOSE_UNSPRUNG_MASS_KG,
            attachment_body_m: [NOSE_GEAR_AHEAD_OF_CG_M, 0.0, ATTACHMENT_DEPTH_BELOW_CG_M],
            track: TrackGeometry::Fixed { half_track_m: 0.0 },
            gear_walk: None,
        }
    }

    /// The same leg on the other side of the aircraft: the attachment's body y negated (the
    /// half-track stays a positive distance from the centreline).
    pub fn mirrored(&self) -> Self {
        let mut p = self.clone();
        p.attachment_body_m[1] = -p.attachment_body_m[1];
        p
    }

    /// Checks every part (strut, tire, track, gear walk), the unsprung mass (> 0), the
    /// attachment coordinates (finite) and that the leg is longer than the stroke.
    pub fn validate(&self) -> Result<(), GearError> {
        self.strut.validate()?;
        self.tire.validate()?;
        self.track.validate()?;
        if let Some(w) = &self.gear_walk {
            w.validate()?;
        }
        crate::limits::UNSPRUNG_MASS_KG.check(self.unsprung_mass_kg)?;
        for (name, v) in [
            ("attachment_body_m[0]", self.attachment_body_m[0]),
            ("attachment_body_m[1]", self.attachment_body_m[1]),
            ("attachment_body_m[2]", self.attachment_body_m[2]),
        ] {
            crate::limits::ATTACHMENT_BODY_M.check_as(name, v)?;
        }
        crate::limits::EXTENDED_LENGTH_M.check(self.extended_length_m)?;
        if self.extended_length_m <= self.strut.max_stroke_m {
            return Err(GearError::LegShorterThanStroke {
                extended_length_m: self.extended_length_m,
                max_stroke_m: self.strut.max_stroke_m,
            });
        }
        Ok(())
    }

    /// Half-track at a stroke, m (see [`TrackGeometry::half_track_m`]).
    #[inline]
    pub fn half_track_m(&self, stroke_m: f64) -> f64 {
        self.track.half_track_m(stroke_m, self.strut.max_stroke_m)
    }

    /// Stroke from the attachment and axle heights: s = L_ext − (h_att − h_axle), m.
    #[inline]
    pub fn stroke_m(&self, attachment_height_m: f64, axle_height_m: f64) -> f64 {
        self.extended_length_m - (attachment_height_m - axle_height_m)
    }

    /// The full static equilibrium of the leg standing on the ground under a tire load
    /// `load_n` (N, clamped to ≥ 0), with gravity g = 9.80665 m/s²: the strut carries the
    /// tire load minus the unsprung weight, F_s = F_t − m_u·g, at the stroke that inverts the
    /// polytropic law (friction is zero at rest); the tire deflects F_t/k_t.
    ///
    /// ```
    /// use rollout_gear::{GearLegParams, MAIN_STATIC_LOAD_N};
    /// let main = GearLegParams::reference_main();
    /// let eq = main.static_equilibrium(MAIN_STATIC_LOAD_N);
    /// assert!(eq.stroke_m > 0.0 && eq.stroke_m < main.strut.max_stroke_m);
    /// ```
    pub fn static_equilibrium(&self, load_n: f64) -> StaticEquilibrium {
        self.static_equilibrium_with_gravity(load_n, STANDARD_GRAVITY_M_S2)
    }

    /// The largest static tire load the leg can carry on its air spring, N: the air force at
    /// full stroke plus the unsprung weight (g = 9.80665 m/s²). Beyond it the strut sits on its
    /// end stop and a static "equilibrium" is a bottomed strut, not a gear state.
    pub fn max_static_load_n(&self) -> f64 {
        self.strut.air_force_n(self.strut.max_stroke_m)
            + self.unsprung_mass_kg * STANDARD_GRAVITY_M_S2
    }

    /// Checks a static tire load against `[0, max_static_load_n()]`, reported as `load_n`.
    pub fn check_static_load(&self, load_n: f64) -> Result<(), GearError> {
        crate::error::in_range("load_n", load_n, 0.0, self.max_static_load_n())
    }

    /// [`static_equilibrium`](Self::static_equilibrium) with an explicit gravity, m/s².
    pub fn static_equilibrium_with_gravity(
        &self,
        load_n: f64,
        gravity_m_s2: f64,
    ) -> StaticEquilibrium {
        let load = load_n.max(0.0);
        let strut_force = load - self.unsprung_mass_kg * gravity_m_s2;
        let stroke = self.strut.static_stroke_m(strut_force);
        let deflection = self.tire.static_deflection_m(load);
        let axle = self.tire.unloaded_radius_m - deflection;
        StaticEquilibrium {
            tire_load_n: load,
            strut_force_n: strut_force,
            stroke_m: stroke,
            air_pressure_pa: self.strut.air_pressure_pa(stroke),
            tire_deflection_m: deflection,
            axle_height_m: axle,
            attachment_height_m: axle + self.extended_length_m - stroke,
            half_track_m: self.half_track_m(stroke),
        }
    }

    /// A state at rest in which the strut carries `load_n` minus the unsprung weight at its
    /// static stroke, with the axle placed below the given attachment height accordingly
    /// (g = 9.80665 m/s²).
    ///
    /// With `attachment_height_m` = [`static_equilibrium`](Self::static_equilibrium)`(load_n)
    /// .attachment_height_m` this is the leg's full static equilibrium on the ground. With
    /// `load_n = 0` it is a leg hanging in the air below the attachment (the strut held at the
    /// extension stop by its precharge and the unsprung weight), the state before touchdown.
    ///
    /// ```
    /// use rollout_gear::{GearLegParams, MAIN_STATIC_LOAD_N};
    /// let main = GearLegParams::reference_main();
    /// let h = main.static_equilibrium(MAIN_STATIC_LOAD_N).attachment_height_m;
    /// let state = main.static_state(MAIN_STATIC_LOAD_N, h);
    /// assert!(state.axle_velocity_m_s.abs() < 1e-15);
    /// ```
    pub fn static_state(&self, load_n: f64, attachment_height_m: f64) -> GearLegState {
        let load = load_n.max(0.0);
        let strut_force = load - self.unsprung_mass_kg * STANDARD_GRAVITY_M_S2;
        let stroke = self.strut.static_stroke_m(strut_force);
        GearLegState {
            axle_height_m: attachment_height_m - self.extended_length_m + stroke,
            ..GearLegState::default()
        }
    }
}

/// Extended strut length from the CG height (struts extended), the attachment depth below the
/// CG and the tire radius \[D\].
impl GearLegParams {
    /// Energy stored in the leg's springs at `state` with stroke `stroke_m` \[J\]: the gas
    /// spring (polytropic, [`StrutParams::air_energy_j`]), the end stops, the tire's vertical
    /// spring (deflection R − h_axle) and the gear-walk spring ½·k_w·x_w². What
    /// [`leg_derivative`] reports as `spring_energy_j`.
    pub fn spring_energy_j(&self, state: &GearLegState, stroke_m: f64) -> f64 {
        let deflection = self.tire.unloaded_radius_m - state.axle_height_m;
        let walk_energy = match &self.gear_walk {
            Some(w) => {
                let (k, _) = w.stiffness_and_damping(self.unsprung_mass_kg);
                0.5 * k * state.walk_m * state.walk_m
            }
            None => 0.0,
        };
        self.strut.air_energy_j(stroke_m)
            + self.strut.stop_energy_j(stroke_m)
            + self.tire.spring_energy_j(deflection)
            + walk_energy
    }
}

fn extended_length_for(tire: &TireSpringParams) -> f64 {
    CG_HEIGHT_STRUTS_EXTENDED_M - ATTACHMENT_DEPTH_BELOW_CG_M - tire.unloaded_radius_m
}

/// The leg's derivative and forces (pure): with stroke s = L_ext − (h_att − h_axle),
/// ṡ = v_axle − v_att, tire deflection δ = R − h_axle, δ̇ = −v_axle,
///
/// - strut force F_s(s, ṡ) ([`StrutParams::forces`]) on the airframe (up) and the axle (down),
/// - tire load F_t = max(0, k_t·δ + c_t·δ̇) for δ > 0, else 0,
/// - unsprung mass: m_u·ḧ_axle = F_t − F_s − m_u·g,
/// - gear walk (if on): m_u·ẍ_w = F_x − k_w·x_w − c_w·ẋ_w, the airframe receiving k_w·x_w + c_w·ẋ_w.
///
/// ```
/// use rollout_gear::{leg_derivative, GearLegParams, LegKinematics, MAIN_STATIC_LOAD_N};
/// let main = GearLegParams::reference_main();
/// let eq = main.static_equilibrium(MAIN_STATIC_LOAD_N);
/// let state = main.static_state(MAIN_STATIC_LOAD_N, eq.attachment_height_m);
/// let kin = LegKinematics { attachment_height_m: eq.attachment_height_m, ..Default::default() };
/// let out = leg_derivative(&main, &state, &kin, 9.80665);
/// // At rest in equilibrium: no acceleration, the tire carries the static load.
/// assert!(out.derivative.axle_velocity_m_s.abs() < 1e-6);
/// assert!((out.tire_normal_load_n - MAIN_STATIC_LOAD_N).abs() < 1e-6);
/// ```
pub fn leg_derivative(
    params: &GearLegParams,
    state: &GearLegState,
    kin: &LegKinematics,
    gravity_m_s2: f64,
) -> GearLegOutput {
    let mut out = leg_dynamics(params, state, kin, gravity_m_s2);
    out.spring_energy_j = params.spring_energy_j(state, out.stroke_m);
    out
}

/// [`leg_derivative`] without the stored spring energy, which only an energy audit needs: the
/// derivative and every other output are the same, bit for bit; `spring_energy_j` is NaN
/// (compute it with [`GearLegParams::spring_energy_j`] where the audit samples it). This is
/// the integrator's hot path: the energy costs a logarithm and an exponential per call.
///
/// ```
/// use rollout_gear::{leg_derivative, leg_dynamics, GearLegParams, LegKinematics, MAIN_STATIC_LOAD_N};
/// let main = GearLegParams::reference_main();
/// let eq = main.static_equilibrium(MAIN_STATIC_LOAD_N);
/// let state = main.static_state(MAIN_STATIC_LOAD_N, eq.attachment_height_m);
/// let kin = LegKinematics { attachment_height_m: eq.attachment_height_m - 0.01, ..Default::default() };
/// let full = leg_derivative(&main, &state, &kin, 9.80665);
/// let fast = leg_dynamics(&main, &state, &kin, 9.80665);
/// assert_eq!(full.derivative, fast.derivative);
/// assert!(fast.spring_energy_j.is_nan());
/// assert_eq!(main.spring_energy_j(&state, fast.stroke_m), full.spring_energy_j);
/// ```
pub fn leg_dynamics(
    params: &GearLegParams,
    state: &GearLegState,
    kin: &LegKinematics,
    gravity_m_s2: f64,
) -> GearLegOutput {
    let stroke = params.stroke_m(kin.attachment_height_m, state.axle_height_m);
    let stroke_rate = state.axle_velocity_m_s - kin.attachment_velocity_m_s;
    let strut = params.strut.forces(stroke, stroke_rate);
    let deflection = params.tire.unloaded_radius_m - state.axle_height_m;
    let tire = params.tire.force(deflection, -state.axle_velocity_m_s);
    let m = params.unsprung_mass_kg;
    let axle_accel = (tire.load_n - strut.total_n - m * gravity_m_s2) / m;

    let (walk_accel, walk_force, walk_power) = match &params.gear_walk {
        Some(w) => {
            let (k, c) = w.stiffness_and_damping(m);
            let damping = c * state.walk_rate_m_s;
            let force = k * state.walk_m + damping;
            (
                (kin.longitudinal_force_n - force) / m,
                force,
                damping * state.walk_rate_m_s,
            )
        }
        None => (0.0, kin.longitudinal_force_n, 0.0),
    };

    GearLegOutput {
        derivative: GearLegState {
            axle_height_m: state.axle_velocity_m_s,
            axle_velocity_m_s: axle_accel,
            walk_m: state.walk_rate_m_s,
            walk_rate_m_s: walk_accel,
        },
        strut_force_n: strut.total_n,
        tire_normal_load_n: tire.load_n,
        stroke_m: stroke,
        stroke_rate_m_s: stroke_rate,
        tire_deflection_m: deflection,
        half_track_m: params.half_track_m(stroke),
        orifice_power_w: strut.orifice_power_w,
        friction_power_w: strut.friction_power_w,
        tire_damping_power_w: tire.damping_power_w,
        end_stop_power_w: strut.end_stop_power_w,
        walk_damping_power_w: walk_power,
        walk_velocity_m_s: state.walk_rate_m_s,
        longitudinal_force_on_airframe_n: walk_force,
        spring_energy_j: f64::NAN,
        strut_forces: strut,
    }
}
