//! Calibration of the reference scenario against thesis Table 3.1, dry runway, bump gust
//! (docs/campaigns.md "Calibration target"): the calibrated parameter set, its allowed ranges, the
//! target table and the residuals.
//!
//! Only the parameters docs/campaigns.md and docs/model.md leave to calibration are moved, each inside the
//! range docs/model.md gives (or, for the controller design, inside the range its own design
//! rules admit); the model structure is untouched. [`Calibration::reference`] is what
//! [`Scenario::default_scenario`](crate::Scenario::default_scenario) uses; the search that
//! produced it is `cargo run --release -p rollout-sim --example calibrate`.

use crate::aircraft::AeroCoefficients;
use crate::error::{check_range, ScenarioError};
use crate::metrics::Summary;
use crate::scenario::NoseWheelMode;
use rollout_control::ControllerParams;

/// Stengel's CYβ, /rad \[S\] (docs/model.md §5): the reference of the CYβ scale.
pub const STENGEL_C_Y_BETA: f64 = -0.626;
/// Stengel's Cnβ, /rad \[S\] (docs/model.md §5): the reference of the Cnβ scale.
pub const STENGEL_C_N_BETA: f64 = 0.1434;

/// CL_ground after the calibration to thesis Table 3.1 dry/bump \[S\]\[D\] (range 0.4–1.2,
/// docs/model.md §5): left at docs/model.md's 0.61. The thesis's 738 m path needs CL ≈ 1.0 with CD at its
/// floor, which unloads the wheels so much that the aircraft can no longer hold the constant
/// gust (docs/validation.md); the path residual is reported instead.
pub const CALIBRATED_C_LIFT: f64 = 0.61;
/// CD_ground after the calibration \[S\]\[D\] (range 0.10–0.30, docs/model.md §5): left at
/// docs/model.md's 0.157 (see [`CALIBRATED_C_LIFT`]).
pub const CALIBRATED_C_DRAG: f64 = 0.157;
/// CYβ as a multiple of Stengel's −0.626 /rad, calibrated \[D\] (range 0.25–1.0, docs/model.md §5):
/// CYβ = −0.281 /rad; the gust's side force sets the lateral drift under the bump.
pub const CALIBRATED_C_Y_BETA_SCALE: f64 = 0.4487;
/// Cnβ as a multiple of Stengel's +0.1434 /rad, calibrated \[D\] (range 0.25–1.0, docs/model.md
/// §5): Cnβ = 0.0930 /rad, a gust yawing moment below the gear's restoring moment.
pub const CALIBRATED_C_N_BETA_SCALE: f64 = 0.6484;
/// Symmetric brake demand, calibrated \[D\] (range 0–P_max, docs/model.md §7.3): P_max, braking
/// governed by the antiskid at λ* (a lower demand also caps the differential brakes).
pub const CALIBRATED_BRAKE_DEMAND_PA: f64 = 20.7e6;
/// Heading-loop kp multiple, calibrated \[D\] (range 0.25–10 \[E\]): kp = 849,839 N·m/rad.
pub const CALIBRATED_HEADING_KP_SCALE: f64 = 3.167;
/// Heading-loop kd multiple, calibrated \[D\] (range 0.25–10 \[E\]): kd = 191,296 N·m·s/rad.
pub const CALIBRATED_HEADING_KD_SCALE: f64 = 0.8911;
/// Path-loop ky multiple, calibrated \[D\] (range 0.25–10 \[E\]): ky = 0.02826 rad/m.
pub const CALIBRATED_PATH_KY_SCALE: f64 = 3.970;
/// Path-loop kv multiple, calibrated \[D\] (range 0.25–10 \[E\]): kv = 1.567e-3 rad·s/m.
pub const CALIBRATED_PATH_KV_SCALE: f64 = 1.586;

/// One calibration parameter's allowed range: (name, min, max, source of the range).
pub type ParameterRange = (&'static str, f64, f64, &'static str);

