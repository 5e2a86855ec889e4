//! Model sets and their calibration against thesis Table 3.1, dry runway, bump gust
//! (docs/campaigns.md "Calibration target", docs/validation.md).
//!
//! # Two model sets
//!
//! A [`ModelSet`] is a model structure with its calibrated parameters:
//!
//! - [`ModelSet::Thesis`] — the thesis's own structure: the main-gear forces from independent
//!   pure-slip curves ([`SlipCombination::Independent`], docs/model.md §6.1) \[T\];
//! - [`ModelSet::Physical`] — the combined-slip tire ([`SlipCombination::Combined`]) \[E\],
//!   calibrated by the same procedure.
//!
//! Each set's parameters ([`Calibration`]) are data: `model-sets/<set>.ron` in this crate,
//! written by `rollout campaign calibrate --model-set <set>` and embedded at build time
//! ([`ModelSet::calibration`]). Only the quantities docs/campaigns.md leaves to calibration move,
//! each inside the range docs/model.md gives ([`RANGES`]); every other parameter is the
//! documented default.
//!
//! # The objective
//!
//! [`evaluate`] runs the five configurations of the calibration condition (the fit) and the
//! constraint runs (the thesis's qualitative findings: steering alone and differential brakes
//! alone never end in a terminal outcome in any of the four conditions, nor does any
//! configuration under the bump gust; the rudder alone leaves the corridor on dry/constant). The fit cost weighs the path (primary, ±5 %) against
//! yaw and lateral displacement (±25 %); a violated constraint adds [`VIOLATION_BASE`], more
//! than any fit cost can reach, so a violating set is never better than a complying one.
//! The optimiser that drives it lives in the CLI (`rollout campaign calibrate`); the
//! identifiability analysis of its result is [`mod@identifiability`].

pub mod identifiability;

pub use identifiability::{identifiability, Identifiability, ParameterSensitivity};

use crate::aircraft::AeroCoefficients;
use crate::campaign::directional::{
    scenario, AxisConfig, Condition, FailureCase, GustCase, RunwayCase,
};
use crate::campaign::par_map;
use crate::error::{check_range, ScenarioError};
use crate::gear::TireModelParams;
use crate::metrics::Summary;
use crate::scenario::{NoseWheelMode, Scenario};
use crate::sim::simulate;
use rollout_control::{ControllerParams, GainSchedule};
use rollout_tire::SlipCombination;
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Stengel's CYβ, /rad \[S\] (docs/model.md §5): the reference of the CYβ scale.
pub const STENGEL_C_Y_BETA: f64 = -0.626;
/// Stengel's Cnβ, /rad \[S\] (docs/model.md §5): the reference of the Cnβ scale.
pub const STENGEL_C_N_BETA: f64 = 0.1434;
/// Stengel's Clβ, /rad \[S\] (docs/model.md §5): the reference of the Clβ scale.
pub const STENGEL_C_L_BETA: f64 = -0.165;

/// Ground speed of the gain schedule's low-speed breakpoint, m/s \[E\]: a fifth of the
/// touchdown speed, where q has fallen to 4 % and the wheels carry the whole weight.
pub const SCHEDULE_LOW_SPEED_M_S: f64 = 10.0;
/// Ground speed of the gain schedule's high-speed breakpoint, m/s \[E\]: the speed of the
/// first seconds after touchdown (the gains there are the calibrated loop gains themselves).
pub const SCHEDULE_HIGH_SPEED_M_S: f64 = 40.0;

/// Weight of the squared path residual in the fit cost, [-] \[E\] (the path is the primary
/// target, docs/campaigns.md).
pub const PATH_WEIGHT: f64 = 4.0;
/// Weight of the squared excess of a residual beyond its tolerance band, [-] \[E\] (makes the
/// bands nearly hard without a discontinuity).
pub const BAND_WEIGHT: f64 = 100.0;
/// Largest |relative residual| the fit cost counts, [-] \[E\]: saturates runaway runs so the
/// fit cost stays below [`VIOLATION_BASE`].
pub const RESIDUAL_CAP: f64 = 3.0;
/// Cost added by any violated constraint, [-] \[E\]: above the largest possible fit cost
/// (5 configurations × (PATH_WEIGHT + 2)·cap² + 3·BAND_WEIGHT·cap² < 1.4e4).
pub const VIOLATION_BASE: f64 = 1e5;
/// Cost of each violated constraint on top of [`VIOLATION_BASE`], scaled by (1 + its
/// magnitude in [0, 1]), [-] \[E\]: fewer and milder violations cost less, which guides the
/// search back into the feasible region.
pub const VIOLATION_UNIT: f64 = 1e3;

