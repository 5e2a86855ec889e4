//! Physical ranges of every landing-gear parameter: one named [`Limit`] per field, its bounds
//! and their source. Validation reads the field path and the bounds from here, so a message
//! and these tables cannot disagree.
//!
//! The bounds are engineering judgement \[E\] unless tagged otherwise: wide enough for any
//! landing gear from a small UAV to a wide-body main leg, narrow enough that a typing error
//! (a 1e300 or 1e-300, a unit slip of 10³) is an input error rather than a run.

use crate::GearError;

/// The allowed closed range `[min, max]` of one parameter and the field path it is reported
/// under.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// Field path of the parameter in the crate's parameter structs, e.g. `strut.gas_volume_m3`.
    pub field: &'static str,
    /// Smallest physical value (included).
    pub min: f64,
    /// Largest physical value (included).
    pub max: f64,
}

impl Limit {
    /// A limit on `field` to `[min, max]`.
    pub const fn new(field: &'static str, min: f64, max: f64) -> Self {
        Self { field, min, max }
    }

    /// Whether `value` lies in `[min, max]` (NaN does not).
    pub fn contains(&self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }

    /// Checks `value` against the limit: a zero or negative value that must be positive gives
    /// [`GearError::NotPositive`], a negative one that must not be gives
    /// [`GearError::Negative`], any other value outside the bounds (NaN and infinities
    /// included) [`GearError::OutOfRange`].
    pub fn check(&self, value: f64) -> Result<(), GearError> {
        self.check_as(self.field, value)
    }

    /// [`check`](Self::check) reporting the value under another path (an array element).
    pub fn check_as(&self, field: &'static str, value: f64) -> Result<(), GearError> {
        if self.min > 0.0 && value <= 0.0 {
            crate::error::positive(field, value)?;
        } else if self.min == 0.0 && value < 0.0 {
            crate::error::non_negative(field, value)?;
        }
        crate::error::in_range(field, value, self.min, self.max)
    }
}

/// Air-piston area A_a, m²: [1e-5, 0.1] — a 3.6 mm to a 36 cm bore; the reference main strut
/// has 2.4e-3 \[E\].
pub const STRUT_AIR_AREA_M2: Limit = Limit::new("strut.air_area_m2", 1e-5, 0.1);
/// Hydraulic (oil-displacing) area A_h, m²: [1e-5, 0.1], as the air area \[E\].
pub const STRUT_HYDRAULIC_AREA_M2: Limit = Limit::new("strut.hydraulic_area_m2", 1e-5, 0.1);
/// Precharge pressure p0, Pa: [1e4, 5e7] — 0.1 to 500 bar; oleo precharges are 1–15 MPa \[S\],
/// 50 MPa is the rating of aircraft high-pressure hydraulic hardware \[E\].
pub const STRUT_PRECHARGE_PRESSURE_PA: Limit = Limit::new("strut.precharge_pressure_pa", 1e4, 5e7);
/// Extended gas volume V0, m³: [1e-7, 0.5] \[E\] (0.1 cm³ to 500 l).
pub const STRUT_GAS_VOLUME_M3: Limit = Limit::new("strut.gas_volume_m3", 1e-7, 0.5);
/// Maximum stroke s_max, m: [0.01, 1.5] \[E\] (wide-body main struts stroke about 0.5 m).
pub const STRUT_MAX_STROKE_M: Limit = Limit::new("strut.max_stroke_m", 0.01, 1.5);
/// Polytropic index n, [-]: [1, 1.4] — isothermal to adiabatic diatomic gas \[S\].
pub const STRUT_POLYTROPIC_INDEX: Limit = Limit::new("strut.polytropic_index", 1.0, 1.4);
/// Oil density ρ, kg/m³: [500, 2000] \[E\] (hydraulic fluids are 830–1,050 \[S\]).
pub const STRUT_OIL_DENSITY_KG_M3: Limit = Limit::new("strut.oil_density_kg_m3", 500.0, 2000.0);
/// Orifice discharge coefficient C_d, [-]: [0.1, 1] \[S\] (sharp-edged orifices 0.6–0.8).
pub const STRUT_DISCHARGE_COEFFICIENT: Limit = Limit::new("strut.discharge_coefficient", 0.1, 1.0);
/// Compression orifice area A_o, m²: [1e-8, 1] \[E\]; it must also be at least
/// [`MIN_ORIFICE_TO_HYDRAULIC_AREA`] of the hydraulic area (checked by
/// [`StrutParams::validate`](crate::StrutParams::validate)). An orifice as large as the bore
/// or larger is accepted and means no orifice damping.
pub const STRUT_ORIFICE_AREA_M2: Limit = Limit::new("strut.orifice_area_m2", 1e-8, 1.0);
/// Rebound orifice area, m²: as [`STRUT_ORIFICE_AREA_M2`] \[E\].
pub const STRUT_REBOUND_ORIFICE_AREA_M2: Limit =
    Limit::new("strut.rebound_orifice_area_m2", 1e-8, 1.0);
