//! The on-board PHM estimator: friction work and worn volume per tire from one landing record.
//!
//! Per sample, with ground speed V, wheel speed ω, rolling radius Re and normal load Fz:
//!
//! - slip velocity v_s = V − ω·Re, slip ratio λ = v_s / V (docs/model.md §1 sign convention);
//! - friction power P_f = μ(|λ|)·Fz·|v_s| = μ(|λ|)·Fz·|λ|·V, with μ the reduced Magic-Formula
//!   curve of the runway condition ([`MagicFormulaCurve`]);
//! - Archard wear rate q = (k_w / H_ref)·Fz·|v_s| (docs/model.md §10 with the hardness frozen at its
//!   room-temperature value H_ref).
//!
//! Friction work W = ∫ P_f dt and worn volume ΔV = ∫ q dt are integrated with the trapezoidal
//! rule over the fixed sample interval. Samples with V below [`PhmParams::min_ground_speed_m_s`]
//! (slip undefined) or with no load contribute nothing.
//!
//! **Lateral-slip channel.** When the record carries [`DirectionalChannels`] and a tire its
//! [`TirePosition`](crate::TirePosition) (x_p ahead of the CG, y_p to the right), the
//! wheel-centre velocity is estimated from the recorded signals and the gear geometry only:
//!
//! - GNSS ground velocity in body axes, u_g = cos ψ·v_x + sin ψ·v_y, v_g = −sin ψ·v_x + cos ψ·v_y
//!   (ψ the heading relative to the runway axis);
//! - body lateral velocity v̂ from a complementary filter that integrates the lateral
//!   kinematics v̇ = a_y − r·u_g (accelerometer and gyro, high rate) and pulls toward the GNSS
//!   value with time constant τ: v̂' = a_y − r·u_g + (v_g − v̂)/τ;
//! - drift angle β = atan2(v̂, u_g), body longitudinal speed u = V·cos β (V the high-rate
//!   ground speed);
//! - wheel centre: v_x,c = u − r·y_p, v_y,c = v̂ + r·x_p, turned by the nose-wheel angle δ for a
//!   steered wheel (v_x = cos δ·v_x,c + sin δ·v_y,c, v_y = −sin δ·v_x,c + cos δ·v_y,c);
//! - slip angle α = atan2(v_y, |v_x|), lateral slip velocity v_sy = v_y (= v_x·tan α, docs/model.md
//!   §10), longitudinal v_sx = v_x − ω·Re.
//!
//! The friction power becomes μx(|λ|)·Fz·|v_sx| + μy(|α|)·Fz·|v_sy| (the thesis's pure-slip
//! curves, longitudinal and lateral) and the Archard wear rate (k_w/H_ref)·Fz·√(v_sx² + v_sy²),
//! the combined slip speed of the physical model. Without directional channels (or without a
//! tire position) v_x = V and v_sy = 0, the longitudinal-only model.

use serde::{Deserialize, Serialize};

use crate::error::{check_range, PhmError};
use crate::friction::MagicFormulaCurve;
use crate::record::{DirectionalChannels, LandingRecord, RunwayCondition, TireChannel};

/// Archard wear coefficient k_w default, − \[E\]: the physical model's nominal value
/// (`rollout_wear::TreadParams::reference_main().wear_coefficient` = 2.4e-5, calibrated there in
/// the coupled simulator to a ≈ 325-landing mean tread life over the C7 mix, docs/wear.md §5).
/// Mirrored, not imported (no `rollout-*` dependency): change both together.
pub const DEFAULT_WEAR_COEFFICIENT: f64 = 2.4e-5;

/// Tread Shore A hardness at 23 °C, − \[E\]: the physical model's `shore_a_at_23c` = 62
/// (aircraft tread compounds 60–65).
pub const REFERENCE_SHORE_A: f64 = 62.0;