/// Test tolerance on the path, relative (docs/campaigns.md: ±5 %).
pub const PATH_TOLERANCE: f64 = 0.05;
/// Test tolerance on max yaw and max lateral displacement, relative (±25 %, docs/campaigns.md).
pub const LATERAL_TOLERANCE: f64 = 0.25;

/// A model structure with its calibration (docs/campaigns.md C2: run side by side).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum ModelSet {
    /// The thesis's structure: independent pure-slip main-gear tire \[T\]. Default (the
    /// thesis's results are what the model is validated against).
    #[default]
    Thesis,
    /// The combined-slip main-gear tire \[E\]: the model's answer to how far the thesis's
    /// conclusions survive combined slip.
    Physical,
}

/// The embedded `thesis` set (`model-sets/thesis.ron`).
const THESIS_FILE: &str = include_str!("../../model-sets/thesis.ron");
/// The embedded `physical` set (`model-sets/physical.ron`).
const PHYSICAL_FILE: &str = include_str!("../../model-sets/physical.ron");

impl ModelSet {
    /// Both sets, `thesis` first.
    pub const ALL: [Self; 2] = [Self::Thesis, Self::Physical];

    /// The name in files, tables and on the command line (`thesis`, `physical`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Thesis => "thesis",
            Self::Physical => "physical",
        }
    }

    /// The main-gear tire's slip combination of this set (docs/model.md §6.1).
    pub fn combination(self) -> SlipCombination {
        match self {
            Self::Thesis => SlipCombination::Independent,
            Self::Physical => SlipCombination::Combined,
        }
    }

    /// Gives every Magic Formula tire of `gear` this set's slip combination.
    pub fn apply_combination(self, gear: &mut [crate::gear::GearLeg]) {
        for leg in gear {
            if let TireModelParams::MagicFormula(mf) = &mut leg.tire_model {
                mf.combination = self.combination();
            }
        }
    }

    /// The embedded set file's text (what `rollout campaign calibrate` wrote).
    pub fn file_text(self) -> &'static str {
        match self {
            Self::Thesis => THESIS_FILE,
            Self::Physical => PHYSICAL_FILE,
        }
    }

    /// The set's calibrated parameters, from the embedded file.
    ///
    /// ```
    /// use rollout_sim::calibration::ModelSet;
    /// for set in ModelSet::ALL {
    ///     assert!(set.calibration().validate().is_ok());
    /// }
    /// ```
    pub fn calibration(self) -> Calibration {
        static SETS: OnceLock<[Result<Calibration, String>; 2]> = OnceLock::new();
        let sets = SETS.get_or_init(|| {
            ModelSet::ALL.map(|set| {
                Calibration::from_ron(set.file_text()).map_err(|e| format!("{}: {e}", set.name()))
            })
        });
        match &sets[self as usize] {
            Ok(c) => c.clone(),
            // The embedded files are checked by the crate's tests; a broken one falls back to
            // the documented defaults rather than taking the process down.
            Err(_) => Calibration::uncalibrated(),
        }
    }
}

impl std::fmt::Display for ModelSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for ModelSet {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == s)
            .ok_or_else(|| format!("unknown model set `{s}` (allowed: thesis, physical)"))
    }
}

/// One calibration parameter's allowed range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParameterRange {
    /// Field name in [`Calibration`] and in the set files.
    pub name: &'static str,
    /// Smallest allowed value.
    pub min: f64,
    /// Largest allowed value.
    pub max: f64,
    /// Whether the optimiser moves it on a logarithmic scale (multipliers).
    pub log_scale: bool,
    /// Where the range comes from.
    pub source: &'static str,
}

const fn range(
    name: &'static str,
    min: f64,
    max: f64,
    log_scale: bool,
    source: &'static str,
) -> ParameterRange {
    ParameterRange {
        name,
        min,
        max,
        log_scale,
        source,
    }
}

/// Number of continuous calibration parameters.
pub const PARAMETER_COUNT: usize = 12;

