//! `rollout-gear`: the landing gear of one leg — oleo-pneumatic shock absorber, tire vertical
//! spring, unsprung mass in series, tripod wheel track and optional gear walk — plus a
//! drop-test rig for strut sizing.
//!
//! # Architecture invariant
//!
//! This crate knows struts, tire vertical springs, unsprung masses and gear geometry. It must
//! never know tire friction, brakes, the aircraft's equations of motion or files: it depends on
//! no other `rollout-*` crate. The aircraft simulator drives each leg through the pure function
//! [`leg_derivative`] with the attachment point's motion and integrates [`GearLegState`] with
//! its own integrator; [`drop_test`] is this crate's own small rig (private fixed-step RK4).
//!
//! # Model (docs/model.md §7.1–7.2)
//!
//! The strut axis is treated as vertical (1-D); heights are above the ground, up positive.
//! The leg is airframe attachment → strut → unsprung mass m_u → tire spring → ground:
//!
//! - stroke s = L_ext − (h_att − h_axle) from full extension, ṡ = v_axle − v_att;
//! - strut force (compression positive) F_s = F_air + F_oil + F_friction + F_stop with
//!   F_air = p0·A_a·(V0/(V0 − A_a·s))^n (polytropic gas),
//!   F_oil = ρ·A_h³/(2·(Cd·A_n)²)·ṡ·|ṡ| (orifice; optional separate rebound orifice),
//!   F_friction = μ_seal·|F_air|·tanh(ṡ/ṡ_ε) (smooth seal friction),
//!   F_stop: penalty springs with damping at s = 0 and s = s_max;
//! - tire: δ = R − h_axle, F_t = max(0, k_t·δ + c_t·δ̇) for δ > 0, else 0 (no tension);
//! - unsprung mass: m_u·ḧ_axle = F_t − F_s − m_u·g; the airframe receives +F_s at the
//!   attachment;
//! - static equilibrium: F_s = F_t − m_u·g, s = (V0/A_a)·(1 − (p0·A_a/F_s)^(1/n));
//! - tripod half-track linear in stroke, 1.255 m extended → 1.605 m compressed \[T\];
//! - gear walk: fore-aft spring-damper on m_u, ≈ 15 Hz, ζ ≈ 0.05 \[E\].
//!
//! References: docs/model.md §2 (loads, geometry, g = 9.80665 m/s²), §7.1 (strut, tire spring,
//! unsprung masses, tripod, gear walk), §7.2 (tire sizes); N. S. Currey, *Aircraft Landing
//! Gear Design: Principles and Practices*, AIAA 1988, ch. 5 (oleo sizing and shock-absorber
//! efficiency).
//!
//! # Energy audit
//!
//! Every dissipative element reports its power (≥ 0): [`GearLegOutput::orifice_power_w`],
//! [`GearLegOutput::friction_power_w`], [`GearLegOutput::tire_damping_power_w`], and also
//! [`GearLegOutput::end_stop_power_w`] and [`GearLegOutput::walk_damping_power_w`]; the stored
//! elastic energy is [`GearLegOutput::spring_energy_j`]. Kinetic + potential energy lost =
//! ∫(sum of powers) dt + stored energy gained, exactly in the continuous model.
//!
//! # Design notes (where the spec is silent)
//!
//! - **End stops** are penalty springs k = 2e8 N/m with damping 2e4 N·s/m
//!   ([`StrutParams::stop_stiffness_n_m`]): penetration 0.5 mm per 100 kN, and the stop mode on
//!   15–40 kg unsprung masses has ω·h ≤ 0.37 at h = 1e-4 s (RK4-stable). Their force is
//!   clamped so a stop never pulls; its damping dissipation is reported separately.
//!   Past s_max the gas law is continued along its tangent so forces stay finite.
//! - **Static load** of a leg means the tire's normal load (the \[T\] wheel loads 18,909 N /
//!   6,679 N include the unsprung weight); the strut carries that minus m_u·g.
//! - **Friction at rest** is zero (smooth tanh law), so the static equilibrium is exactly the
//!   analytic inversion; a leg settling dynamically approaches it from within the seal-friction
//!   band |F_air − F_s| ≤ μ_seal·F_air.
//! - **Geometry**: attachment 0.40 m below the CG on both gears \[E\], extended lengths derived
//!   from the 1.40 m CG height \[E\] ([`GearLegParams::reference_main`]).
//! - **Drop test** ([`drop_test`]): a rigid sprung mass on one leg, released at first tire
//!   contact with the sink rate and the strut hanging at its extension stop; wing lift as a
//!   fraction of the dropped weight (default 1, lift = weight, the usual certification drop
//!   assumption, CS 25.473 / CS 25.723). Shock-absorber efficiency = ∫F_s ds up to the maximum
//!   stroke / (peak strut force × maximum stroke); load factor = peak tire load / (M·g).
//!   The default dropped mass is the leg's static tire load / g (conservative by m_u).
//! - **No rebound orifice** in the presets (docs/model.md §7.1 makes it optional): with lift =
//!   weight a 3 m/s main-gear drop rebounds at 1.4 m/s and the strut tops out on its extension
//!   stop (a short stop-force spike on the unsprung mass); set
//!   [`StrutParams::rebound_orifice_area_m2`] to study snubbing.
//! - **\[E\] presets kept as docs/model.md gives them**: the main gear meets the design drop
//!   (below). The nose strut carrying its full static-load mass bottoms at 3 m/s with lift =
//!   weight; it absorbs 2 m/s within its stroke. A nose-only 3 m/s drop at that mass is not a
//!   design case (the nose touches down after the mains, at a lower sink rate), so its values
//!   were not changed.
//!
//! # Validation figures (release build, h = 1e-5 s)
//!
//! | drop (lift = weight) | peak strut load | max stroke | efficiency | load factor | rebound |
//! |---|---|---|---|---|---|
//! | main, 3.0 m/s, 1,928 kg | 41.4 kN | 211.6 mm (limit 220) | 0.87 | 2.25 | 1.43 m/s |
//! | nose, 2.0 m/s, 681 kg | 8.1 kN | 177.8 mm (limit 200) | 0.87 | 1.25 | 1.00 m/s |
//!
//! Energy books of the main 3 m/s drop close to 3e-4 J out of 6.9 kJ lost. Static strokes under
//! the \[T\] wheel loads: main 176.7 mm (7.72 MPa, tire 23.6 mm), nose 176.5 mm (6.53 MPa, tire
//! 19.1 mm). `cargo bench -p rollout-gear` prints the cost of `leg_derivative` and of a drop
//! test.

