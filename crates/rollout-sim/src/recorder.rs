//! The decimated time history: one [`Sample`] per recording period, streamed to an
//! [`Observer`] as the run goes (memory does not grow with the number of steps unless the
//! observer keeps the samples, as [`HistoryRecorder`] does at 100 Hz by default).

use crate::events::Event;
use serde::Serialize;

macro_rules! sample {
    ($($(#[doc = $doc:literal])+ $name:ident),+ $(,)?) => {
        /// One recorded instant of a roll-out (SI units; angles in degrees where the field
        /// name says `_deg`). [`Sample::COLUMNS`] and [`Sample::values`] give the CSV row.
        #[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
        pub struct Sample {
            $($(#[doc = $doc])+ pub $name: f64,)+
        }

        impl Sample {
            /// Column names, in [`values`](Self::values) order (the field names).
            pub const COLUMNS: &'static [&'static str] = &[$(stringify!($name)),+];

            /// The values in [`COLUMNS`](Self::COLUMNS) order.
            pub fn values(&self) -> Vec<f64> {
                vec![$(self.$name),+]
            }
        }
    };
}

sample! {
    /// Simulated time, s.
    time_s,
    /// CG position along the runway x, m.
    x_m,
    /// CG lateral offset y (right positive), m.
    y_m,
    /// CG height above the runway, m.
    cg_height_m,
    /// Ground speed, m/s.
    ground_speed_m_s,
    /// Longitudinal speed (body x), m/s.
    longitudinal_speed_m_s,
    /// Airspeed |V_a|, m/s.
    airspeed_m_s,
    /// Sideslip angle β, deg.
    sideslip_deg,
    /// Lateral gust velocity toward +y, m/s.
    gust_m_s,
    /// Heading (yaw angle) ψ, deg (positive nose right).
    yaw_deg,
    /// Pitch angle θ, deg.
    pitch_deg,
    /// Roll angle φ, deg.
    roll_deg,
    /// Yaw rate r, deg/s.
    yaw_rate_deg_s,
    /// Rudder deflection δr, deg.
    rudder_deg,
    /// Nose-wheel steering angle δn, deg.
    steering_deg,
    /// Steering command, deg.
    steering_command_deg,
    /// Differential slip command Δλ.
    differential_slip,
    /// Yaw-moment demand of the heading loop, N·m.
    yaw_moment_demand_nm,
    /// Left main wheel slip ratio λ.
    slip_left,
    /// Right main wheel slip ratio λ.
    slip_right,
    /// Left antiskid slip target.
    slip_target_left,
    /// Right antiskid slip target.
    slip_target_right,
    /// Nose tire slip angle α, deg.
    slip_angle_nose_deg,
    /// Left main tire slip angle α, deg.
    slip_angle_left_deg,
    /// Right main tire slip angle α, deg.
    slip_angle_right_deg,
    /// Left brake pressure, Pa.
    pressure_left_pa,
    /// Right brake pressure, Pa.
    pressure_right_pa,
    /// Left antiskid pressure command, Pa.
    pressure_command_left_pa,
    /// Right antiskid pressure command, Pa.
    pressure_command_right_pa,
    /// Left main wheel spin ω, rad/s.
    wheel_speed_left_rad_s,
    /// Right main wheel spin ω, rad/s.
    wheel_speed_right_rad_s,
    /// Nose tire normal load, N.
    load_nose_n,
    /// Left main tire normal load, N.
    load_left_n,
    /// Right main tire normal load, N.
    load_right_n,
    /// Nose tire longitudinal force (rolling resistance), wheel frame, N.
    fx_nose_n,
    /// Left main tire longitudinal force, N (braking < 0).
    fx_left_n,
    /// Right main tire longitudinal force, N.
    fx_right_n,
    /// Nose tire lateral force, wheel frame, N.
    fy_nose_n,
    /// Left main tire lateral force, N.
    fy_left_n,
    /// Right main tire lateral force, N.
    fy_right_n,
    /// Left brake torque applied, N·m.
    brake_torque_left_nm,
    /// Right brake torque applied, N·m.
    brake_torque_right_nm,
    /// Nose strut stroke, m.
    stroke_nose_m,
    /// Left main strut stroke, m.
    stroke_left_m,
    /// Right main strut stroke, m.
    stroke_right_m,
    /// Left main half-track, m.
    half_track_left_m,
    /// Right main half-track, m.
    half_track_right_m,
    /// Nose contact point's lateral position on the runway (runway y), m.
    contact_y_nose_m,
    /// Left main contact point's lateral position on the runway (runway y), m.
    contact_y_left_m,
    /// Right main contact point's lateral position on the runway (runway y), m.
    contact_y_right_m,
    /// Thrust, N.
    thrust_n,
    /// Rudder yaw moment (aerodynamic moment from δr), N·m.
    yaw_moment_rudder_nm,
    /// Steering yaw moment (nose tire side force × arm), N·m.
    yaw_moment_steering_nm,
    /// Differential-brake yaw moment while that axis is active, N·m (0 otherwise).
    yaw_moment_differential_brakes_nm,
    /// Passive brake yaw moment while the differential-brake axis is off, N·m (0 otherwise).
    yaw_moment_passive_brakes_nm,
    /// Total aerodynamic yawing moment, N·m.
    yaw_moment_aero_nm,
    /// 1 while the differential-brake axis is active, else 0.
    differential_brakes_active,
    /// Nose tread surface (heated-layer) temperature, °C.
    tread_temp_nose_c,
    /// Left main tread surface temperature, °C.
    tread_temp_left_c,
    /// Right main tread surface temperature, °C.
    tread_temp_right_c,
    /// Nose tread bulk temperature, °C.
    tread_bulk_temp_nose_c,
    /// Left main tread bulk temperature, °C.
    tread_bulk_temp_left_c,
    /// Right main tread bulk temperature, °C.
    tread_bulk_temp_right_c,
    /// Heat flux into the nose tread's heated area, W/m².
    heat_flux_nose_w_m2,
    /// Heat flux into the left main tread's heated area, W/m².
    heat_flux_left_w_m2,
    /// Heat flux into the right main tread's heated area, W/m².
    heat_flux_right_w_m2,
    /// Nose tire worn volume, cm³.
    worn_volume_nose_cm3,
    /// Left main tire worn volume, cm³.
    worn_volume_left_cm3,
    /// Right main tire worn volume, cm³.
    worn_volume_right_cm3,
    /// Nose tire wear rate, cm³/s.
    wear_rate_nose_cm3_s,
    /// Left main tire wear rate, cm³/s.
    wear_rate_left_cm3_s,
    /// Right main tire wear rate, cm³/s.
    wear_rate_right_cm3_s,
}

impl Sample {
    /// How many of the last [`COLUMNS`](Self::COLUMNS) belong to the tread heat and wear
    /// model (surface and bulk temperatures, heat flux, worn volume, wear rate per tire):
    /// with the model off they carry nothing, and [`columns`](Self::columns) leaves them out.
    pub const TREAD_COLUMN_COUNT: usize = 15;

    /// The column names of a history recorded with the tread model on (`tread`) or off.
    ///
    /// ```
    /// use rollout_sim::Sample;
    /// assert_eq!(Sample::columns(true), Sample::COLUMNS);
    /// assert!(!Sample::columns(false).iter().any(|c| c.starts_with("tread_")));
    /// ```
    pub fn columns(tread: bool) -> &'static [&'static str] {
        let dropped = if tread { 0 } else { Self::TREAD_COLUMN_COUNT };
        &Self::COLUMNS[..Self::COLUMNS.len() - dropped]
    }

    /// The values in [`columns(tread)`](Self::columns) order.
    pub fn values_for(&self, tread: bool) -> Vec<f64> {
        let mut v = self.values();
        v.truncate(Self::columns(tread).len());
        v
    }
}

/// Receives the run as it happens: decimated samples and events.
pub trait Observer {
    /// A new sample at the recording rate.
    fn sample(&mut self, sample: &Sample);
    /// An event, when it happens.
    fn event(&mut self, event: &Event);
}

/// An observer that keeps every sample and event.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct HistoryRecorder {
    /// The samples, in time order.
    pub samples: Vec<Sample>,
    /// The events, in time order.
    pub events: Vec<Event>,
}

impl Observer for HistoryRecorder {
    fn sample(&mut self, sample: &Sample) {
        self.samples.push(*sample);
    }
    fn event(&mut self, event: &Event) {
        self.events.push(*event);
    }
}

/// An observer that discards everything (metrics only).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoObserver;

impl Observer for NoObserver {
    fn sample(&mut self, _: &Sample) {}
    fn event(&mut self, _: &Event) {}
}

#[cfg(test)]
mod tests {
    use super::Sample;

    /// The columns left out without the tread model are exactly the tread model's.
    #[test]
    fn tread_columns_are_the_trailing_ones() {
        let tread = |c: &str| {
            ["tread_", "heat_flux_", "worn_volume_", "wear_rate_"]
                .iter()
                .any(|p| c.starts_with(p))
        };
        let n = Sample::COLUMNS.len() - Sample::TREAD_COLUMN_COUNT;
        assert!(Sample::COLUMNS[..n].iter().all(|c| !tread(c)));
        assert!(Sample::COLUMNS[n..].iter().all(|c| tread(c)));
        let v = Sample::default().values_for(false);
        assert_eq!(v.len(), Sample::columns(false).len());
    }
}