/// Reference hardness H_ref default, Pa \[D\]: Gent's modulus of [`REFERENCE_SHORE_A`]
/// (≈ 3.91 MPa), see [`gent_modulus_pa`] — the physical model's hardness at 23 °C. Hot tread is
/// softer there (S falls 0.1 Shore A per K), so this frozen value under-predicts hot-tread wear.
pub const DEFAULT_REFERENCE_HARDNESS_PA: f64 = 3.907_509_66e6;

/// Ground speed below which the slip ratio is not evaluated, m/s \[E\] (the roll-out stop speed).
pub const DEFAULT_MIN_GROUND_SPEED_M_S: f64 = 1.0;

/// Slip ratio below which the touchdown spin-up counts as finished, − \[E\].
pub const DEFAULT_SPIN_UP_END_SLIP: f64 = 0.02;

/// Brake pressure above which a sample counts as braked, Pa \[E\] (the brake retraction pressure
/// P_ret = 0.3 MPa of docs/model.md §7.3).
pub const DEFAULT_BRAKE_ON_PRESSURE_PA: f64 = 0.3e6;

/// Slip ratio above which a wheel counts as locked (after spin-up), − \[E\].
pub const DEFAULT_LOCKED_SLIP: f64 = 0.9;

/// Time constant τ of the lateral-velocity complementary filter, s \[E\]: below ≈ 1/(2π·τ) ≈ 0.3 Hz
/// the GNSS velocity decides, above it the integrated accelerometer and gyro. 0.5 s averages
/// ≈ 5 GNSS fixes at 10 Hz (noise /√5) while an accelerometer bias b leaves only b·τ of
/// velocity error (0.05 m/s² → 0.025 m/s). Range 0.01–10 s.
pub const DEFAULT_LATERAL_FUSION_TIME_S: f64 = 0.5;

/// Gent's relation E(S) = 0.0981·(56 + 7.62336·S)/(0.137505·(254 − 2.54·S)) MPa, returned in Pa
/// (docs/model.md §10 \[S\]); valid for 0 ≤ S < 100 Shore A.
///
/// ```
/// let h = rollout_phm::gent_modulus_pa(62.0);
/// assert!((h - rollout_phm::DEFAULT_REFERENCE_HARDNESS_PA).abs() < 10.0);
/// ```
pub fn gent_modulus_pa(shore_a: f64) -> f64 {
    const MPA: f64 = 1e6;
    0.0981 * (56.0 + 7.62336 * shore_a) / (0.137505 * (254.0 - 2.54 * shore_a)) * MPA
}

/// Parameters of the on-board PHM estimator.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PhmParams {
    /// Reduced friction curve used on a dry runway (default thesis dry curve \[T\]).
    pub dry_curve: MagicFormulaCurve,
    /// Reduced friction curve used on a wet runway (default thesis wet curve \[T\]).
    pub wet_curve: MagicFormulaCurve,
    /// Reduced lateral friction curve μy(α) on a dry runway (default thesis lateral dry
    /// curve \[T\]); enters the lateral friction work only.
    pub dry_lateral_curve: MagicFormulaCurve,
    /// Reduced lateral friction curve μy(α) on a wet runway (default thesis lateral wet
    /// curve \[T\]).
    pub wet_lateral_curve: MagicFormulaCurve,
    /// Time constant of the lateral-velocity complementary filter, s (0.01–10; default
    /// [`DEFAULT_LATERAL_FUSION_TIME_S`] = 0.5 \[E\]).
    pub lateral_fusion_time_s: f64,
    /// Archard wear coefficient k_w, − (default [`DEFAULT_WEAR_COEFFICIENT`] = 2.4e-5 \[E\]).
    pub wear_coefficient: f64,
    /// Constant reference tread hardness H_ref, Pa (default [`DEFAULT_REFERENCE_HARDNESS_PA`]
    /// ≈ 3.91 MPa \[D\]). The physical model lets H fall with temperature; this model does not.
    pub reference_hardness_pa: f64,
    /// Ground speed below which samples are skipped, m/s (default 1.0 \[E\]).
    pub min_ground_speed_m_s: f64,
    /// Slip ratio at which the spin-up counts as finished, − (default 0.02 \[E\]).
    pub spin_up_end_slip: f64,
    /// Brake pressure above which a sample counts as braked, Pa (default 0.3e6 \[E\]).
    pub brake_on_pressure_pa: f64,
    /// Slip ratio above which a spun-up wheel counts as locked, − (default 0.9 \[E\]).
    pub locked_slip: f64,
    /// Reduced tread-temperature model for the hardness H(T) (`None`: hardness frozen at
    /// H_ref; default [`ReducedThermal::reference_main`]).
    pub thermal: Option<ReducedThermal>,
}