/// The ranges the calibration may use, in [`Calibration::values`] order. Aerodynamic ranges
/// are docs/model.md §5's; the brake demand is bounded by the hydraulic system (§7.3);
/// docs/model.md gives no range for the controller gains and the schedule, so they may move by
/// 0.25–10× (gains) and 0.25–4× (low-speed multipliers) of rollout-control's reference
/// design \[E\].
pub const RANGES: [ParameterRange; PARAMETER_COUNT] = [
    range("c_lift", 0.4, 1.2, false, "docs/model.md §5"),
    range("c_drag", 0.10, 0.30, false, "docs/model.md §5"),
    range(
        "c_y_beta_scale",
        0.25,
        1.0,
        false,
        "docs/model.md §5 (× Stengel)",
    ),
    range(
        "c_n_beta_scale",
        0.25,
        1.0,
        false,
        "docs/model.md §5 (× Stengel)",
    ),
    range(
        "c_l_beta_scale",
        0.25,
        1.0,
        false,
        "docs/model.md §5 (× Stengel)",
    ),
    range(
        "brake_demand_pa",
        0.0,
        20.7e6,
        false,
        "docs/model.md §7.3 (0–P_max)",
    ),
    range(
        "heading_kp_scale",
        0.25,
        10.0,
        true,
        "[E] × rollout-control reference",
    ),
    range(
        "heading_kd_scale",
        0.25,
        10.0,
        true,
        "[E] × rollout-control reference",
    ),
    range(
        "path_ky_scale",
        0.25,
        10.0,
        true,
        "[E] × rollout-control reference",
    ),
    range(
        "path_kv_scale",
        0.25,
        10.0,
        true,
        "[E] × rollout-control reference",
    ),
    range(
        "low_speed_heading_scale",
        0.25,
        4.0,
        true,
        "[E] gain schedule (docs/model.md §8)",
    ),
    range(
        "low_speed_path_scale",
        0.25,
        4.0,
        true,
        "[E] gain schedule (docs/model.md §8)",
    ),
];

/// The calibrated quantities of a model set (docs/campaigns.md: ground-roll lift and drag, the
/// lateral-directional derivatives, the symmetric brake demand, the controller gains and their
/// ground-speed schedule, the nose-wheel mode with steering off).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Calibration {
    /// CL_ground \[D\] (range 0.4–1.2).
    pub c_lift: f64,
    /// CD_ground \[D\] (range 0.10–0.30).
    pub c_drag: f64,
    /// CYβ as a multiple of Stengel's −0.626 /rad \[D\] (range 0.25–1.0).
    pub c_y_beta_scale: f64,
    /// Cnβ as a multiple of Stengel's +0.1434 /rad \[D\] (range 0.25–1.0).
    pub c_n_beta_scale: f64,
    /// Clβ as a multiple of Stengel's −0.165 /rad \[D\] (range 0.25–1.0).
    pub c_l_beta_scale: f64,
    /// Symmetric brake pressure demand to the antiskid, Pa \[D\] (range 0–P_max).
    pub brake_demand_pa: f64,
    /// Heading-loop kp as a multiple of rollout-control's reference 268,342 N·m/rad \[D\]
    /// (range 0.25–10).
    pub heading_kp_scale: f64,
    /// Heading-loop kd as a multiple of the reference 214,674 N·m·s/rad \[D\] (range 0.25–10).
    pub heading_kd_scale: f64,
    /// Path-loop ky as a multiple of the reference 7.119e-3 rad/m \[D\] (range 0.25–10).
    pub path_ky_scale: f64,
    /// Path-loop kv as a multiple of the reference 9.883e-4 rad·s/m \[D\] (range 0.25–10).
    pub path_kv_scale: f64,
    /// Heading-gain multiplier at [`SCHEDULE_LOW_SPEED_M_S`] (1 at
    /// [`SCHEDULE_HIGH_SPEED_M_S`], linear between, held beyond) \[D\] (range 0.25–4).
    pub low_speed_heading_scale: f64,
    /// Path-gain multiplier at [`SCHEDULE_LOW_SPEED_M_S`] \[D\] (range 0.25–4).
    pub low_speed_path_scale: f64,
    /// Nose wheel when steering is not an active axis \[D\].
    pub nose_wheel: NoseWheelMode,
}

impl Calibration {
    /// The uncalibrated starting point: docs/model.md's defaults (Stengel's derivatives, full
    /// braking demand, nose wheel held straight), rollout-control's reference design and a
    /// constant gain schedule.
    pub fn uncalibrated() -> Self {
        Self {
            c_lift: 0.61,
            c_drag: 0.157,
            c_y_beta_scale: 1.0,
            c_n_beta_scale: 1.0,
            c_l_beta_scale: 1.0,
            brake_demand_pa: 20.7e6,
            heading_kp_scale: 1.0,
            heading_kd_scale: 1.0,
            path_ky_scale: 1.0,
            path_kv_scale: 1.0,
            low_speed_heading_scale: 1.0,
            low_speed_path_scale: 1.0,
            nose_wheel: NoseWheelMode::HeldStraight,
        }
    }

    /// The `thesis` set (what the default scenario uses).
    pub fn reference() -> Self {
        ModelSet::Thesis.calibration()
    }

    /// Parses a set file (RON, comments allowed) and validates it.
    pub fn from_ron(text: &str) -> Result<Self, ScenarioError> {
        let c: Self = ron::from_str(text).map_err(|e| ScenarioError::Parse {
            line: e.position.line,
            column: e.position.col,
            message: e.code.to_string(),
        })?;
        c.validate()?;
        Ok(c)
    }

