//! Summary metrics of one roll-out (docs/campaigns.md "Metrics of one roll-out"), accumulated
//! step by step while the run goes, so nothing has to be stored.

use crate::events::StopReason;
use crate::outcome::{Outcome, OutcomeDetail};
use crate::state::WorkLedger;
use crate::tread::{PerTire, TireWear};
use serde::Serialize;

/// A value per main wheel of the reference tricycle (its `left` and `right` legs): what the
/// jet life's two main tires need. A run's summary gives its values per leg ([`PerTire`]).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct PerWheel {
    /// Left main wheel.
    pub left: f64,
    /// Right main wheel.
    pub right: f64,
}

impl PerWheel {
    /// The larger of the two.
    pub fn max(&self) -> f64 {
        self.left.max(self.right)
    }
}

/// Peak |yaw moment| per command axis, N·m.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct AxisMoments {
    /// Rudder: aerodynamic moment from δr.
    pub rudder_nm: f64,
    /// Steering: nose-tire side force × its arm (body axes).
    pub steering_nm: f64,
    /// Differential brakes, while that axis is active: (Fx,L·ht_L − Fx,R·ht_R).
    pub differential_brakes_nm: f64,
    /// The same brake moment while the differential-brake axis is off (passive).
    pub passive_brakes_nm: f64,
}

/// Peak non-dimensional yaw moment per axis, |M| / M_max (docs/model.md §8).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct AxisRatios {
    /// Rudder: peak of |M_R(t)| / M_R,max at the same dynamic pressure, i.e. the peak rudder
    /// deflection as a fraction of its travel.
    pub rudder: f64,
    /// Steering: peak |M_S| / (μ·Fz,nose,static·ln).
    pub steering: f64,
    /// Differential brakes (active): peak |M_DB| / (μ·Fz,main,static·half-track,max).
    pub differential_brakes: f64,
    /// Passive brake moment over the same authority.
    pub passive_brakes: f64,
}

/// The maximum yaw-moment authorities of the scenario (docs/model.md §8), N·m.
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct Authorities {
    /// M_S,max = μ·Fz,nose,static·ln.
    pub steering_nm: f64,
    /// M_DB,max = μ·Fz,main,static·half-track at full stroke.
    pub differential_brakes_nm: f64,
    /// M_R,max at the touchdown speed, ½ρV0²·S·b·|Cnδr|·δr,max.
    pub rudder_at_touchdown_nm: f64,
}

/// The summary of one roll-out.
///
/// JSON (`rollout run --json`): the per-wheel metrics (`locked_wheel_time_s`,
/// `peak_brake_pressure_pa`, `mean_braking_slip`) are objects with one key per braked leg
/// (`{left, right}` on the reference tricycle), `tires` one key per leg (`{nose, left,
/// right}`); `max_locked_wheel_time_s` is the largest locked-wheel time.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// max |ψ| over the run, deg.
    pub max_yaw_deg: f64,
    /// max |y_CG| over the run, m.
    pub max_lateral_m: f64,
    /// x_CG at the end of the run (distance from touchdown), m.
    pub path_m: f64,
    /// Simulated time at the end, s.
    pub time_s: f64,
    /// Why the run ended.
    pub stop_reason: StopReason,
    /// How the run ended (docs/model.md §9.1): `stopped`, `time-cap` or the first terminal
    /// outcome (`failed` only in a campaign row whose simulation returned an error).
    pub outcome: Outcome,
    /// When the outcome was decided, s.
    pub outcome_time_s: f64,
    /// The value that decided it and its threshold.
    pub outcome_detail: OutcomeDetail,
    /// Ground speed at the end, m/s.
    pub final_speed_m_s: f64,
    /// Lateral offset y at the end, m.
    pub final_lateral_m: f64,
    /// Time each braked wheel spent locked (λ > threshold, above the counting speed, after
    /// spin-up), s, per braked leg.
    pub locked_wheel_time_s: PerTire<f64>,
    /// The largest locked-wheel time, s.
    pub max_locked_wheel_time_s: f64,
    /// Whether |y| left the corridor.
    pub corridor_excursion: bool,
    /// When |y| first left the corridor, s.
    pub corridor_exit_time_s: Option<f64>,
    /// Corridor half-width used, m.
    pub corridor_half_width_m: f64,
    /// Peak |yaw moment| per axis, N·m.
    pub peak_yaw_moment: AxisMoments,
    /// Peak non-dimensional yaw moment per axis.
    pub peak_nondimensional_yaw_moment: AxisRatios,
    /// The authorities used for the non-dimensional moments.
    pub authority: Authorities,
    /// Peak |steering angle|, deg.
    pub max_steering_deg: f64,
    /// Peak brake pressure of each braked wheel (its channel's), Pa, per braked leg.
    pub peak_brake_pressure_pa: PerTire<f64>,
    /// Mean braked-wheel slip ratio while braking is antiskid-governed (from 1 s after
    /// brakes-on, above 10 m/s ground speed), per braked leg.
    pub mean_braking_slip: PerTire<f64>,
    /// Steering failure time, s (if any).
    pub failure_time_s: Option<f64>,
    /// Time the stand-by differential brakes came on, s (if they did).
    pub standby_activation_time_s: Option<f64>,
    /// Integrated work and dissipation, J.
    pub work: Work,
    /// Tread heat and wear per tire, per leg (peak temperatures, worn volume, flat spot,
    /// friction work, heat into the tire); `None` when the scenario's tread model is off.
    pub tires: Option<PerTire<TireWear>>,
}