/// The reduced tread-temperature model of the on-board estimator: one heated surface layer
/// over the whole tread band, its depth growing like the semi-infinite solid's,
/// d = c_d·√(κ·t) (t since touchdown), heated by the share η of the estimated friction power
/// and cooled by convection to the outside air and conduction into the tread:
///
/// dE/dt = η·P_f − (h + k/((d + e)/2))·A·θ,  θ = E/(ρc·A·d),  T = T_air + θ,
///
/// and the hardness H(T) = Gent(S₂₃ − s·(T − 23 °C)) (docs/model.md §10). Unlike the physical model
/// it has no bulk node (the tread stays at the air temperature), no slip-dependent heated area
/// (the spin-up heats the contact patch only, which this model spreads over the band) and a
/// constant partition.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReducedThermal {
    /// Tread band area A = 2π·R·w_tread, m² (main 2π·0.2795·0.11 ≈ 0.193 \[D\]; 1e-3–10).
    pub band_area_m2: f64,
    /// Rubber conductivity k, W/(m·K) (0.24 \[S\]; 0.05–2).
    pub rubber_conductivity_w_mk: f64,
    /// Rubber volumetric heat ρ·c, J/(m³·K) (1,150 kg/m³ × 1,900 J/(kg·K) \[S\]; 1e5–1e8).
    pub rubber_volumetric_heat_j_m3k: f64,
    /// Share η of the friction power that enters the tire, − (0.30, Blok partition on concrete
    /// at equal contact times \[S\]; 0–1).
    pub heat_partition: f64,
    /// Convection coefficient h to the air, W/(m²·K) (150 \[S\], docs/model.md §10 100–200; 0–1000).
    pub convection_w_m2k: f64,
    /// Tread thickness e (conduction path into the tread), m (9 mm \[E\]; 1e-3–0.05).
    pub tread_thickness_m: f64,
    /// Heated depth at touchdown d₀, m (20 µm \[E\]; 1e-7–1e-3).
    pub initial_heated_depth_m: f64,
    /// Depth factor c_d, − (√π/2: the lumped layer then heats like the semi-infinite solid
    /// under a constant flux \[D\]; 0.1–10).
    pub heated_depth_factor: f64,
    /// Shore A loss per kelvin s, 1/K (0.1 \[S, weak\]; 0–1).
    pub shore_a_slope_per_k: f64,
    /// Air temperature when the record has none, °C (15, ISA sea level \[S\]; −60–60).
    pub default_air_temperature_c: f64,
}

/// Ground speed above which the peak slip angle is taken, m/s \[E\]: near the taxi speed a few
/// cm/s of GNSS noise are degrees of slip angle that wear nothing.
pub const PEAK_SLIP_ANGLE_MIN_SPEED_M_S: f64 = 10.0;

/// Lowest Shore A hardness the reduced model goes down to, − \[E\] (as the physical model's
/// `shore_a_min`).
pub const MIN_SHORE_A: f64 = 10.0;

/// Reference temperature of [`REFERENCE_SHORE_A`], °C \[S\].
const SHORE_REFERENCE_C: f64 = 23.0;