    /// The set as a file: `header` lines as `//` comments, then pretty RON.
    pub fn to_ron_file(&self, header: &[String]) -> String {
        let config = ron::ser::PrettyConfig::new()
            .struct_names(false)
            .indentor("    ".to_owned());
        let mut out = String::new();
        for line in header {
            out.push_str("// ");
            out.push_str(line);
            out.push('\n');
        }
        // Serialising plain data with derived impls cannot fail.
        out.push_str(&ron::ser::to_string_pretty(self, config).unwrap_or_default());
        out.push('\n');
        out
    }

    /// The values in [`RANGES`] order (the nose-wheel mode is not a number and not listed).
    pub fn values(&self) -> [f64; PARAMETER_COUNT] {
        [
            self.c_lift,
            self.c_drag,
            self.c_y_beta_scale,
            self.c_n_beta_scale,
            self.c_l_beta_scale,
            self.brake_demand_pa,
            self.heading_kp_scale,
            self.heading_kd_scale,
            self.path_ky_scale,
            self.path_kv_scale,
            self.low_speed_heading_scale,
            self.low_speed_path_scale,
        ]
    }

    /// The set with the values of [`RANGES`] order replaced (nose-wheel mode kept).
    pub fn with_values(&self, v: [f64; PARAMETER_COUNT]) -> Self {
        Self {
            c_lift: v[0],
            c_drag: v[1],
            c_y_beta_scale: v[2],
            c_n_beta_scale: v[3],
            c_l_beta_scale: v[4],
            brake_demand_pa: v[5],
            heading_kp_scale: v[6],
            heading_kd_scale: v[7],
            path_ky_scale: v[8],
            path_kv_scale: v[9],
            low_speed_heading_scale: v[10],
            low_speed_path_scale: v[11],
            nose_wheel: self.nose_wheel,
        }
    }

    /// The values on the optimiser's unit scale: 0 at each range's minimum, 1 at its maximum
    /// (logarithmic for the multipliers).
    pub fn to_unit(&self) -> [f64; PARAMETER_COUNT] {
        let v = self.values();
        std::array::from_fn(|i| {
            let r = &RANGES[i];
            if r.log_scale {
                (v[i] / r.min).ln() / (r.max / r.min).ln()
            } else {
                (v[i] - r.min) / (r.max - r.min)
            }
        })
    }

    /// The set at unit-scale point `u` (each coordinate clamped to [0, 1]), nose-wheel mode
    /// `nose_wheel`.
    pub fn from_unit(u: &[f64; PARAMETER_COUNT], nose_wheel: NoseWheelMode) -> Self {
        let v = std::array::from_fn(|i| {
            let r = &RANGES[i];
            let x = u[i].clamp(0.0, 1.0);
            if r.log_scale {
                r.min * (r.max / r.min).powf(x)
            } else {
                r.min + x * (r.max - r.min)
            }
        });
        Self {
            nose_wheel,
            ..Self::uncalibrated()
        }
        .with_values(v)
    }

    /// Checks every value against [`RANGES`].
    pub fn validate(&self) -> Result<(), ScenarioError> {
        for (r, v) in RANGES.iter().zip(self.values()) {
            check_range(&format!("calibration.{}", r.name), v, r.min, r.max)?;
        }
        Ok(())
    }

    /// The aerodynamic coefficients: Stengel's set with the calibrated CL, CD, CYβ, Cnβ, Clβ.
    pub fn aero(&self) -> AeroCoefficients {
        AeroCoefficients {
            c_lift: self.c_lift,
            c_drag: self.c_drag,
            c_y_beta: self.c_y_beta_scale * STENGEL_C_Y_BETA,
            c_n_beta: self.c_n_beta_scale * STENGEL_C_N_BETA,
            c_l_beta: self.c_l_beta_scale * STENGEL_C_L_BETA,
            ..AeroCoefficients::business_jet_a()
        }
    }

    /// The gain schedule: the low-speed multipliers at [`SCHEDULE_LOW_SPEED_M_S`], 1 at
    /// [`SCHEDULE_HIGH_SPEED_M_S`].
    pub fn schedule(&self) -> GainSchedule {
        GainSchedule::two_point(
            SCHEDULE_LOW_SPEED_M_S,
            self.low_speed_heading_scale,
            self.low_speed_path_scale,
            SCHEDULE_HIGH_SPEED_M_S,
            1.0,
            1.0,
        )
        // Inside RANGES (0.25–4) the two points always validate; an out-of-range set (never
        // accepted by `validate`) gets the constant schedule.
        .unwrap_or_default()
    }