mod drop;
mod error;
mod leg;
pub mod limits;
mod math;
mod strut;
mod tire;
mod track;
mod walk;

pub use drop::{drop_test, DropSample, DropSummary, DropTestConfig, DropTestResult};
pub use error::{GearError, Readable};
pub use leg::{
    leg_derivative, leg_dynamics, GearLegOutput, GearLegParams, GearLegState, LegKinematics,
    StaticEquilibrium, ATTACHMENT_DEPTH_BELOW_CG_M, CG_HEIGHT_STRUTS_EXTENDED_M,
    MAIN_GEAR_BEHIND_CG_M, MAIN_STATIC_LOAD_N, MAIN_UNSPRUNG_MASS_KG, NOSE_GEAR_AHEAD_OF_CG_M,
    NOSE_STATIC_LOAD_N, NOSE_UNSPRUNG_MASS_KG, STANDARD_GRAVITY_M_S2,
};
pub use strut::{StrutForces, StrutParams};
pub use tire::{
    TireSpringParams, TireVerticalForce, MAIN_TIRE_OUTSIDE_DIAMETER_M, NOSE_TIRE_OUTSIDE_DIAMETER_M,
};
pub use track::{TrackGeometry, MAIN_HALF_TRACK_COMPRESSED_M, MAIN_HALF_TRACK_EXTENDED_M};
pub use walk::GearWalkParams;

/// The example of this crate's README.md, compiled and run as a doctest.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