impl ReducedThermal {
    /// The main tire of docs/model.md §10 (the physical model's material and geometry).
    ///
    /// ```
    /// let t = rollout_phm::ReducedThermal::reference_main();
    /// assert!((t.band_area_m2 - 0.1932).abs() < 1e-3);
    /// ```
    pub fn reference_main() -> Self {
        Self {
            band_area_m2: 2.0 * std::f64::consts::PI * 0.2795 * 0.11,
            rubber_conductivity_w_mk: 0.24,
            rubber_volumetric_heat_j_m3k: 1_150.0 * 1_900.0,
            heat_partition: 0.30,
            convection_w_m2k: 150.0,
            tread_thickness_m: 9.0e-3,
            initial_heated_depth_m: 20.0e-6,
            heated_depth_factor: std::f64::consts::PI.sqrt() / 2.0,
            shore_a_slope_per_k: 0.1,
            default_air_temperature_c: 15.0,
        }
    }

    /// Checks every field against its range.
    pub fn validate(&self) -> Result<(), PhmError> {
        check_range("thermal.band_area_m2", self.band_area_m2, 1e-3, 10.0)?;
        check_range(
            "thermal.rubber_conductivity_w_mk",
            self.rubber_conductivity_w_mk,
            0.05,
            2.0,
        )?;
        check_range(
            "thermal.rubber_volumetric_heat_j_m3k",
            self.rubber_volumetric_heat_j_m3k,
            1e5,
            1e8,
        )?;
        check_range("thermal.heat_partition", self.heat_partition, 0.0, 1.0)?;
        check_range(
            "thermal.convection_w_m2k",
            self.convection_w_m2k,
            0.0,
            1000.0,
        )?;
        check_range(
            "thermal.tread_thickness_m",
            self.tread_thickness_m,
            1e-3,
            0.05,
        )?;
        check_range(
            "thermal.initial_heated_depth_m",
            self.initial_heated_depth_m,
            1e-7,
            1e-3,
        )?;
        check_range(
            "thermal.heated_depth_factor",
            self.heated_depth_factor,
            0.1,
            10.0,
        )?;
        check_range(
            "thermal.shore_a_slope_per_k",
            self.shore_a_slope_per_k,
            0.0,
            1.0,
        )?;
        check_range(
            "thermal.default_air_temperature_c",
            self.default_air_temperature_c,
            -60.0,
            60.0,
        )
    }
}

/// The running state of the reduced thermal model of one tire.
struct ThermalLayer {
    p: ReducedThermal,
    air_c: f64,
    excess_heat_j: f64,
    contact_time_s: f64,
    temperature_c: f64,
}

impl ThermalLayer {
    fn new(p: ReducedThermal, air_c: f64) -> Self {
        Self {
            p,
            air_c,
            excess_heat_j: 0.0,
            contact_time_s: 0.0,
            temperature_c: air_c,
        }
    }

    /// One explicit step of `dt` with friction power `power_w` (contact time runs once the
    /// tire has touched down); returns the layer temperature, °C.
    fn step(&mut self, power_w: f64, touched_down: bool, dt: f64) -> f64 {
        let p = &self.p;
        let theta = self.temperature_c - self.air_c;
        let depth = |t: f64| {
            let kappa = p.rubber_conductivity_w_mk / p.rubber_volumetric_heat_j_m3k;
            let d2 = p.initial_heated_depth_m.powi(2) + p.heated_depth_factor.powi(2) * kappa * t;
            let dmax = p.tread_thickness_m / 2.0;
            1.0 / (1.0 / d2 + 1.0 / (dmax * dmax)).sqrt()
        };
        let d = depth(self.contact_time_s);
        let loss = (p.convection_w_m2k
            + p.rubber_conductivity_w_mk / ((d + p.tread_thickness_m) / 2.0))
            * p.band_area_m2
            * theta;
        self.excess_heat_j += dt * (p.heat_partition * power_w - loss);
        if touched_down {
            self.contact_time_s += dt;
        }
        let capacity = p.rubber_volumetric_heat_j_m3k * p.band_area_m2 * depth(self.contact_time_s);
        self.temperature_c = self.air_c + self.excess_heat_j / capacity;
        self.temperature_c
    }

    /// Gent hardness at the layer temperature, Pa.
    fn hardness_pa(&self) -> f64 {
        let shore = (REFERENCE_SHORE_A
            - self.p.shore_a_slope_per_k * (self.temperature_c - SHORE_REFERENCE_C))
            .max(MIN_SHORE_A);
        gent_modulus_pa(shore)
    }
}