/// The ranges the calibration may use. Aerodynamic ranges are docs/model.md §5's; the brake demand
/// is bounded by the hydraulic system (docs/model.md §7.3); docs/model.md gives no range for the
/// controller gains, so they may move by 0.25–10× rollout-control's reference design \[E\].
pub const RANGES: [ParameterRange; 9] = [
    ("c_lift", 0.4, 1.2, "docs/model.md §5"),
    ("c_drag", 0.10, 0.30, "docs/model.md §5"),
    ("c_y_beta_scale", 0.25, 1.0, "docs/model.md §5 (× Stengel)"),
    ("c_n_beta_scale", 0.25, 1.0, "docs/model.md §5 (× Stengel)"),
    (
        "brake_demand_pa",
        0.0,
        20.7e6,
        "docs/model.md §7.3 (0–P_max)",
    ),
    (
        "heading_kp_scale",
        0.25,
        10.0,
        "[E] × rollout-control reference",
    ),
    (
        "heading_kd_scale",
        0.25,
        10.0,
        "[E] × rollout-control reference",
    ),
    (
        "path_ky_scale",
        0.25,
        10.0,
        "[E] × rollout-control reference",
    ),
    (
        "path_kv_scale",
        0.25,
        10.0,
        "[E] × rollout-control reference",
    ),
];

/// The calibrated quantities (docs/campaigns.md: ground-roll lift and drag, the lateral-directional
/// derivatives, the nose-wheel mode with steering off, the symmetric brake demand, the
/// controller gains through their design).
#[derive(Clone, Debug, PartialEq)]
pub struct Calibration {
    /// CL_ground \[D\] (calibrated, range 0.4–1.2).
    pub c_lift: f64,
    /// CD_ground \[D\] (calibrated, range 0.10–0.30).
    pub c_drag: f64,
    /// CYβ as a multiple of Stengel's −0.626 /rad \[D\] (calibrated, range 0.25–1.0).
    pub c_y_beta_scale: f64,
    /// Cnβ as a multiple of Stengel's +0.1434 /rad \[D\] (calibrated, range 0.25–1.0).
    pub c_n_beta_scale: f64,
    /// Nose wheel when steering is not an active axis \[D\] (calibrated).
    pub nose_wheel: NoseWheelMode,
    /// Symmetric brake pressure demand to the antiskid, Pa \[D\] (calibrated, range 0–P_max).
    pub brake_demand_pa: f64,
    /// Heading-loop proportional gain kp as a multiple of rollout-control's reference
    /// 268,342 N·m/rad \[D\] (calibrated, range 0.25–10).
    pub heading_kp_scale: f64,
    /// Heading-loop yaw-rate gain kd as a multiple of the reference 214,674 N·m·s/rad \[D\]
    /// (calibrated, range 0.25–10).
    pub heading_kd_scale: f64,
    /// Path-loop lateral-offset gain ky as a multiple of the reference 7.119e-3 rad/m \[D\]
    /// (calibrated, range 0.25–10).
    pub path_ky_scale: f64,
    /// Path-loop lateral-velocity gain kv as a multiple of the reference 9.883e-4 rad·s/m
    /// \[D\] (calibrated, range 0.25–10).
    pub path_kv_scale: f64,
}

impl Calibration {
    /// The uncalibrated starting point: docs/model.md's defaults (Stengel's derivatives, full
    /// braking demand, nose wheel held straight) and rollout-control's reference design.
    pub fn uncalibrated() -> Self {
        Self {
            c_lift: 0.61,
            c_drag: 0.157,
            c_y_beta_scale: 1.0,
            c_n_beta_scale: 1.0,
            nose_wheel: NoseWheelMode::HeldStraight,
            brake_demand_pa: 20.7e6,
            heading_kp_scale: 1.0,
            heading_kd_scale: 1.0,
            path_ky_scale: 1.0,
            path_kv_scale: 1.0,
        }
    }