/// Integrated work and dissipation, J (see the crate docs' energy audit).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct Work {
    /// Mechanical energy at touchdown (kinetic, potential, stored in the legs, wheel spin).
    pub initial_energy_j: f64,
    /// Mechanical energy at the end.
    pub final_energy_j: f64,
    /// Absorbed by the brakes.
    pub brakes_j: f64,
    /// Dissipated by tire slip.
    pub tire_slip_j: f64,
    /// Dissipated by rolling resistance.
    pub rolling_resistance_j: f64,
    /// Dissipated in the gear legs.
    pub gear_dissipation_j: f64,
    /// Work of the aerodynamic forces (negative in calm air).
    pub aero_j: f64,
    /// Work of the thrust.
    pub thrust_j: f64,
}

impl Work {
    pub(crate) fn new(initial: f64, final_: f64, l: &WorkLedger) -> Self {
        Self {
            initial_energy_j: initial,
            final_energy_j: final_,
            brakes_j: l.brakes_j,
            tire_slip_j: l.tire_slip_j,
            rolling_resistance_j: l.rolling_resistance_j,
            gear_dissipation_j: l.gear_dissipation_j,
            aero_j: l.aero_j,
            thrust_j: l.thrust_j,
        }
    }

    /// Energy balance residual, J: (E0 − E_end) − (dissipations − aero work − thrust work).
    /// Zero for an exact model and integration.
    pub fn residual_j(&self) -> f64 {
        (self.initial_energy_j - self.final_energy_j)
            - (self.brakes_j
                + self.tire_slip_j
                + self.rolling_resistance_j
                + self.gear_dissipation_j
                - self.aero_j
                - self.thrust_j)
    }
}

impl Summary {
    /// Whether the metrics are those of a roll-out that ended normally (`stopped` or
    /// `time-cap`); a terminal or failed run's metrics must be marked, never averaged with
    /// them (docs/campaigns.md).
    pub fn is_normal(&self) -> bool {
        self.outcome.is_normal()
    }

    /// The row of a run that could not be completed: outcome `failed`, the error as its
    /// detail, every metric NaN (so that it cannot enter an average unnoticed).
    pub fn failed(scenario: &str, error: &crate::error::SimError) -> Self {
        let nan = f64::NAN;
        // No layout is known of a run that failed before its summary: no per-wheel entries.
        let wheels = PerTire::default;
        Self {
            scenario: scenario.to_owned(),
            max_yaw_deg: nan,
            max_lateral_m: nan,
            path_m: nan,
            time_s: error.time_s().unwrap_or(nan),
            stop_reason: StopReason::TerminalOutcome,
            outcome: Outcome::Failed,
            outcome_time_s: error.time_s().unwrap_or(nan),
            outcome_detail: OutcomeDetail {
                quantity: error.to_string(),
                value: nan,
                threshold: nan,
                unit: "",
            },
            final_speed_m_s: nan,
            final_lateral_m: nan,
            locked_wheel_time_s: wheels(),
            max_locked_wheel_time_s: nan,
            corridor_excursion: false,
            corridor_exit_time_s: None,
            corridor_half_width_m: nan,
            peak_yaw_moment: AxisMoments {
                rudder_nm: nan,
                steering_nm: nan,
                differential_brakes_nm: nan,
                passive_brakes_nm: nan,
            },
            peak_nondimensional_yaw_moment: AxisRatios {
                rudder: nan,
                steering: nan,
                differential_brakes: nan,
                passive_brakes: nan,
            },
            authority: Authorities::default(),
            max_steering_deg: nan,
            peak_brake_pressure_pa: wheels(),
            mean_braking_slip: wheels(),
            failure_time_s: None,
            standby_activation_time_s: None,
            work: Work::default(),
            tires: None,
        }
    }
}