    /// The controller: rollout-control's reference with the loop gains scaled and scheduled.
    pub fn controller(&self) -> ControllerParams {
        let mut c = ControllerParams::reference();
        c.heading.kp_nm_per_rad *= self.heading_kp_scale;
        c.heading.kd_nm_s_per_rad *= self.heading_kd_scale;
        c.path.ky_rad_per_m *= self.path_ky_scale;
        c.path.kv_rad_s_per_m *= self.path_kv_scale;
        c.schedule = self.schedule();
        c
    }

    /// Applies the set to a scenario (aerodynamics, nose-wheel mode, brake demand, gains and
    /// schedule); the main-gear Magic Formula tires take `set`'s slip combination.
    pub fn apply(&self, s: &mut Scenario, set: ModelSet) {
        s.model_set = set;
        s.aircraft.aero = AeroCoefficients {
            lift_drag_pressure: s.aircraft.aero.lift_drag_pressure,
            ..self.aero()
        };
        s.control.nose_wheel = self.nose_wheel;
        s.braking.demand_pa = self.brake_demand_pa;
        s.control.controller = self.controller();
        set.apply_combination(&mut s.aircraft.gear);
    }
}

/// One row of thesis Table 3.1 (dry runway, bump gust).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TargetRow {
    /// Configuration name (`R`, `S`, `DB`, `S+DB`, `S+DB+R`).
    pub config: &'static str,
    /// Max yaw angle, deg.
    pub max_yaw_deg: f64,
    /// Max lateral displacement, m.
    pub max_lateral_m: f64,
    /// Path, m.
    pub path_m: f64,
    /// Time, s.
    pub time_s: f64,
}

const fn row(config: &'static str, yaw: f64, lateral: f64, path: f64, time: f64) -> TargetRow {
    TargetRow {
        config,
        max_yaw_deg: yaw,
        max_lateral_m: lateral,
        path_m: path,
        time_s: time,
    }
}

/// Thesis Table 3.1, dry runway, bump gust \[T\] (docs/campaigns.md), in configuration order.
pub const TABLE_3_1_DRY_BUMP: [TargetRow; 5] = [
    row("R", 1.59, 0.64, 738.0, 20.0),
    row("S", 0.96, 0.39, 739.0, 39.0),
    row("DB", 0.81, 0.37, 738.0, 39.0),
    row("S+DB", 0.74, 0.33, 737.0, 39.0),
    row("S+DB+R", 0.73, 0.32, 737.0, 39.0),
];

/// Relative residuals of one run against its target row: (yaw, lateral, path, time), each
/// (model − thesis)/thesis.
pub fn residuals(target: &TargetRow, s: &Summary) -> [f64; 4] {
    let r = |m: f64, t: f64| (m - t) / t;
    [
        r(s.max_yaw_deg, target.max_yaw_deg),
        r(s.max_lateral_m, target.max_lateral_m),
        r(s.path_m, target.path_m),
        r(s.time_s, target.time_s),
    ]
}

/// The fit cost of one configuration: squared relative residuals (each capped at
/// [`RESIDUAL_CAP`]) with the path weighted [`PATH_WEIGHT`]×, plus [`BAND_WEIGHT`]× the
/// squared excess beyond the tolerance bands. The time is not fitted (docs/campaigns.md: the
/// thesis's low-speed creep is not described).
pub fn fit_cost(target: &TargetRow, s: &Summary) -> f64 {
    let [y, l, p, _] = residuals(target, s).map(|r| {
        if r.is_finite() {
            r.clamp(-RESIDUAL_CAP, RESIDUAL_CAP)
        } else {
            RESIDUAL_CAP
        }
    });
    let beyond = |r: f64, tol: f64| (r.abs() - tol).max(0.0).powi(2);
    PATH_WEIGHT * p * p
        + y * y
        + l * l
        + BAND_WEIGHT
            * (beyond(p, PATH_TOLERANCE)
                + beyond(y, LATERAL_TOLERANCE)
                + beyond(l, LATERAL_TOLERANCE))
}

/// What a constraint run must show (the thesis's findings, docs/campaigns.md).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Requirement {
    /// No terminal outcome: the run ends `stopped` (or at the time cap).
    NoTerminalOutcome,
    /// The aircraft leaves the lateral corridor.
    LeavesCorridor,
}

impl Requirement {
    /// Short text for reports.
    pub fn describe(self) -> &'static str {
        match self {
            Self::NoTerminalOutcome => "no terminal outcome",
            Self::LeavesCorridor => "leaves the corridor",
        }
    }
}

