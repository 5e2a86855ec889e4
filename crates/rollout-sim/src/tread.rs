//! Coupling of the tread heat and wear model (`rollout-wear`) into the simulator: the scenario
//! settings, the per-tire tread states integrated inside the RK4 with the rest of
//! [`AircraftState`](crate::AircraftState), the contact samples built in the derivative, and
//! the running peaks that end up in the summary.
//!
//! Per derivative evaluation, each gear leg's tire gets a [`ContactSample`] from its
//! contact: normal load Fz and tire deflection from the gear leg, Vx the wheel-centre speed
//! along the wheel heading, the *actual* slip velocities Vsx = Vx − ω·Re (= λ·Vx above the
//! slip-speed floor) and Vsy = the wheel-centre velocity across the wheel heading
//! (= Vx·tan α), the tire model's Fx (without rolling resistance) and Fy, λ, and the ambient
//! temperature of the scenario. [`rollout_wear::evaluate`] gives the tread derivative and the
//! recorded rates (heat flux, wear rate). With the actual slip velocities the friction work
//! ∫(|Fx·Vsx| + |Fy·Vsy|)dt of the tires is the tire-slip dissipation of the work ledger
//! whenever the force opposes the slip.
//!
//! An unbraked wheel's spin (the nose wheel's) is not a simulator state (it is taken as rolling
//! freely, λ = 0), so its longitudinal slip and its touchdown spin-up are not modelled: its
//! tread heats and wears from lateral slip only (docs/wear.md, "Coupling").

use crate::error::ScenarioError;
use crate::layout::{GearLayout, TreadSlot};
use crate::model::ContactOutput;
use crate::state::{PerLeg, MAX_LEGS};
use rollout_wear::{ContactSample, PeakTracker, TreadKernel, TreadParams, TreadState};
use serde::{Deserialize, Serialize};

/// Kelvin at 0 °C.
pub const KELVIN_AT_0_C: f64 = 273.15;
/// Default ambient (air, runway and initial tread) temperature, °C \[S\] (ISA sea level).
pub const AMBIENT_ISA_C: f64 = 15.0;
/// Cubic centimetres per cubic metre.
pub const CM3_PER_M3: f64 = 1.0e6;

/// Tread heat and wear settings of a scenario.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TreadSettings {
    /// Integrate the tread heat and wear of the three tires. Default `true`. Off, the tread
    /// states stay at their initial values, the summary has no tire metrics and the run is
    /// about 15 % faster (for campaigns that need only the directional metrics).
    pub enabled: bool,
    /// Ambient temperature (air, runway surface and the initial tread temperature), °C.
    /// Default 15 \[S\] (ISA sea level). Allowed −50–50.
    pub ambient_c: f64,
    /// Tread of each main tire. Default `TreadParams::reference_main()` (22x5.75-12) \[S\]\[E\].
    pub main: TreadParams,
    /// Tread of the nose tire. Default `TreadParams::reference_nose()` (16x4.4) \[S\]\[E\].
    pub nose: TreadParams,
}

impl Default for TreadSettings {
    fn default() -> Self {
        Self {
            enabled: true,
            ambient_c: AMBIENT_ISA_C,
            main: TreadParams::reference_main(),
            nose: TreadParams::reference_nose(),
        }
    }
}

impl TreadSettings {
    /// Ambient temperature, K.
    pub fn ambient_k(&self) -> f64 {
        self.ambient_c + KELVIN_AT_0_C
    }

    /// Checks the ambient range and both tread parameter sets; `path` is the field path.
    pub fn validate(&self, path: &str) -> Result<(), ScenarioError> {
        crate::limits::AMBIENT_C.check(path, self.ambient_c)?;
        self.main
            .validate()
            .map_err(|e| ScenarioError::component(&format!("{path}.main"), e))?;
        self.nose
            .validate()
            .map_err(|e| ScenarioError::component(&format!("{path}.nose"), e))
    }
}