/// Smallest orifice area as a fraction of the hydraulic area, [-]: 1e-4 \[E\]. The orifice
/// coefficient grows as (A_h/A_o)²; below this fraction it is 1e8 times the reference
/// strut's (A_h/A_o = 60) and the strut is a rigid link, not a damper.
pub const MIN_ORIFICE_TO_HYDRAULIC_AREA: f64 = 1e-4;
/// Seal friction as a fraction of the air force, [-]: [0, 0.99] \[E\].
pub const STRUT_SEAL_FRICTION_COEFFICIENT: Limit =
    Limit::new("strut.seal_friction_coefficient", 0.0, 0.99);
/// Stroke rate at which the seal friction saturates, m/s: [1e-4, 1] \[E\].
pub const STRUT_FRICTION_VELOCITY_M_S: Limit = Limit::new("strut.friction_velocity_m_s", 1e-4, 1.0);
/// End-stop stiffness, N/m: [1e5, 1e11] \[E\] (the reference 2e8 is a steel stop).
pub const STRUT_STOP_STIFFNESS_N_M: Limit = Limit::new("strut.stop_stiffness_n_m", 1e5, 1e11);
/// End-stop damping, N·s/m: [0, 1e8] \[E\].
pub const STRUT_STOP_DAMPING_N_S_M: Limit = Limit::new("strut.stop_damping_n_s_m", 0.0, 1e8);

/// Tire vertical stiffness k_t, N/m: [1e4, 1e8] \[E\] (a small UAV tire to a wide-body main
/// tire at 2–5 MN/m \[S\]).
pub const TIRE_STIFFNESS_N_M: Limit = Limit::new("tire.stiffness_n_m", 1e4, 1e8);
/// Tire vertical damping c_t, N·s/m: [0, 1e6] \[E\].
pub const TIRE_DAMPING_N_S_M: Limit = Limit::new("tire.damping_n_s_m", 0.0, 1e6);
/// Unloaded tire radius R, m: [0.05, 1] \[E\] (10 cm to 2 m outside diameter; a wide-body main
/// tire is 1.3 m \[S\]).
pub const TIRE_UNLOADED_RADIUS_M: Limit = Limit::new("tire.unloaded_radius_m", 0.05, 1.0);

/// Half-track of a fixed-track leg, m: [0, 10] \[E\].
pub const TRACK_HALF_TRACK_M: Limit = Limit::new("track.half_track_m", 0.0, 10.0);
/// Half-track of a tripod leg with the strut extended, m: [0, 10] \[E\].
pub const TRACK_EXTENDED_HALF_TRACK_M: Limit = Limit::new("track.extended_half_track_m", 0.0, 10.0);
/// Half-track of a tripod leg with the strut compressed, m: [0, 10] \[E\].
pub const TRACK_COMPRESSED_HALF_TRACK_M: Limit =
    Limit::new("track.compressed_half_track_m", 0.0, 10.0);

/// Gear-walk natural frequency, Hz: [0.5, 200] \[E\] (fore-aft modes are 10–30 Hz \[S\]).
pub const GEAR_WALK_NATURAL_FREQUENCY_HZ: Limit =
    Limit::new("gear_walk.natural_frequency_hz", 0.5, 200.0);
/// Gear-walk damping ratio ζ, [-]: [0, 1] \[E\].
pub const GEAR_WALK_DAMPING_RATIO: Limit = Limit::new("gear_walk.damping_ratio", 0.0, 1.0);