/// The constraint runs: S and DB in every condition and every configuration under the bump
/// gust (thesis Table 3.1 reports them all as roll-outs) with no terminal outcome; R on
/// dry/constant leaving the corridor.
pub fn constraint_jobs() -> Vec<(Condition, AxisConfig, Requirement)> {
    let mut jobs: Vec<_> = Condition::ALL
        .iter()
        .flat_map(|&c| {
            AxisConfig::ALL
                .into_iter()
                .filter(move |&k| {
                    c.gust == GustCase::Bump || matches!(k, AxisConfig::S | AxisConfig::Db)
                })
                .map(move |k| (c, k, Requirement::NoTerminalOutcome))
        })
        .collect();
    jobs.push((
        Condition {
            runway: RunwayCase::Dry,
            gust: GustCase::Constant,
        },
        AxisConfig::R,
        Requirement::LeavesCorridor,
    ));
    jobs
}

/// One run of an evaluation: its condition, configuration and summary (or the error that
/// ended it).
#[derive(Clone, Debug)]
pub struct EvaluatedRun {
    /// Condition.
    pub condition: Condition,
    /// Active axes.
    pub config: AxisConfig,
    /// The run's summary, or its error as text (a failed run).
    pub summary: Result<Summary, String>,
}

/// A violated constraint.
#[derive(Clone, Debug, PartialEq)]
pub struct Violation {
    /// Condition of the run.
    pub condition: Condition,
    /// Active axes.
    pub config: AxisConfig,
    /// What the run had to show.
    pub requirement: Requirement,
    /// How badly, in [0, 1]: for a terminal outcome, the share of the roll-out it cut off
    /// ((time cap − outcome time)/time cap; 1 for a failed run); for a corridor kept, the
    /// share of the corridor left unused.
    pub magnitude: f64,
    /// What happened, for reports (outcome name and time, or the displacement).
    pub detail: String,
}

/// The result of one calibration candidate.
#[derive(Clone, Debug)]
pub struct Evaluation {
    /// The five calibration-condition runs, in [`TABLE_3_1_DRY_BUMP`] order.
    pub fit_runs: Vec<EvaluatedRun>,
    /// The constraint runs not already among the fit runs, in [`constraint_jobs`] order
    /// minus the calibration condition's.
    pub constraint_runs: Vec<EvaluatedRun>,
    /// Σ [`fit_cost`] over the five configurations (a failed run counts as capped residuals).
    pub fit_cost: f64,
    /// The violated constraints.
    pub violations: Vec<Violation>,
}

impl Evaluation {
    /// The objective: the fit cost, plus [`VIOLATION_BASE`] and [`VIOLATION_UNIT`]·(1 +
    /// magnitude) per violation when any constraint is violated.
    pub fn cost(&self) -> f64 {
        if self.violations.is_empty() {
            self.fit_cost
        } else {
            VIOLATION_BASE
                + self
                    .violations
                    .iter()
                    .map(|v| VIOLATION_UNIT * (1.0 + v.magnitude))
                    .sum::<f64>()
                + self.fit_cost
        }
    }

    /// Whether every constraint holds.
    pub fn feasible(&self) -> bool {
        self.violations.is_empty()
    }

    /// The relative residual vector of the fit (yaw, lateral, path per configuration, capped
    /// at ±[`RESIDUAL_CAP`]; a failed run counts as the cap): 15 numbers, the data of the
    /// identifiability analysis.
    pub fn residual_vector(&self) -> Vec<f64> {
        TABLE_3_1_DRY_BUMP
            .iter()
            .zip(&self.fit_runs)
            .flat_map(|(t, r)| match &r.summary {
                Ok(s) => {
                    let [y, l, p, _] = residuals(t, s);
                    [y, l, p].map(|x| {
                        if x.is_finite() {
                            x.clamp(-RESIDUAL_CAP, RESIDUAL_CAP)
                        } else {
                            RESIDUAL_CAP
                        }
                    })
                }
                Err(_) => [RESIDUAL_CAP; 3],
            })
            .collect()
    }
}

/// The base scenario of a calibration of `set`: the default scenario in the campaigns' fast
/// integration mode, its calibrated quantities to be replaced by the candidate's.
pub fn base_scenario(set: ModelSet) -> Scenario {
    Scenario::for_model_set(set).with_integrator(crate::IntegrationMethod::Fast)
}

/// The violation a constraint run shows, if any.
fn violation(
    condition: Condition,
    config: AxisConfig,
    requirement: Requirement,
    run: &Result<Summary, String>,
    time_cap_s: f64,
    corridor_m: f64,
) -> Option<Violation> {
    let v = |magnitude: f64, detail: String| Violation {
        condition,
        config,
        requirement,
        magnitude: magnitude.clamp(0.0, 1.0),
        detail,
    };
    match (requirement, run) {
        (_, Err(e)) => Some(v(1.0, format!("failed: {e}"))),
        (Requirement::NoTerminalOutcome, Ok(s)) => s.outcome.is_terminal().then(|| {
            v(
                (time_cap_s - s.outcome_time_s) / time_cap_s,
                format!("{} at {:.2} s", s.outcome.name(), s.outcome_time_s),
            )
        }),
        (Requirement::LeavesCorridor, Ok(s)) => (!s.corridor_excursion).then(|| {
            v(
                1.0 - s.max_lateral_m / corridor_m,
                format!("kept the corridor (max {:.2} m)", s.max_lateral_m),
            )
        }),
    }
}