impl PhmParams {
    /// Reference parameters: thesis curves, k_w 2.4e-5, H_ref ≈ 3.91 MPa (Shore A 62), thresholds above.
    ///
    /// ```
    /// let p = rollout_phm::PhmParams::reference();
    /// assert!(p.validate().is_ok());
    /// ```
    pub fn reference() -> Self {
        Self {
            dry_curve: MagicFormulaCurve::thesis_dry(),
            wet_curve: MagicFormulaCurve::thesis_wet(),
            dry_lateral_curve: MagicFormulaCurve::thesis_lateral_dry(),
            wet_lateral_curve: MagicFormulaCurve::thesis_lateral_wet(),
            lateral_fusion_time_s: DEFAULT_LATERAL_FUSION_TIME_S,
            wear_coefficient: DEFAULT_WEAR_COEFFICIENT,
            reference_hardness_pa: DEFAULT_REFERENCE_HARDNESS_PA,
            min_ground_speed_m_s: DEFAULT_MIN_GROUND_SPEED_M_S,
            spin_up_end_slip: DEFAULT_SPIN_UP_END_SLIP,
            brake_on_pressure_pa: DEFAULT_BRAKE_ON_PRESSURE_PA,
            locked_slip: DEFAULT_LOCKED_SLIP,
            thermal: Some(ReducedThermal::reference_main()),
        }
    }

    /// Checks every field: valid curves, k_w in (0, 1], H_ref > 0, speed threshold > 0, slip
    /// thresholds in (0, 1], brake threshold ≥ 0.
    pub fn validate(&self) -> Result<(), PhmError> {
        self.dry_curve.validate()?;
        self.wet_curve.validate()?;
        self.dry_lateral_curve.validate()?;
        self.wet_lateral_curve.validate()?;
        check_range(
            "lateral_fusion_time_s",
            self.lateral_fusion_time_s,
            MIN_FUSION_TIME_S,
            MAX_FUSION_TIME_S,
        )?;
        use crate::limits as l;
        l::WEAR_COEFFICIENT.check(self.wear_coefficient)?;
        l::REFERENCE_HARDNESS_PA.check(self.reference_hardness_pa)?;
        l::MIN_GROUND_SPEED_M_S.check(self.min_ground_speed_m_s)?;
        l::SPIN_UP_END_SLIP.check(self.spin_up_end_slip)?;
        l::BRAKE_ON_PRESSURE_PA.check(self.brake_on_pressure_pa)?;
        crate::error::check_positive(l::LOCKED_SLIP.field, self.locked_slip)?;
        l::LOCKED_SLIP.check(self.locked_slip)?;
        match &self.thermal {
            Some(t) => t.validate(),
            None => Ok(()),
        }
    }

    /// The reduced friction curve for a runway condition.
    pub fn curve(&self, runway: RunwayCondition) -> &MagicFormulaCurve {
        match runway {
            RunwayCondition::Dry => &self.dry_curve,
            RunwayCondition::Wet => &self.wet_curve,
        }
    }

    /// The reduced lateral friction curve for a runway condition.
    pub fn lateral_curve(&self, runway: RunwayCondition) -> &MagicFormulaCurve {
        match runway {
            RunwayCondition::Dry => &self.dry_lateral_curve,
            RunwayCondition::Wet => &self.wet_lateral_curve,
        }
    }
}

/// Smallest accepted complementary-filter time constant, s \[E\] (10 GNSS-free samples at 1 kHz).
const MIN_FUSION_TIME_S: f64 = 0.01;
/// Largest accepted complementary-filter time constant, s \[E\].
const MAX_FUSION_TIME_S: f64 = 10.0;

/// The on-board PHM model (validated parameters).
#[derive(Clone, Debug, PartialEq)]
pub struct PhmModel {
    params: PhmParams,
}

