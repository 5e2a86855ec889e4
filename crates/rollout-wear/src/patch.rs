//! Tire footprint (contact patch) from load and deflection, docs/model.md §10.

use crate::params::TreadParams;
use crate::sample::ContactSample;

/// Footprint-area factor of the Raymer/Currey form A = 2.3·sqrt(w·d)·δ \[-\] \[S\].
pub const AREA_FACTOR: f64 = 2.3;
/// Footprint-length factor of l = 1.7·sqrt(d·δ − δ²) \[-\] \[S\].
pub const LENGTH_FACTOR: f64 = 1.7;

/// How the footprint was obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PatchSource {
    /// From the deflection, A = 2.3·sqrt(w·d)·δ.
    Deflection,
    /// Deflection unknown (0): from A = Fz/p, with the equivalent deflection for the length.
    LoadOverPressure,
}

/// The footprint of one contact sample.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ContactPatch {
    /// Footprint area A \[m²\].
    pub area_m2: f64,
    /// Footprint length l along the wheel heading \[m\].
    pub length_m: f64,
    /// The check value Fz/p \[m²\] (mean ground pressure equal to the inflation pressure).
    pub load_over_pressure_m2: f64,
    /// Deflection used for the length (the sample's, or the one equivalent to Fz/p) \[m\].
    pub deflection_m: f64,
    /// Which formula gave `area_m2`.
    pub source: PatchSource,
}

impl ContactPatch {
    /// Footprint of a sample (docs/model.md §10): A = 2.3·sqrt(w·d)·δ and l = 1.7·sqrt(d·δ − δ²),
    /// with δ clamped to [0, d/2] (where the length formula peaks); if the sample's deflection
    /// is 0 (unknown), A = Fz/p and δ = A/(2.3·sqrt(w·d)).
    ///
    /// ```
    /// use rollout_wear::{ContactPatch, ContactSample, TreadParams};
    /// let p = TreadParams::reference_main();
    /// let mut c = ContactSample::airborne(288.15);
    /// c.load_n = 18_909.0;
    /// c.deflection_m = 0.0236; // 18,909 N on the 0.8 MN/m tire spring (docs/model.md §7.1)
    /// let patch = ContactPatch::from_sample(&p, &c);
    /// // 2.3·sqrt(0.146·0.559)·0.0236 = 0.0155 m², Fz/p = 0.0203 m²
    /// assert!((patch.area_m2 - 0.01551).abs() < 1e-4);
    /// assert!((patch.load_over_pressure_m2 - 0.02033).abs() < 1e-4);
    /// ```
    #[inline]
    pub fn from_sample(p: &TreadParams, c: &ContactSample) -> Self {
        let root_wd = (p.section_width_m * p.outside_diameter_m).sqrt();
        Self::from_sample_with(p, AREA_FACTOR * root_wd, c)
    }

    /// [`Self::from_sample`] with 2.3·sqrt(w·d) of `p` given (computed once per parameter
    /// set by [`crate::TreadKernel`]).
    #[inline]
    pub(crate) fn from_sample_with(
        p: &TreadParams,
        area_factor_root_wd: f64,
        c: &ContactSample,
    ) -> Self {
        let d = p.outside_diameter_m;
        let load = c.load_n.max(0.0);
        let load_over_pressure_m2 = load / p.inflation_pressure_pa;
        let (area_m2, deflection_m, source) = if c.deflection_m > 0.0 {
            let delta = c.deflection_m.min(d / 2.0);
            (area_factor_root_wd * delta, delta, PatchSource::Deflection)
        } else {
            let delta = (load_over_pressure_m2 / area_factor_root_wd).min(d / 2.0);
            (load_over_pressure_m2, delta, PatchSource::LoadOverPressure)
        };
        let length_m = LENGTH_FACTOR
            * (d * deflection_m - deflection_m * deflection_m)
                .max(0.0)
                .sqrt();
        Self {
            area_m2,
            length_m,
            load_over_pressure_m2,
            deflection_m,
            source,
        }
    }
}