/// Runs the fit and the constraint runs of candidate `c` of model set `set` (in parallel
/// through [`par_map`] when called from a thread pool; results in a fixed order).
pub fn evaluate(c: &Calibration, set: ModelSet, progress: &(dyn Fn() + Sync)) -> Evaluation {
    let mut base = base_scenario(set);
    c.apply(&mut base, set);
    let calibration_jobs: Vec<(Condition, AxisConfig)> = AxisConfig::ALL
        .iter()
        .map(|&k| (Condition::CALIBRATION, k))
        .collect();
    let constraints = constraint_jobs();
    let extra: Vec<(Condition, AxisConfig)> = constraints
        .iter()
        .filter(|(cond, _, _)| *cond != Condition::CALIBRATION)
        .map(|&(cond, k, _)| (cond, k))
        .collect();
    let jobs: Vec<(Condition, AxisConfig)> =
        calibration_jobs.iter().chain(&extra).copied().collect();
    let results = par_map(
        &jobs,
        |&(cond, k)| {
            let s = scenario(&base, cond, k, FailureCase::None, false);
            simulate(&s).map(|o| o.summary).map_err(|e| e.to_string())
        },
        progress,
    );
    let runs: Vec<EvaluatedRun> = jobs
        .iter()
        .zip(results)
        .map(|(&(condition, config), summary)| EvaluatedRun {
            condition,
            config,
            summary,
        })
        .collect();
    let (fit_runs, constraint_runs) = runs.split_at(calibration_jobs.len());
    let fit_cost = TABLE_3_1_DRY_BUMP
        .iter()
        .zip(fit_runs)
        .map(|(t, r)| match &r.summary {
            Ok(s) => fit_cost(t, s),
            Err(_) => {
                (PATH_WEIGHT + 2.0) * RESIDUAL_CAP * RESIDUAL_CAP
                    + 3.0 * BAND_WEIGHT * RESIDUAL_CAP * RESIDUAL_CAP
            }
        })
        .sum();
    let find = |cond: Condition, k: AxisConfig| {
        runs.iter()
            .find(|r| r.condition == cond && r.config == k)
            .map(|r| &r.summary)
    };
    let violations = constraints
        .iter()
        .filter_map(|&(cond, k, req)| {
            let run = find(cond, k)?;
            let cap = if k == AxisConfig::R {
                base.stop
                    .time_cap_s
                    .min(crate::campaign::directional::RUDDER_ONLY_TIME_CAP_S)
            } else {
                base.stop.time_cap_s
            };
            violation(cond, k, req, run, cap, base.metrics.corridor_half_width_m)
        })
        .collect();
    Evaluation {
        fit_runs: fit_runs.to_vec(),
        constraint_runs: constraint_runs.to_vec(),
        fit_cost,
        violations,
    }
}

/// The calibration table in Markdown (thesis and model side by side, with relative
/// residuals); `runs` are the five configuration summaries in [`TABLE_3_1_DRY_BUMP`] order.
/// Numbers are rounded (yaw, lateral to 0.01, path to 1 m, time to 0.1 s, residuals to 1 %),
/// so the generated docs are stable against round-off.
pub fn calibration_table_markdown(runs: &[Summary]) -> String {
    let mut out = String::from(
        "| config | max yaw [deg] thesis | model | Δ | max lateral [m] thesis | model | Δ | path [m] thesis | model | Δ | time [s] thesis | model | Δ | outcome |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (t, s) in TABLE_3_1_DRY_BUMP.iter().zip(runs) {
        let [ry, rl, rp, rt] = residuals(t, s);
        let pct = |r: f64| format!("{:+.0} %", 100.0 * r);
        out.push_str(&format!(
            "| {} | {:.2} | {:.2} | {} | {:.2} | {:.2} | {} | {:.0} | {:.0} | {} | {:.0} | {:.1} | {} | {} |\n",
            t.config,
            t.max_yaw_deg,
            s.max_yaw_deg,
            pct(ry),
            t.max_lateral_m,
            s.max_lateral_m,
            pct(rl),
            t.path_m,
            s.path_m,
            pct(rp),
            t.time_s,
            s.time_s,
            pct(rt),
            s.outcome.name(),
        ));
    }
    out
}

