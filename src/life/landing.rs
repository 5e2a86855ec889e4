//! One simulated landing: the physical worn volume of each main tire and the on-board PHM
//! estimate from the same landing's flight data.

use super::recorder::{FlightDataRecorder, LEFT, RIGHT};
use super::LifeError;
use crate::phm::{LandingCondition, PhmModel, TireEstimate};
use crate::sim::{simulate_observed, Event, Observer, PerWheel, RunOutput, Sample, Scenario};
use crate::wear::TreadParams;
use serde::Serialize;

/// What one simulated landing gives the jet life.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct LandingOutcome {
    /// Condition class of the landing.
    pub condition: LandingCondition,
    /// Scenario name.
    pub scenario: String,
    /// Touchdown speed of the run, m/s.
    pub touchdown_speed_m_s: f64,
    /// Peak (bump) or plateau (constant) gust velocity of the run, m/s (0 in calm air).
    pub gust_amplitude_m_s: f64,
    /// Physical worn volume per main tire (the simulator's tread model), m³.
    pub physical_worn_m3: PerWheel,
    /// On-board PHM estimate of the left main tire.
    pub phm_left: TireEstimate,
    /// On-board PHM estimate of the right main tire.
    pub phm_right: TireEstimate,
    /// Roll-out time to taxi speed, s.
    pub time_s: f64,
    /// Roll-out path, m.
    pub path_m: f64,
}

impl LandingOutcome {
    /// PHM worn volume per main tire, m³.
    pub fn phm_worn_m3(&self) -> PerWheel {
        PerWheel {
            left: self.phm_left.worn_volume_m3,
            right: self.phm_right.worn_volume_m3,
        }
    }
}

/// Physical worn volume of each main tire of a finished run, m³ — the one place that knows
/// where the simulator reports it.
///
/// **Placeholder** until the tread model is coupled into the simulator (issue 8): Archard's law
/// dV = (k_w/H₂₃)·Fz·|v_s|·dt integrated (trapezoidal rule) over the recorded history, with the
/// full slip velocity v_s = V_x·(λ, tan α) (longitudinal and lateral) and the room-temperature
/// hardness of `rollout-wear`'s main tire. It needs `run.history` at the flight-data rate.
pub fn physical_worn_volume_m3(run: &RunOutput) -> Result<PerWheel, LifeError> {
    let tread = TreadParams::reference_main();
    let k = tread.wear_coefficient / tread.hardness_pa(AMBIENT_K);
    let rate = |s: &Sample| {
        let vx = s.longitudinal_speed_m_s.abs();
        let slip = |lambda: f64, alpha_deg: f64| {
            let (sx, sy) = (lambda * vx, vx * alpha_deg.to_radians().tan());
            (sx * sx + sy * sy).sqrt()
        };
        (
            k * s.load_left_n * slip(s.slip_left, s.slip_angle_left_deg),
            k * s.load_right_n * slip(s.slip_right, s.slip_angle_right_deg),
        )
    };
    let mut worn = PerWheel::default();
    for w in run.history.windows(2) {
        let dt = w[1].time_s - w[0].time_s;
        let (a, b) = (rate(&w[0]), rate(&w[1]));
        worn.left += 0.5 * (a.0 + b.0) * dt;
        worn.right += 0.5 * (a.1 + b.1) * dt;
    }
    Ok(worn)
}

/// Ambient temperature of the placeholder's hardness, K \[E\] (23 °C, the Shore reference).
const AMBIENT_K: f64 = 296.15;

/// Feeds the flight-data recorder and keeps the history the physical-wear adapter reads.
struct LandingObserver {
    fdr: FlightDataRecorder,
    history: Vec<Sample>,
}

impl Observer for LandingObserver {
    fn sample(&mut self, s: &Sample) {
        self.fdr.sample(s);
        self.history.push(*s);
    }
    fn event(&mut self, e: &Event) {
        self.fdr.event(e);
    }
}

/// Simulates one landing of `condition` and evaluates both wear models on it.
///
/// The scenario must record at ≥ 1 kHz (the scenarios of
/// [`condition_scenario`](super::condition_scenario) do).
pub fn simulate_landing(
    condition: LandingCondition,
    scenario: &Scenario,
    phm: &PhmModel,
) -> Result<LandingOutcome, LifeError> {
    let sim_err = |source| LifeError::Simulation {
        scenario: scenario.name.clone(),
        source,
    };
    LifeError::check_range(
        "recorder.rate_hz",
        scenario.recorder.rate_hz,
        super::FLIGHT_DATA_RATE_HZ,
        f64::MAX,
    )?;
    let main = scenario.tires.main.main_gear_preset();
    let nose = scenario.tires.nose.nose_gear_preset();
    let runway = match scenario.runway.surface().condition {
        crate::tire::SurfaceCondition::Dry => crate::phm::RunwayCondition::Dry,
        crate::tire::SurfaceCondition::Wet => crate::phm::RunwayCondition::Wet,
    };
    let mut obs = LandingObserver {
        fdr: FlightDataRecorder::new(runway, 1.0 / scenario.recorder.rate_hz),
        history: Vec::new(),
    };
    let (summary, final_state) =
        simulate_observed(scenario, &*main, &*nose, &mut obs).map_err(sim_err)?;
    let LandingObserver { mut fdr, history } = obs;
    let events = fdr.take_events();
    let record = fdr.into_record(scenario.brakes.main_wheel.rolling_radius_m);
    let estimate = phm.estimate(&record)?;
    let tire = |name: &'static str| {
        estimate
            .tire(name)
            .cloned()
            .ok_or(LifeError::MissingTire { tire: name })
    };
    let (phm_left, phm_right) = (tire(LEFT)?, tire(RIGHT)?);
    let run = RunOutput {
        summary,
        events,
        history,
        final_state,
    };
    let physical_worn_m3 = physical_worn_volume_m3(&run)?;
    let gust_amplitude_m_s = match &scenario.gust {
        crate::sim::Gust::None => 0.0,
        crate::sim::Gust::Bump(p) | crate::sim::Gust::Constant(p) => p.amplitude_m_s,
    };
    Ok(LandingOutcome {
        condition,
        scenario: scenario.name.clone(),
        touchdown_speed_m_s: scenario.initial.speed_m_s,
        gust_amplitude_m_s,
        physical_worn_m3,
        phm_left,
        phm_right,
        time_s: run.summary.time_s,
        path_m: run.summary.path_m,
    })
}