/// What the PHM model estimates for one tire over one landing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TireEstimate {
    /// Tire name, from the record.
    pub name: String,
    /// Friction work ∫ (μx(|λ|)·Fz·|v_sx| + μy(|α|)·Fz·|v_sy|) dt over the landing, J.
    pub friction_work_j: f64,
    /// Lateral part of the friction work ∫ μy(|α|)·Fz·|v_sy| dt, J (0 without the lateral
    /// channel).
    pub lateral_friction_work_j: f64,
    /// Estimated worn tread volume k_w·∫ Fz·|v_s|/H(T) dt, m³ (H(T) from the reduced thermal
    /// model, or H_ref without it).
    pub worn_volume_m3: f64,
    /// ∫ Fz·|v_s| dt over the landing, N·m.
    pub load_sliding_distance_n_m: f64,
    /// The worn volume with the hardness frozen at H_ref, (k_w/H_ref)·∫ Fz·|v_s| dt, m³.
    pub frozen_hardness_worn_volume_m3: f64,
    /// Peak temperature of the reduced model's heated layer, °C (NaN without the thermal
    /// model).
    pub peak_tread_temperature_c: f64,
    /// Friction work from the first loaded sample to the end of the spin-up, J.
    pub spin_up_friction_work_j: f64,
    /// Friction work over the samples with brake pressure above the brake-on threshold, J.
    pub braked_friction_work_j: f64,
    /// Sliding distance ∫ √(v_sx² + v_sy²) dt over the loaded samples, m.
    pub sliding_distance_m: f64,
    /// Largest |slip angle| over the loaded samples above
    /// [`PEAK_SLIP_ANGLE_MIN_SPEED_M_S`], rad (0 without the lateral channel).
    pub peak_slip_angle_rad: f64,
    /// Time with a loaded wheel's slip above the locked threshold after spin-up, s.
    pub locked_time_s: f64,
}

impl TireEstimate {
    /// Lateral share of the friction work, − (0 when there is no friction work).
    pub fn lateral_share(&self) -> f64 {
        if self.friction_work_j > 0.0 {
            self.lateral_friction_work_j / self.friction_work_j
        } else {
            0.0
        }
    }
}

/// What the PHM model estimates for one landing (one entry per tire, in record order).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LandingEstimate {
    /// Per-tire estimates.
    pub tires: Vec<TireEstimate>,
}

impl LandingEstimate {
    /// The estimate of a named tire.
    pub fn tire(&self, name: &str) -> Option<&TireEstimate> {
        self.tires.iter().find(|t| t.name == name)
    }
}

/// The body-axis kinematics the lateral channel derives from the directional signals, one
/// entry per record sample.
struct BodyKinematics {
    longitudinal_m_s: Vec<f64>,
    lateral_m_s: Vec<f64>,
    yaw_rate_rad_s: Vec<f64>,
    nose_wheel_angle_rad: Vec<f64>,
}

/// Trapezoidal accumulator over a fixed interval.
#[derive(Clone, Copy, Default)]
struct Trapezoid {
    sum: f64,
    previous: Option<f64>,
}

impl Trapezoid {
    fn push(&mut self, value: f64, dt: f64) {
        if let Some(p) = self.previous {
            self.sum += 0.5 * (p + value) * dt;
        }
        self.previous = Some(value);
    }
}

impl PhmModel {
    /// A model with validated parameters.
    ///
    /// ```
    /// let model = rollout_phm::PhmModel::new(rollout_phm::PhmParams::reference()).unwrap();
    /// assert_eq!(model.params().wear_coefficient, rollout_phm::DEFAULT_WEAR_COEFFICIENT);
    /// ```
    pub fn new(params: PhmParams) -> Result<Self, PhmError> {
        params.validate()?;
        Ok(Self { params })
    }