    /// The calibrated set \[D\] "calibrated to thesis Table 3.1 dry/bump" (docs/validation.md
    /// gives the rationale and the residuals).
    ///
    /// ```
    /// let c = rollout_sim::Calibration::reference();
    /// assert!(c.validate().is_ok());
    /// ```
    pub fn reference() -> Self {
        Self {
            c_lift: CALIBRATED_C_LIFT,
            c_drag: CALIBRATED_C_DRAG,
            c_y_beta_scale: CALIBRATED_C_Y_BETA_SCALE,
            c_n_beta_scale: CALIBRATED_C_N_BETA_SCALE,
            nose_wheel: NoseWheelMode::HeldStraight,
            brake_demand_pa: CALIBRATED_BRAKE_DEMAND_PA,
            heading_kp_scale: CALIBRATED_HEADING_KP_SCALE,
            heading_kd_scale: CALIBRATED_HEADING_KD_SCALE,
            path_ky_scale: CALIBRATED_PATH_KY_SCALE,
            path_kv_scale: CALIBRATED_PATH_KV_SCALE,
        }
    }

    /// The values in [`RANGES`] order (the nose-wheel mode is not a number and not listed).
    pub fn values(&self) -> [f64; 9] {
        [
            self.c_lift,
            self.c_drag,
            self.c_y_beta_scale,
            self.c_n_beta_scale,
            self.brake_demand_pa,
            self.heading_kp_scale,
            self.heading_kd_scale,
            self.path_ky_scale,
            self.path_kv_scale,
        ]
    }

    /// The set with the values of [`RANGES`] order replaced (nose-wheel mode kept).
    pub fn with_values(&self, v: [f64; 9]) -> Self {
        Self {
            c_lift: v[0],
            c_drag: v[1],
            c_y_beta_scale: v[2],
            c_n_beta_scale: v[3],
            brake_demand_pa: v[4],
            heading_kp_scale: v[5],
            heading_kd_scale: v[6],
            path_ky_scale: v[7],
            path_kv_scale: v[8],
            nose_wheel: self.nose_wheel,
        }
    }

    /// Checks every value against [`RANGES`].
    pub fn validate(&self) -> Result<(), ScenarioError> {
        for ((name, lo, hi, _), v) in RANGES.iter().zip(self.values()) {
            check_range(&format!("calibration.{name}"), v, *lo, *hi)?;
        }
        Ok(())
    }

    /// The aerodynamic coefficients: Stengel's set with the calibrated CL, CD, CYβ, Cnβ.
    pub fn aero(&self) -> AeroCoefficients {
        AeroCoefficients {
            c_lift: self.c_lift,
            c_drag: self.c_drag,
            c_y_beta: self.c_y_beta_scale * STENGEL_C_Y_BETA,
            c_n_beta: self.c_n_beta_scale * STENGEL_C_N_BETA,
            ..AeroCoefficients::business_jet_a()
        }
    }

    /// The controller: rollout-control's reference with the loop gains scaled.
    pub fn controller(&self) -> ControllerParams {
        let mut c = ControllerParams::reference();
        c.heading.kp_nm_per_rad *= self.heading_kp_scale;
        c.heading.kd_nm_s_per_rad *= self.heading_kd_scale;
        c.path.ky_rad_per_m *= self.path_ky_scale;
        c.path.kv_rad_s_per_m *= self.path_kv_scale;
        c
    }