fn format_value(name: &str, v: f64) -> String {
    if name == "brake_demand_pa" {
        format!("{:.2} MPa", v / 1e6)
    } else {
        format!("{v:.3}")
    }
}

/// The calibrated parameter sets in Markdown: name, docs/model.md default, each set's value,
/// allowed range and its source; the nose-wheel mode last.
pub fn parameters_markdown(sets: &[(ModelSet, Calibration)]) -> String {
    let u = Calibration::uncalibrated();
    let mut out = String::from("| parameter | docs/model.md default |");
    for (set, _) in sets {
        out.push_str(&format!(" {set} [D] |"));
    }
    out.push_str(" range | range source |\n|---|---|");
    for _ in sets {
        out.push_str("---|");
    }
    out.push_str("---|---|\n");
    for (i, r) in RANGES.iter().enumerate() {
        out.push_str(&format!(
            "| {} | {} |",
            r.name,
            format_value(r.name, u.values()[i])
        ));
        for (_, c) in sets {
            out.push_str(&format!(" {} |", format_value(r.name, c.values()[i])));
        }
        out.push_str(&format!(
            " {} – {} | {} |\n",
            format_value(r.name, r.min),
            format_value(r.name, r.max),
            r.source
        ));
    }
    out.push_str(&format!(
        "| nose_wheel (steering off) | {:?} |",
        u.nose_wheel
    ));
    for (_, c) in sets {
        out.push_str(&format!(" {:?} |", c.nose_wheel));
    }
    out.push_str(" HeldStraight, FreeCaster | docs/model.md §8 |\n");
    out
}

/// The report's residual section of an evaluation (Markdown, rounded like the other generated
/// tables): each configuration of the calibration condition with its relative residuals.
pub fn residuals_markdown(e: &Evaluation) -> String {
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(o, "## Residuals (dry runway, bump gust)\n");
    let _ = writeln!(
        o,
        "Tolerances: path ±{:.0} %, max yaw and max lateral displacement ±{:.0} %.\n",
        100.0 * PATH_TOLERANCE,
        100.0 * LATERAL_TOLERANCE
    );
    let _ = writeln!(
        o,
        "| config | max yaw [deg] | Δ | max lateral [m] | Δ | path [m] | Δ | time [s] | Δ | outcome |\n|---|---|---|---|---|---|---|---|---|---|"
    );
    for (t, r) in TABLE_3_1_DRY_BUMP.iter().zip(&e.fit_runs) {
        match &r.summary {
            Ok(s) => {
                let [y, l, p, tm] = residuals(t, s);
                let _ = writeln!(
                    o,
                    "| {} | {:.2} | {:+.0} % | {:.2} | {:+.0} % | {:.0} | {:+.0} % | {:.1} | {:+.0} % | {} |",
                    t.config,
                    s.max_yaw_deg,
                    100.0 * y,
                    s.max_lateral_m,
                    100.0 * l,
                    s.path_m,
                    100.0 * p,
                    s.time_s,
                    100.0 * tm,
                    s.outcome.name()
                );
            }
            Err(err) => {
                let _ = writeln!(o, "| {} | failed: {err} | | | | | | | | failed |", t.config);
            }
        }
    }
    o.push('\n');
    o
}

/// The report's constraint section of an evaluation (Markdown): each constraint run, what it
/// had to show, its outcome, and whether it did.
pub fn constraints_markdown(e: &Evaluation) -> String {
    use std::fmt::Write as _;
    let mut o = String::new();
    let _ = writeln!(o, "## Constraints (the thesis's findings)\n");
    let _ = writeln!(
        o,
        "| condition | config | requirement | outcome | max lateral [m] | met |\n|---|---|---|---|---|---|"
    );
    for (cond, k, req) in constraint_jobs() {
        let Some(run) = e
            .fit_runs
            .iter()
            .chain(&e.constraint_runs)
            .find(|r| r.condition == cond && r.config == k)
        else {
            continue;
        };
        let violated = e
            .violations
            .iter()
            .find(|v| v.condition == cond && v.config == k);
        let (outcome, lateral) = match &run.summary {
            Ok(s) => (
                format!("{} ({:.1} s)", s.outcome.name(), s.outcome_time_s),
                format!("{:.2}", s.max_lateral_m),
            ),
            Err(err) => (format!("failed: {err}"), String::new()),
        };
        let _ = writeln!(
            o,
            "| {} / {} | {} | {} | {} | {} | {} |",
            cond.runway.name(),
            cond.gust.name(),
            k.name(),
            req.describe(),
            outcome,
            lateral,
            match violated {
                None => "yes".to_owned(),
                Some(v) => format!("**no** ({})", v.detail),
            }
        );
    }
    o.push('\n');
    o
}
