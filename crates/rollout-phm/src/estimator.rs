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

use serde::{Deserialize, Serialize};

use crate::error::PhmError;
use crate::friction::MagicFormulaCurve;
use crate::record::{LandingRecord, RunwayCondition};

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
            wear_coefficient: DEFAULT_WEAR_COEFFICIENT,
            reference_hardness_pa: DEFAULT_REFERENCE_HARDNESS_PA,
            min_ground_speed_m_s: DEFAULT_MIN_GROUND_SPEED_M_S,
            spin_up_end_slip: DEFAULT_SPIN_UP_END_SLIP,
            brake_on_pressure_pa: DEFAULT_BRAKE_ON_PRESSURE_PA,
            locked_slip: DEFAULT_LOCKED_SLIP,
        }
    }

    /// Checks every field: valid curves, k_w in (0, 1], H_ref > 0, speed threshold > 0, slip
    /// thresholds in (0, 1], brake threshold ≥ 0.
    pub fn validate(&self) -> Result<(), PhmError> {
        self.dry_curve.validate()?;
        self.wet_curve.validate()?;
        use crate::limits as l;
        l::WEAR_COEFFICIENT.check(self.wear_coefficient)?;
        l::REFERENCE_HARDNESS_PA.check(self.reference_hardness_pa)?;
        l::MIN_GROUND_SPEED_M_S.check(self.min_ground_speed_m_s)?;
        l::SPIN_UP_END_SLIP.check(self.spin_up_end_slip)?;
        l::BRAKE_ON_PRESSURE_PA.check(self.brake_on_pressure_pa)?;
        crate::error::check_positive(l::LOCKED_SLIP.field, self.locked_slip)?;
        l::LOCKED_SLIP.check(self.locked_slip)
    }

    /// The reduced friction curve for a runway condition.
    pub fn curve(&self, runway: RunwayCondition) -> &MagicFormulaCurve {
        match runway {
            RunwayCondition::Dry => &self.dry_curve,
            RunwayCondition::Wet => &self.wet_curve,
        }
    }
}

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
    /// Friction work ∫ μ(λ)·Fz·|λ|·V dt over the landing, J.
    pub friction_work_j: f64,
    /// Estimated worn tread volume (k_w/H_ref)·∫ Fz·|v_s| dt, m³.
    pub worn_volume_m3: f64,
    /// Friction work from the first loaded sample to the end of the spin-up, J.
    pub spin_up_friction_work_j: f64,
    /// Friction work over the samples with brake pressure above the brake-on threshold, J.
    pub braked_friction_work_j: f64,
    /// Sliding distance ∫ |v_s| dt over the loaded samples, m.
    pub sliding_distance_m: f64,
    /// Time with a loaded wheel's slip above the locked threshold after spin-up, s.
    pub locked_time_s: f64,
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
    ///     }],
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
        let p = &self.params;
        let curve = p.curve(record.runway);
        let dt = record.sample_interval_s;
        let wear_factor = self.wear_per_load_distance_m3_per_n_m();
        let tires = record
            .tires
            .iter()
            .map(|tire| {
                let mut work = Trapezoid::default();
                let mut spin_up_work = Trapezoid::default();
                let mut braked_work = Trapezoid::default();
                let mut load_distance = Trapezoid::default();
                let mut distance = Trapezoid::default();
                let mut locked = Trapezoid::default();
                let mut touched_down = false;
                let mut spun_up = false;
                for (i, &v) in record.ground_speed_m_s.iter().enumerate() {
                    let load = tire.normal_load_n[i];
                    let active = v >= p.min_ground_speed_m_s && load > 0.0;
                    let (slip, slip_speed) = if active {
                        let vs = v - tire.wheel_speed_rad_s[i] * tire.rolling_radius_m;
                        (vs / v, vs.abs())
                    } else {
                        (0.0, 0.0)
                    };
                    let power = curve.mu(slip.abs()) * load * slip_speed;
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
                    spin_up_work.push(if in_spin_up { power } else { 0.0 }, dt);
                    braked_work.push(if braked { power } else { 0.0 }, dt);
                    load_distance.push(load * slip_speed, dt);
                    distance.push(slip_speed, dt);
                    locked.push(if is_locked { 1.0 } else { 0.0 }, dt);
                }
                TireEstimate {
                    name: tire.name.clone(),
                    friction_work_j: work.sum,
                    worn_volume_m3: wear_factor * load_distance.sum,
                    spin_up_friction_work_j: spin_up_work.sum,
                    braked_friction_work_j: braked_work.sum,
                    sliding_distance_m: distance.sum,
                    locked_time_s: locked.sum,
                }
            })
            .collect();
        Ok(LandingEstimate { tires })
    }
}
