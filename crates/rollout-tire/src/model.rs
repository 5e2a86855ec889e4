//! The swappable [`TireModel`] trait, its blanket impls and the selector of built-in models.

use crate::{ContactInput, Dugoff, MagicFormula, NoseCornering, Surface, TireForces};
use serde::{Deserialize, Serialize};

/// A tire-force model: contact state → wheel-frame forces.
///
/// Implementations must be pure (no hidden state), return finite, bounded forces for every
/// finite input (clamping it if needed) and never panic. [`crate::conformance::check`] tests
/// those promises on any implementation.
///
/// ```
/// use rollout_tire::{ContactInput, MagicFormula, Surface, TireModel};
/// let model: Box<dyn TireModel> = Box::new(MagicFormula::thesis_main_gear());
/// let input = ContactInput { load_n: 10_000.0, slip_ratio: 0.1, slip_angle_rad: 0.0,
///                            speed_m_s: 30.0, surface: Surface::dry() };
/// let f = model.forces(&input);
/// assert!(f.fx_n < 0.0); // braking slip gives a braking force
/// ```
pub trait TireModel: Send + Sync {
    /// Wheel-frame forces for one contact state.
    fn forces(&self, input: &ContactInput) -> TireForces;

    /// The friction coefficient μ_peak that bounds the tangential force on `surface`:
    /// √(Fx² + Fy²) ≤ μ_peak·Fz for every input.
    fn peak_friction(&self, surface: Surface) -> f64;

    /// A short human-readable name of the model.
    fn name(&self) -> &str;
}

impl<T: TireModel + ?Sized> TireModel for &T {
    fn forces(&self, input: &ContactInput) -> TireForces {
        (**self).forces(input)
    }
    fn peak_friction(&self, surface: Surface) -> f64 {
        (**self).peak_friction(surface)
    }
    fn name(&self) -> &str {
        (**self).name()
    }
}

impl<T: TireModel + ?Sized> TireModel for Box<T> {
    fn forces(&self, input: &ContactInput) -> TireForces {
        (**self).forces(input)
    }
    fn peak_friction(&self, surface: Surface) -> f64 {
        (**self).peak_friction(surface)
    }
    fn name(&self) -> &str {
        (**self).name()
    }
}

/// The built-in models, for configuration files and command lines.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TireModelKind {
    /// [`MagicFormula`] (default on the main gear).
    MagicFormula,
    /// [`NoseCornering`] (default on the nose gear).
    NoseCornering,
    /// [`Dugoff`] (alternative on every wheel).
    Dugoff,
}

impl TireModelKind {
    /// Every kind, in declaration order.
    pub const ALL: [Self; 3] = [Self::MagicFormula, Self::NoseCornering, Self::Dugoff];

    /// The kebab-case name, as in serde (`magic-formula`, `nose-cornering`, `dugoff`).
    pub fn as_str(self) -> &'static str {
        match self {
            Self::MagicFormula => "magic-formula",
            Self::NoseCornering => "nose-cornering",
            Self::Dugoff => "dugoff",
        }
    }

    /// The thesis preset of this kind for a main-gear wheel.
    ///
    /// `NoseCornering` has no preset of its own for the main gear: its nose-gear preset is
    /// returned (an unbraked cornering law on a braked wheel — allowed, but only sensible for
    /// comparisons).
    ///
    /// ```
    /// use rollout_tire::TireModelKind;
    /// let m = TireModelKind::MagicFormula.main_gear_preset();
    /// assert_eq!(m.name(), "Magic Formula");
    /// ```
    pub fn main_gear_preset(self) -> Box<dyn TireModel> {
        match self {
            Self::MagicFormula => Box::new(MagicFormula::thesis_main_gear()),
            Self::NoseCornering => Box::new(NoseCornering::thesis_nose_gear()),
            Self::Dugoff => Box::new(Dugoff::thesis_main_gear()),
        }
    }

    /// The thesis preset of this kind for the nose wheel.
    ///
    /// `MagicFormula` has only the main-gear coefficients of Table 2.1; they are returned.
    ///
    /// ```
    /// use rollout_tire::TireModelKind;
    /// let m = TireModelKind::NoseCornering.nose_gear_preset();
    /// assert_eq!(m.name(), "nose cornering");
    /// ```
    pub fn nose_gear_preset(self) -> Box<dyn TireModel> {
        match self {
            Self::MagicFormula => Box::new(MagicFormula::thesis_main_gear()),
            Self::NoseCornering => Box::new(NoseCornering::thesis_nose_gear()),
            Self::Dugoff => Box::new(Dugoff::thesis_nose_gear()),
        }
    }
}

impl std::fmt::Display for TireModelKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