/// Unsprung mass of a leg (axle, wheel, brake, tire, lower strut), kg: [0.1, 5000] \[E\].
pub const UNSPRUNG_MASS_KG: Limit = Limit::new("unsprung_mass_kg", 0.1, 5000.0);
/// Each body-axis coordinate of the attachment point, m: [−50, 50] \[E\] (a wide-body is 70 m
/// long).
pub const ATTACHMENT_BODY_M: Limit = Limit::new("attachment_body_m", -50.0, 50.0);
/// Extended leg length, attachment to axle, m: [0.05, 10] \[E\]; it must also exceed the
/// strut's stroke.
pub const EXTENDED_LENGTH_M: Limit = Limit::new("extended_length_m", 0.05, 10.0);

/// Drop-test sprung mass, kg: [1, 2e5] \[E\] (a wide-body main leg carries about 1e5 kg).
pub const DROP_SPRUNG_MASS_KG: Limit = Limit::new("drop.sprung_mass_kg", 1.0, 2e5);
/// Drop-test sink rate, m/s: [0, 10] \[E\] (the certification design sink rate is 3.05 m/s
/// \[S\]).
pub const DROP_SINK_RATE_M_S: Limit = Limit::new("drop.sink_rate_m_s", 0.0, 10.0);
/// Drop-test lift ratio, [-]: [0, 1.5] \[E\].
pub const DROP_LIFT_RATIO: Limit = Limit::new("drop.lift_ratio", 0.0, 1.5);
/// Drop-test gravity, m/s²: [1, 30] \[E\] (the Moon's 1.6 to beyond Jupiter's 24.8 \[S\]).
pub const DROP_GRAVITY_M_S2: Limit = Limit::new("drop.gravity_m_s2", 1.0, 30.0);
/// Drop-test duration, s: [1e-3, 10] \[E\] (a drop is over within a second).
pub const DROP_DURATION_S: Limit = Limit::new("drop.duration_s", 1e-3, 10.0);
/// Drop-test RK4 step, s: [1e-7, 1e-3] \[E\]; it must also not exceed the duration.
pub const DROP_STEP_S: Limit = Limit::new("drop.step_s", 1e-7, 1e-3);
/// Interval between recorded drop-test samples, s: [1e-6, 10] \[E\].
pub const DROP_RECORD_INTERVAL_S: Limit = Limit::new("drop.record_interval_s", 1e-6, 10.0);
/// Largest number of RK4 steps of one drop test: 1e7 \[E\] (a few seconds of computing).
pub const DROP_MAX_STEPS: f64 = 1e7;
/// Largest number of recorded samples of one drop test: 1e6 \[E\] (about 200 MB).
pub const DROP_MAX_SAMPLES: f64 = 1e6;

/// Every limit of the crate, in the order validation checks them.
pub const ALL: &[Limit] = &[
    STRUT_AIR_AREA_M2,
    STRUT_HYDRAULIC_AREA_M2,
    STRUT_PRECHARGE_PRESSURE_PA,
    STRUT_GAS_VOLUME_M3,
    STRUT_MAX_STROKE_M,
    STRUT_POLYTROPIC_INDEX,
    STRUT_OIL_DENSITY_KG_M3,
    STRUT_DISCHARGE_COEFFICIENT,
    STRUT_ORIFICE_AREA_M2,
    STRUT_REBOUND_ORIFICE_AREA_M2,
    STRUT_SEAL_FRICTION_COEFFICIENT,
    STRUT_FRICTION_VELOCITY_M_S,
    STRUT_STOP_STIFFNESS_N_M,
    STRUT_STOP_DAMPING_N_S_M,
    TIRE_STIFFNESS_N_M,
    TIRE_DAMPING_N_S_M,
    TIRE_UNLOADED_RADIUS_M,
    TRACK_HALF_TRACK_M,
    TRACK_EXTENDED_HALF_TRACK_M,
    TRACK_COMPRESSED_HALF_TRACK_M,
    GEAR_WALK_NATURAL_FREQUENCY_HZ,
    GEAR_WALK_DAMPING_RATIO,
    UNSPRUNG_MASS_KG,
    ATTACHMENT_BODY_M,
    EXTENDED_LENGTH_M,
    DROP_SPRUNG_MASS_KG,
    DROP_SINK_RATE_M_S,
    DROP_LIFT_RATIO,
    DROP_GRAVITY_M_S2,
    DROP_DURATION_S,
    DROP_STEP_S,
    DROP_RECORD_INTERVAL_S,
];
