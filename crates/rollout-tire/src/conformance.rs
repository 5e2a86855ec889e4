//! The conformance suite of the [`TireModel`] trait, for the built-in models and for yours.
//!
//! [`check`] evaluates a model over a fixed grid of contact states (loads 0 N to 100 kN, slip
//! ratios −1 to 1 including the locked wheel, slip angles up to ±90°, speeds 0 to 100 m/s, dry,
//! wet and custom-friction surfaces including μ = 0) and checks the promises every model makes
//! (docs/model.md §6.4):
//!
//! 1. every output is finite and the rolling resistance is ≥ 0;
//! 2. the tangential force is bounded: √(Fx² + Fy²) ≤ μ_peak·Fz (with μ_peak from
//!    [`TireModel::peak_friction`], which must itself be finite and ≥ 0);
//! 3. odd in slip angle: Fy(−α) = −Fy(α), Mz(−α) = −Mz(α), Fx(−α) = Fx(α);
//! 4. no tangential force at zero slip (λ = 0, α = 0): Fx = Fy = 0 (rolling resistance apart).
//!
//! ```
//! use rollout_tire::{conformance, MagicFormula};
//! assert!(conformance::check(&MagicFormula::thesis_main_gear()).is_ok());
//! ```

use crate::{ContactInput, Surface, SurfaceCondition, TireForces, TireModel};

/// Relative tolerance of the equality and bound checks, [-]: 1e-9 \[E\] (far above rounding,
/// far below any physical effect).
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// Absolute tolerance of the equality and bound checks, N: 1e-9 \[E\].
pub const ABSOLUTE_TOLERANCE_N: f64 = 1e-9;

/// Normal loads of the grid, N.
pub const LOADS_N: [f64; 9] = [
    0.0, 1e-3, 1.0, 100.0, 1_000.0, 6_679.0, 18_909.0, 40_000.0, 1e5,
];

/// Slip ratios of the grid, [-].
pub const SLIP_RATIOS: [f64; 15] = [
    -1.0, -0.5, -0.1, -0.01, -1e-6, 0.0, 1e-6, 0.01, 0.05, 0.177, 0.5, 0.9, 0.99, 0.999_999, 1.0,
];

/// Non-negative slip angles of the grid, degrees (each is also checked with its sign flipped).
pub const SLIP_ANGLES_DEG: [f64; 11] = [
    0.0, 1e-4, 0.1, 1.0, 3.0, 8.0, 20.0, 45.0, 80.0, 89.999, 90.0,
];

/// Contact speeds of the grid, m/s.
pub const SPEEDS_M_S: [f64; 4] = [0.0, 1.0, 50.0, 100.0];

/// Which promise a model broke.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum Property {
    /// A force, moment or the peak friction is not finite, or the rolling resistance is < 0.
    Finite,
    /// √(Fx² + Fy²) exceeds μ_peak·Fz.
    FrictionBound,
    /// The forces are not odd (Fy, Mz) and even (Fx) in slip angle.
    OddInSlipAngle,
    /// A tangential force at zero slip.
    ZeroAtZeroSlip,
}

/// A broken promise, with the contact state that shows it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ConformanceFailure {
    /// The promise broken.
    pub property: Property,
    /// The input that breaks it (for [`Property::OddInSlipAngle`], the positive-angle one).
    pub input: ContactInput,
    /// The model's forces at `input`.
    pub forces: TireForces,
    /// The bound or the expected value that was missed (μ_peak·Fz for the friction bound, the
    /// mirrored force for symmetry, 0 for zero slip), N.
    pub expected_n: f64,
}

impl std::fmt::Display for ConformanceFailure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let what = match self.property {
            Property::Finite => "non-finite output or negative rolling resistance",
            Property::FrictionBound => "tangential force above μ_peak·Fz",
            Property::OddInSlipAngle => "forces not odd in slip angle",
            Property::ZeroAtZeroSlip => "tangential force at zero slip",
        };
        write!(
            f,
            "{what}: input {:?} gave {:?} (expected/limit {} N)",
            self.input, self.forces, self.expected_n
        )
    }
}

impl std::error::Error for ConformanceFailure {}

/// The surfaces of the grid: the thesis's dry and wet runways and custom friction levels,
/// including zero friction.
pub fn surfaces() -> [Surface; 6] {
    [
        Surface::dry(),
        Surface::wet(),
        Surface::custom(SurfaceCondition::Dry, 1.0),
        Surface::custom(SurfaceCondition::Dry, 0.3),
        Surface::custom(SurfaceCondition::Wet, 0.05),
        Surface::custom(SurfaceCondition::Wet, 0.0),
    ]
}

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= ABSOLUTE_TOLERANCE_N + RELATIVE_TOLERANCE * a.abs().max(b.abs())
}

fn finite(f: &TireForces) -> bool {
    f.fx_n.is_finite()
        && f.fy_n.is_finite()
        && f.mz_nm.is_finite()
        && f.rolling_resistance_n.is_finite()
        && f.rolling_resistance_n >= 0.0
}

/// Checks one contact state (and its mirror image in slip angle) against every promise.
pub fn check_input<M: TireModel + ?Sized>(
    model: &M,
    input: &ContactInput,
) -> Result<(), ConformanceFailure> {
    let fail = |property, input: &ContactInput, forces, expected_n| ConformanceFailure {
        property,
        input: *input,
        forces,
        expected_n,
    };
    let forces = model.forces(input);
    let peak = model.peak_friction(input.surface);
    if !finite(&forces) || !peak.is_finite() || peak < 0.0 {
        return Err(fail(Property::Finite, input, forces, peak));
    }
    let limit = peak * input.load_n.max(0.0);
    let tangential = forces.tangential_n();
    if tangential > limit * (1.0 + RELATIVE_TOLERANCE) + ABSOLUTE_TOLERANCE_N {
        return Err(fail(Property::FrictionBound, input, forces, limit));
    }
    let mirrored_input = ContactInput {
        slip_angle_rad: -input.slip_angle_rad,
        ..*input
    };
    let mirrored = model.forces(&mirrored_input);
    if !finite(&mirrored) {
        return Err(fail(Property::Finite, &mirrored_input, mirrored, f64::NAN));
    }
    let symmetric = close(mirrored.fx_n, forces.fx_n)
        && close(mirrored.fy_n, -forces.fy_n)
        && close(mirrored.mz_nm, -forces.mz_nm)
        && close(mirrored.rolling_resistance_n, forces.rolling_resistance_n);
    if !symmetric {
        return Err(fail(
            Property::OddInSlipAngle,
            input,
            forces,
            -mirrored.fy_n,
        ));
    }
    if input.slip_ratio == 0.0
        && input.slip_angle_rad == 0.0
        && !(close(forces.fx_n, 0.0) && close(forces.fy_n, 0.0))
    {
        return Err(fail(Property::ZeroAtZeroSlip, input, forces, 0.0));
    }
    Ok(())
}

/// Runs the whole grid; returns the first failure found.
pub fn check<M: TireModel + ?Sized>(model: &M) -> Result<(), ConformanceFailure> {
    for surface in surfaces() {
        for &load_n in &LOADS_N {
            for &slip_ratio in &SLIP_RATIOS {
                for &angle_deg in &SLIP_ANGLES_DEG {
                    for &speed_m_s in &SPEEDS_M_S {
                        let input = ContactInput {
                            load_n,
                            slip_ratio,
                            slip_angle_rad: angle_deg.to_radians(),
                            speed_m_s,
                            surface,
                        };
                        check_input(model, &input)?;
                    }
                }
            }
        }
    }
    Ok(())
}
