//! The flight-data recorder: an [`Observer`] of the simulator that keeps only what an aircraft
//! records, and turns it into a PHM [`LandingRecord`].

use crate::phm::{LandingRecord, RunwayCondition, TireChannel};
use crate::sim::{Event, Observer, Sample};

/// Tire names used in the records and the reports.
pub(crate) const LEFT: &str = "left";
/// Right main tire name.
pub(crate) const RIGHT: &str = "right";

/// Collects, at the simulator's recording rate, the signals an aircraft has: ground speed
/// (inertial/GNSS), each main wheel's speed (antiskid tachometers), brake pressures (antiskid
/// pressure transducers) and a normal-load estimate per main tire; plus the events of the run.
///
/// The normal-load estimate is the simulator's tire normal load: an ideal estimator (on an
/// aircraft, strut pressure or weight-and-balance with a lift model). Nothing else of the
/// simulated state reaches the PHM model.
#[derive(Clone, Debug, PartialEq)]
pub struct FlightDataRecorder {
    runway: RunwayCondition,
    sample_interval_s: f64,
    ground_speed_m_s: Vec<f64>,
    wheel_speed_rad_s: [Vec<f64>; 2],
    brake_pressure_pa: [Vec<f64>; 2],
    normal_load_n: [Vec<f64>; 2],
    events: Vec<Event>,
}

impl FlightDataRecorder {
    /// An empty recorder for a run on `runway` sampled every `sample_interval_s` (the
    /// scenario's `1 / recorder.rate_hz`).
    ///
    /// ```
    /// use rollout::life::FlightDataRecorder;
    /// use rollout::phm::RunwayCondition;
    /// let r = FlightDataRecorder::new(RunwayCondition::Dry, 1e-3);
    /// assert!(r.into_record(0.25).validate().is_err()); // no sample yet
    /// ```
    pub fn new(runway: RunwayCondition, sample_interval_s: f64) -> Self {
        Self {
            runway,
            sample_interval_s,
            ground_speed_m_s: Vec::new(),
            wheel_speed_rad_s: [Vec::new(), Vec::new()],
            brake_pressure_pa: [Vec::new(), Vec::new()],
            normal_load_n: [Vec::new(), Vec::new()],
            events: Vec::new(),
        }
    }

    /// The events seen so far.
    pub fn events(&self) -> &[Event] {
        &self.events
    }

    /// Takes the events out (the record does not carry them).
    pub fn take_events(&mut self) -> Vec<Event> {
        std::mem::take(&mut self.events)
    }

    /// The landing record: runway, interval, ground speed and the `left` and `right` main-tire
    /// channels with the main wheels' rolling radius.
    pub fn into_record(self, rolling_radius_m: f64) -> LandingRecord {
        let [wl, wr] = self.wheel_speed_rad_s;
        let [pl, pr] = self.brake_pressure_pa;
        let [ll, lr] = self.normal_load_n;
        let channel = |name: &str, w, p, l| TireChannel {
            name: name.to_owned(),
            rolling_radius_m,
            wheel_speed_rad_s: w,
            brake_pressure_pa: p,
            normal_load_n: l,
        };
        LandingRecord {
            runway: self.runway,
            sample_interval_s: self.sample_interval_s,
            ground_speed_m_s: self.ground_speed_m_s,
            tires: vec![channel(LEFT, wl, pl, ll), channel(RIGHT, wr, pr, lr)],
        }
    }
}

impl Observer for FlightDataRecorder {
    fn sample(&mut self, s: &Sample) {
        self.ground_speed_m_s.push(s.ground_speed_m_s);
        self.wheel_speed_rad_s[0].push(s.wheel_speed_left_rad_s);
        self.wheel_speed_rad_s[1].push(s.wheel_speed_right_rad_s);
        self.brake_pressure_pa[0].push(s.pressure_left_pa);
        self.brake_pressure_pa[1].push(s.pressure_right_pa);
        self.normal_load_n[0].push(s.load_left_n);
        self.normal_load_n[1].push(s.load_right_n);
    }

    fn event(&mut self, event: &Event) {
        self.events.push(*event);
    }
}