    /// The model with [`PhmParams::reference`].
    ///
    /// ```
    /// use rollout_phm::{LandingRecord, PhmModel, RunwayCondition, TireChannel};
    /// // 1 s of free rolling at 50 m/s under 18 kN: no slip, no work.
    /// let n = 1001;
    /// let record = LandingRecord {
    ///     runway: RunwayCondition::Dry,
    ///     sample_interval_s: 1e-3,
    ///     ground_speed_m_s: vec![50.0; n],
    ///     tires: vec![TireChannel {
    ///         name: "main-left".into(),
    ///         rolling_radius_m: 0.25,
    ///         wheel_speed_rad_s: vec![200.0; n],
    ///         brake_pressure_pa: vec![],
    ///         normal_load_n: vec![18_000.0; n],
    ///         position: None,
    ///     }],
    ///     directional: None,
    ///     outside_air_temperature_c: None,
    /// };
    /// let estimate = PhmModel::reference().estimate(&record).unwrap();
    /// assert_eq!(estimate.tires[0].friction_work_j, 0.0);
    /// ```
    pub fn reference() -> Self {
        Self {
            params: PhmParams::reference(),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &PhmParams {
        &self.params
    }

    /// Wear per unit of load × sliding distance, k_w / H_ref, m³/(N·m).
    pub fn wear_per_load_distance_m3_per_n_m(&self) -> f64 {
        self.params.wear_coefficient / self.params.reference_hardness_pa
    }

    /// Estimates friction work and worn volume of every tire of a landing record.
    pub fn estimate(&self, record: &LandingRecord) -> Result<LandingEstimate, PhmError> {
        record.validate()?;
        let kinematics = record
            .directional
            .as_ref()
            .map(|d| self.body_kinematics(record, d));
        let tires = record
            .tires
            .iter()
            .map(|tire| self.estimate_tire(record, tire, kinematics.as_ref()))
            .collect();
        Ok(LandingEstimate { tires })
    }

    /// Per sample: body longitudinal speed u, lateral speed v̂, yaw rate r, nose-wheel angle δ.
    fn body_kinematics(&self, record: &LandingRecord, d: &DirectionalChannels) -> BodyKinematics {
        let dt = record.sample_interval_s;
        let tau = self.params.lateral_fusion_time_s;
        let n = record.len();
        let mut k = BodyKinematics {
            longitudinal_m_s: Vec::with_capacity(n),
            lateral_m_s: Vec::with_capacity(n),
            yaw_rate_rad_s: Vec::with_capacity(n),
            nose_wheel_angle_rad: Vec::with_capacity(n),
        };
        let mut v_hat: Option<f64> = None;
        for (i, &speed) in record.ground_speed_m_s.iter().enumerate() {
            let t = i as f64 * dt;
            let (sin_psi, cos_psi) = d.heading_rad.at(t).sin_cos();
            let (gx, gy) = (d.gnss_velocity_x_m_s.at(t), d.gnss_velocity_y_m_s.at(t));
            let u_g = cos_psi * gx + sin_psi * gy;
            let v_g = -sin_psi * gx + cos_psi * gy;
            let r = d.yaw_rate_rad_s.at(t);
            let a_y = d.lateral_acceleration_m_s2.at(t);
            let v = match v_hat {
                None => v_g,
                Some(prev) => prev + dt * (a_y - r * u_g + (v_g - prev) / tau),
            };
            v_hat = Some(v);
            let beta = v.atan2(u_g.abs().max(f64::MIN_POSITIVE));
            k.longitudinal_m_s.push(speed * beta.cos());
            k.lateral_m_s.push(v);
            k.yaw_rate_rad_s.push(r);
            k.nose_wheel_angle_rad.push(d.nose_wheel_angle_rad.at(t));
        }
        k
    }

    fn estimate_tire(
        &self,
        record: &LandingRecord,
        tire: &TireChannel,
        kinematics: Option<&BodyKinematics>,
    ) -> TireEstimate {
        let p = &self.params;
        let curve = p.curve(record.runway);
        let lateral_curve = p.lateral_curve(record.runway);
        let dt = record.sample_interval_s;
        let wear_factor = self.wear_per_load_distance_m3_per_n_m();
        let lateral = kinematics.zip(tire.position);
        let mut work = Trapezoid::default();
        let mut lateral_work = Trapezoid::default();
        let mut spin_up_work = Trapezoid::default();
        let mut braked_work = Trapezoid::default();
        let mut load_distance = Trapezoid::default();
        let mut distance = Trapezoid::default();
        let mut locked = Trapezoid::default();
        let mut peak_slip_angle: f64 = 0.0;
        let mut wear = Trapezoid::default();
        let air_c = record.outside_air_temperature_c;
        let mut thermal = p
            .thermal
            .map(|t| ThermalLayer::new(t, air_c.unwrap_or(t.default_air_temperature_c)));
        let mut peak_temperature_c = f64::NAN;
        let mut touched_down = false;
        let mut spun_up = false;
        for (i, &v) in record.ground_speed_m_s.iter().enumerate() {
            let load = tire.normal_load_n[i];
            let active = v >= p.min_ground_speed_m_s && load > 0.0;
            // Wheel-centre velocity along and across the wheel heading.
            let (vx, vy) = match lateral {
                Some((k, pos)) => {
                    let r = k.yaw_rate_rad_s[i];
                    let (vxc, vyc) = (
                        k.longitudinal_m_s[i] - r * pos.y_m,
                        k.lateral_m_s[i] + r * pos.x_m,
                    );
                    if pos.steered {
                        let (sd, cd) = k.nose_wheel_angle_rad[i].sin_cos();
                        (cd * vxc + sd * vyc, -sd * vxc + cd * vyc)
                    } else {
                        (vxc, vyc)
                    }
                }
                None => (v, 0.0),
            };
            let (slip, vsx, vsy, alpha) = if active {
                let vsx = vx - tire.wheel_speed_rad_s[i] * tire.rolling_radius_m;
                let slip = vsx / vx.abs().max(p.min_ground_speed_m_s);
                (slip, vsx.abs(), vy.abs(), vy.atan2(vx.abs()))
            } else {
                (0.0, 0.0, 0.0, 0.0)
            };
            let lateral_power = lateral_curve.mu(alpha.abs()) * load * vsy;
            let power = curve.mu(slip.abs()) * load * vsx + lateral_power;
            let slip_speed = vsx.hypot(vsy);
            if v >= PEAK_SLIP_ANGLE_MIN_SPEED_M_S {
                peak_slip_angle = peak_slip_angle.max(alpha.abs());
            }
            touched_down |= active;
            let in_spin_up = touched_down && !spun_up;
            if in_spin_up && active && slip.abs() <= p.spin_up_end_slip {
                spun_up = true;
            }
            let braked = tire
                .brake_pressure_pa
                .get(i)
                .is_some_and(|&b| b > p.brake_on_pressure_pa);
            let is_locked = spun_up && active && slip >= p.locked_slip;
            work.push(power, dt);
            lateral_work.push(lateral_power, dt);
            spin_up_work.push(if in_spin_up { power } else { 0.0 }, dt);
            braked_work.push(if braked { power } else { 0.0 }, dt);
            load_distance.push(load * slip_speed, dt);
            let hardness_pa = match thermal.as_mut() {
                Some(layer) => {
                    let t = layer.step(power, touched_down, dt);
                    peak_temperature_c = peak_temperature_c.max(t);
                    layer.hardness_pa()
                }
                None => p.reference_hardness_pa,
            };
            wear.push(p.wear_coefficient * load * slip_speed / hardness_pa, dt);
            distance.push(slip_speed, dt);
            locked.push(if is_locked { 1.0 } else { 0.0 }, dt);
        }
        TireEstimate {
            name: tire.name.clone(),
            friction_work_j: work.sum,
            lateral_friction_work_j: lateral_work.sum,
            worn_volume_m3: wear.sum,
            load_sliding_distance_n_m: load_distance.sum,
            frozen_hardness_worn_volume_m3: wear_factor * load_distance.sum,
            peak_tread_temperature_c: peak_temperature_c,
            spin_up_friction_work_j: spin_up_work.sum,
            braked_friction_work_j: braked_work.sum,
            sliding_distance_m: distance.sum,
            peak_slip_angle_rad: peak_slip_angle,
            locked_time_s: locked.sum,
        }
    }
}