/// The rates of one tread at one evaluation, for the recorder.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct TreadRates {
    /// Frictional power at the contact |Fx·Vsx| + |Fy·Vsy|, W.
    pub friction_power_w: f64,
    /// Heat flow into the tire η·Q̇, W.
    pub heat_into_tire_w: f64,
    /// Mean heat flux into the heated area, W/m².
    pub heat_flux_w_m2: f64,
    /// Volumetric wear rate, m³/s.
    pub wear_rate_m3_s: f64,
}

/// The tread model of a run: the model of each gear's parameters (their parameter-only
/// quantities computed once per run) and the ambient temperature.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TreadCoupling<'a> {
    pub(crate) main: TreadKernel<'a>,
    pub(crate) nose: TreadKernel<'a>,
    pub(crate) ambient_k: f64,
}

impl TreadCoupling<'_> {
    /// Derivative and rates of one tread from its contact and longitudinal slip velocity,
    /// written into `derivative` and `rates` (in place: the evaluation builds no temporary
    /// per tire).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    pub(crate) fn tire(
        &self,
        model: &TreadKernel<'_>,
        state: &TreadState,
        c: &ContactOutput,
        slip_velocity_x_m_s: f64,
        force_x_n: f64,
        derivative: &mut TreadState,
        rates: &mut TreadRates,
    ) {
        let sample = ContactSample {
            load_n: c.load_n,
            deflection_m: c.deflection_m,
            rolling_speed_m_s: c.rolling_speed_m_s,
            slip_velocity_x_m_s,
            slip_velocity_y_m_s: c.lateral_speed_m_s,
            force_x_n,
            force_y_n: c.fy_n,
            slip_ratio: c.slip_ratio,
            ambient_k: self.ambient_k,
        };
        let e = model.evaluate(state, &sample);
        *derivative = e.derivative;
        *rates = TreadRates {
            friction_power_w: e.friction_power_w,
            heat_into_tire_w: e.heat_into_tire_w,
            heat_flux_w_m2: e.heat_flux_w_m2,
            wear_rate_m3_s: e.wear_rate_m3_s,
        };
    }
}

/// A value per tire (per gear leg, or per braked leg), named after its leg
/// (`aircraft.gear[i].name`), in the layout's order. JSON: an object with one key per leg
/// (`{"nose": …, "left": …, "right": …}` on the reference tricycle).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct PerTire<T> {
    entries: Vec<(String, T)>,
}

impl<T> PerTire<T> {
    /// The entries `(leg name, value)`, in order.
    pub fn from_entries(entries: Vec<(String, T)>) -> Self {
        Self { entries }
    }

    /// The value of leg `name`, if there is one.
    pub fn get(&self, name: &str) -> Option<&T> {
        self.entries.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// The legs' names and values, in order.
    pub fn named(&self) -> impl Iterator<Item = (&str, &T)> {
        self.entries.iter().map(|(n, v)| (n.as_str(), v))
    }

    /// The values, in order.
    pub fn values(&self) -> impl Iterator<Item = &T> {
        self.entries.iter().map(|(_, v)| v)
    }

    /// How many legs there are.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

impl PerTire<f64> {
    /// The largest value (NaN when there is none).
    pub fn max(&self) -> f64 {
        self.values().copied().reduce(f64::max).unwrap_or(f64::NAN)
    }
}

/// `tires["left"]`: the value of a leg the caller knows is there (panics otherwise; use
/// [`PerTire::get`] for a leg that may be absent).
impl<T> core::ops::Index<&str> for PerTire<T> {
    type Output = T;
    fn index(&self, name: &str) -> &T {
        match self.get(name) {
            Some(v) => v,
            None => panic!("no tire named {name:?}"),
        }
    }
}

impl<T: Serialize> Serialize for PerTire<T> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut m = s.serialize_map(Some(self.entries.len()))?;
        for (name, v) in &self.entries {
            m.serialize_entry(name, v)?;
        }
        m.end()
    }
}