    /// Applies the set to a scenario (aerodynamics, nose-wheel mode, brake demand, gains).
    pub fn apply(&self, s: &mut crate::Scenario) {
        s.aircraft.aero = self.aero();
        s.control.nose_wheel = self.nose_wheel;
        s.braking.demand_pa = self.brake_demand_pa;
        s.control.controller = self.controller();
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

/// Thesis Table 3.1, dry runway, bump gust \[T\] (docs/campaigns.md), in configuration order.
pub const TABLE_3_1_DRY_BUMP: [TargetRow; 5] = [
    TargetRow {
        config: "R",
        max_yaw_deg: 1.59,
        max_lateral_m: 0.64,
        path_m: 738.0,
        time_s: 20.0,
    },
    TargetRow {
        config: "S",
        max_yaw_deg: 0.96,
        max_lateral_m: 0.39,
        path_m: 739.0,
        time_s: 39.0,
    },
    TargetRow {
        config: "DB",
        max_yaw_deg: 0.81,
        max_lateral_m: 0.37,
        path_m: 738.0,
        time_s: 39.0,
    },
    TargetRow {
        config: "S+DB",
        max_yaw_deg: 0.74,
        max_lateral_m: 0.33,
        path_m: 737.0,
        time_s: 39.0,
    },
    TargetRow {
        config: "S+DB+R",
        max_yaw_deg: 0.73,
        max_lateral_m: 0.32,
        path_m: 737.0,
        time_s: 39.0,
    },
];

/// Test tolerance on the path, relative (docs/campaigns.md: ±5 %).
pub const PATH_TOLERANCE: f64 = 0.05;
/// Test tolerance on max yaw and max lateral displacement, relative (±25 %, docs/campaigns.md "Calibration target").
pub const LATERAL_TOLERANCE: f64 = 0.25;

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

/// The search's cost of one configuration: squared relative residuals, path weighted 4×
/// (the primary target), time weighted 0.05× (matched only as far as physically justified).
pub fn cost(target: &TargetRow, s: &Summary) -> f64 {
    let [y, l, p, t] = residuals(target, s);
    y * y + l * l + 4.0 * p * p + 0.05 * t * t
}

/// The calibration table in Markdown (thesis and model side by side, with relative
/// residuals); `runs` are the five configuration summaries in [`TABLE_3_1_DRY_BUMP`] order.
/// Numbers are rounded (yaw, lateral to 0.01, path to 1 m, time to 0.1 s, residuals to 1 %),
/// so the generated docs are stable against round-off.
pub fn calibration_table_markdown(runs: &[Summary]) -> String {
    let mut out = String::from(
        "| config | max yaw [deg] thesis | model | Δ | max lateral [m] thesis | model | Δ | path [m] thesis | model | Δ | time [s] thesis | model | Δ |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (t, s) in TABLE_3_1_DRY_BUMP.iter().zip(runs) {
        let [ry, rl, rp, rt] = residuals(t, s);
        let pct = |r: f64| format!("{:+.0} %", 100.0 * r);
        out.push_str(&format!(
            "| {} | {:.2} | {:.2} | {} | {:.2} | {:.2} | {} | {:.0} | {:.0} | {} | {:.0} | {:.1} | {} |\n",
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
        ));
    }
    out
}

/// The calibrated parameter set in Markdown: name, uncalibrated (docs/model.md) value, calibrated
/// value, allowed range and its source; the nose-wheel mode last.
pub fn parameters_markdown(c: &Calibration) -> String {
    let u = Calibration::uncalibrated();
    let mut out = String::from(
        "| parameter | docs/model.md default | calibrated [D] | range | range source |\n|---|---|---|---|---|\n",
    );
    let fmt = |name: &str, v: f64| {
        if name == "brake_demand_pa" {
            format!("{:.2} MPa", v / 1e6)
        } else {
            format!("{v:.3}")
        }
    };
    for ((name, lo, hi, src), (a, b)) in RANGES.iter().zip(u.values().into_iter().zip(c.values())) {
        out.push_str(&format!(
            "| {name} | {} | {} | {} – {} | {src} |\n",
            fmt(name, a),
            fmt(name, b),
            fmt(name, *lo),
            fmt(name, *hi)
        ));
    }
    out.push_str(&format!(
        "| nose_wheel (steering off) | {:?} | {:?} | HeldStraight, FreeCaster | docs/model.md §8 |\n",
        u.nose_wheel, c.nose_wheel
    ));
    out
}
