//! Arguments several subcommands share: the runway surface and the tire model.

use rollout::tire::{Surface, SurfaceCondition, TireModelKind};

/// Runway surface at its reference friction.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SurfaceArg {
    /// Dry runway (μ 0.8; Magic Formula peak 0.86).
    #[default]
    Dry,
    /// Wet runway (μ 0.4; Magic Formula peak 0.43).
    Wet,
}

impl SurfaceArg {
    /// The runway condition.
    pub fn condition(self) -> SurfaceCondition {
        match self {
            Self::Dry => SurfaceCondition::Dry,
            Self::Wet => SurfaceCondition::Wet,
        }
    }

    /// The surface at the condition's reference friction.
    pub fn surface(self) -> Surface {
        match self {
            Self::Dry => Surface::dry(),
            Self::Wet => Surface::wet(),
        }
    }
}

/// Tire-force model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, clap::ValueEnum)]
pub enum ModelArg {
    /// Magic Formula, Table 2.1 main-gear coefficients, combined slip.
    #[default]
    MagicFormula,
    /// Nose-gear tanh cornering law (no longitudinal slip force).
    NoseCornering,
    /// Dugoff model.
    Dugoff,
}

impl ModelArg {
    /// The library's model kind.
    pub fn kind(self) -> TireModelKind {
        match self {
            Self::MagicFormula => TireModelKind::MagicFormula,
            Self::NoseCornering => TireModelKind::NoseCornering,
            Self::Dugoff => TireModelKind::Dugoff,
        }
    }
}