/// Heat and wear of one tire over one roll-out (summary metrics).
#[derive(Clone, Copy, Debug, PartialEq, Default, Serialize)]
pub struct TireWear {
    /// Peak tread-surface (heated layer) temperature, °C.
    pub peak_surface_temp_c: f64,
    /// When the surface peak occurred, s.
    pub peak_surface_time_s: f64,
    /// Peak bulk tread temperature, °C.
    pub peak_bulk_temp_c: f64,
    /// Worn volume, m³. JSON: `worn_volume_cm3`, in cm³ (volumes in the output files are in
    /// cm³, as in the CSV files: docs/user-guide.md, "Data files").
    #[serde(rename = "worn_volume_cm3", serialize_with = "cm3_of_m3")]
    pub worn_volume_m3: f64,
    /// Flat-spot depth from locked-wheel skids, m.
    pub flat_spot_depth_m: f64,
    /// Frictional work at the contact, J.
    pub friction_work_j: f64,
    /// Heat that entered the tread, J.
    pub heat_into_tire_j: f64,
    /// Distance slid at the contact, m.
    pub sliding_distance_m: f64,
    /// Worn volume as a fraction of the tire's critical volume (tread down to the groove
    /// bottoms), \[-\].
    pub worn_fraction_of_critical: f64,
}

/// Serialises a volume held in m³ as cm³.
fn cm3_of_m3<S: serde::Serializer>(m3: &f64, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(m3 * CM3_PER_M3)
}

/// Running peaks of the treads, per leg (updated after every step).
#[derive(Clone, Copy, Debug)]
pub(crate) struct TreadTracker {
    peaks: [PeakTracker; MAX_LEGS],
    peak_time_s: [f64; MAX_LEGS],
}

impl TreadTracker {
    pub(crate) fn new(t: &PerLeg<TreadState>) -> Self {
        Self {
            peaks: core::array::from_fn(|i| PeakTracker::new(&t[i])),
            peak_time_s: [0.0; MAX_LEGS],
        }
    }

    #[inline]
    pub(crate) fn update(&mut self, time_s: f64, t: &PerLeg<TreadState>) {
        for (i, s) in t.0.iter().enumerate() {
            if s.surface_temp_k > self.peaks[i].surface_k {
                self.peak_time_s[i] = time_s;
            }
            self.peaks[i].update(s);
        }
    }

    /// Each leg's heat and wear over the run (from its final tread state `t` and the
    /// running peaks), named after the legs of `layout`.
    pub(crate) fn summary(
        &self,
        t: &PerLeg<TreadState>,
        settings: &TreadSettings,
        layout: &GearLayout,
    ) -> PerTire<TireWear> {
        let one = |i: usize, p: &TreadParams| {
            let s = &t[i];
            TireWear {
                peak_surface_temp_c: self.peaks[i].surface_k - KELVIN_AT_0_C,
                peak_surface_time_s: self.peak_time_s[i],
                peak_bulk_temp_c: self.peaks[i].bulk_k - KELVIN_AT_0_C,
                worn_volume_m3: s.worn_volume_m3,
                flat_spot_depth_m: s.flat_spot_depth_m,
                friction_work_j: s.friction_work_j,
                heat_into_tire_j: s.heat_into_tire_j,
                sliding_distance_m: s.sliding_distance_m,
                worn_fraction_of_critical: s.worn_volume_m3 / p.critical_volume_m3(),
            }
        };
        PerTire::from_entries(
            layout
                .legs()
                .iter()
                .enumerate()
                .map(|(i, leg)| {
                    let params = match leg.tread {
                        TreadSlot::Main => &settings.main,
                        TreadSlot::Nose => &settings.nose,
                    };
                    (leg.name.clone(), one(i, params))
                })
                .collect(),
        )
    }
}
