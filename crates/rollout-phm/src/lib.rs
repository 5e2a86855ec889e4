//! `rollout-phm`: on-board PHM tire-wear estimation and Remaining Useful Life prognostics.
//!
//! # Architecture invariant
//!
//! This crate knows **landing records** (signals an aircraft records), a **reduced tire model**,
//! **per-condition wear**, **landing-condition mixes** and **prognostics**. It must never know the
//! physical simulator, the physical tire, wear or thermal models, files or terminals: it depends
//! on no other `rollout-*` crate (not even as a dev-dependency). The jet-life composition in the
//! root crate fills [`LandingRecord`]s and [`ConditionWear`] tables from the simulator.
//!
//! # The on-board PHM model ([`PhmModel`])
//!
//! From ground speed V, wheel speed ω (rolling radius Re) and normal load Fz, per sample:
//! slip velocity v_s = V − ω·Re and slip ratio λ = v_s/V (MODEL.md §1). With the thesis
//! Magic-Formula curve μ(λ) = D·sin(C·atan(B·λ − E·(B·λ − atan(B·λ)))) of the runway condition
//! (Table 2.1 \[T\]: dry B 6.5, C 1.346, D 0.86, E −4.0; wet B 10.5, C 1.323, D 0.43, E −1.2,
//! re-implemented in [`MagicFormulaCurve`] because this crate may not depend on `rollout-tire`):
//!
//! - friction work W = ∫ μ(|λ|)·Fz·|λ|·V dt (includes the touchdown spin-up, where λ starts at 1);
//! - worn volume ΔV = (k_w / H_ref)·∫ Fz·|v_s| dt (Archard, MODEL.md §10, with the hardness
//!   frozen at its room-temperature value H_ref; the physical model's H falls with temperature,
//!   so this reduced model under-predicts hot-tread wear — its error is measured against the
//!   simulation in campaign C6).
//!
//! Integrals use the trapezoidal rule at the record's fixed sample interval, which must be
//! ≈ 1 ms around touchdown to resolve the spin-up (see [`LandingRecord`]).
//!
//! # Remaining Useful Life
//!
//! - [`LifeModel::expected_rul_landings`]: renewal-rate RUL (V_crit − V_worn)/E\[ΔV\] for a
//!   [`LandingMix`] (default [`LandingMix::c7_default`], CAMPAIGNS.md C7).
//! - [`LifeModel::monte_carlo`]: RUL distribution by seeded Monte Carlo over landing sequences
//!   (ChaCha8, one stream per sample: identical for equal seeds, independent of evaluation order).
//!
//! # Design notes (where the spec is silent)
//!
//! See `docs/phm.md` for the full list; in short: the estimator ignores lateral slip (no
//! lateral-acceleration channel — a crosswind side force of ≈ 0.06·Fz adds ≈ 2 % to the sliding
//! speed of a braked main tire), skips samples below 1 m/s, and treats an empty brake-pressure
//! channel as an unbraked wheel.

mod condition;
mod error;
mod estimator;
mod friction;
mod life;
mod mix;
mod record;
mod stats;

pub use condition::{GustClass, LandingCondition};
pub use error::PhmError;
pub use estimator::{
    gent_modulus_pa, LandingEstimate, PhmModel, PhmParams, TireEstimate,
    DEFAULT_BRAKE_ON_PRESSURE_PA, DEFAULT_LOCKED_SLIP, DEFAULT_MIN_GROUND_SPEED_M_S,
    DEFAULT_REFERENCE_HARDNESS_PA, DEFAULT_SPIN_UP_END_SLIP, DEFAULT_WEAR_COEFFICIENT,
    REFERENCE_SHORE_A,
};
pub use friction::{MagicFormulaCurve, MAX_COEFFICIENT, MAX_PEAK_FACTOR, MAX_SHAPE_FACTOR};
pub use life::{
    ConditionWear, InitialWorn, LifeModel, MonteCarloConfig, RulDistribution, WearDistribution,
    DEFAULT_MAX_LANDINGS,
};
pub use mix::{ConditionShare, LandingMix, SHARE_SUM_TOLERANCE};
pub use record::{LandingRecord, RunwayCondition, TireChannel, MIN_RECORD_SAMPLES};
