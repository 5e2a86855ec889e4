//! The landing-gear layout of a run: its gear legs in order, each with its parameters, where
//! its contact sits, whether it steers, which brake channel (if any) brakes it and which tire
//! model it uses, and the brake channels with their differential-brake side.
//!
//! The simulator's state, outputs and loops are indexed by the legs' and channels' positions
//! here ([`crate::PerLeg`], [`crate::PerChannel`]); nothing downstream names a particular leg.

use crate::scenario::Scenario;
use crate::state::{MAX_BRAKE_CHANNELS, MAX_LEGS};
use rollout_gear::GearLegParams;

/// Which of the run's two tire models a leg uses: the main-gear one (`tires.main`, or the
/// first model given to [`crate::simulate_with_tires`]) or the nose-gear one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TireSlot {
    /// The main-gear model.
    Main,
    /// The nose-gear model.
    Nose,
}

/// One gear leg of the layout.
#[derive(Clone, Debug)]
pub(crate) struct LegModel {
    /// Strut, tire vertical model, attachment point (body axes), track, gear walk.
    pub(crate) params: GearLegParams,
    /// Side of the contact's lateral offset: +1 right, −1 left — the contact sits at the
    /// leg's half-track on that side (tripod geometry); 0 — at the attachment point.
    pub(crate) lateral_sign: f64,
    /// The wheel turns with the steering actuator's angle (steered or castering).
    pub(crate) steered: bool,
    /// The brake channel that brakes the wheel; `None`: unbraked, rolling freely (its spin is
    /// not a state).
    pub(crate) brake_channel: Option<usize>,
    /// Tire model.
    pub(crate) tire: TireSlot,
    /// The scenario field the leg comes from (for error messages).
    pub(crate) path: &'static str,
}

/// One brake channel: a hydraulic line with its antiskid, braking the legs that name it.
#[derive(Clone, Debug)]
pub(crate) struct BrakeChannel {
    /// Side of the differential-brake command: +1 right (slip target raised by Δλ), −1 left
    /// (lowered by Δλ).
    pub(crate) differential_sign: f64,
    /// The channel on the other side, whose wheel speed the antiskid sees as its pair.
    pub(crate) pair: usize,
    /// The legs it brakes.
    pub(crate) legs: Vec<usize>,
}

/// The gear legs and brake channels of a run (at most [`MAX_LEGS`] and
/// [`MAX_BRAKE_CHANNELS`]).
#[derive(Clone, Debug)]
pub(crate) struct GearLayout {
    legs: Vec<LegModel>,
    channels: Vec<BrakeChannel>,
    caster_leg: Option<usize>,
}

/// Position of the nose leg in the tricycle layout.
pub(crate) const NOSE: usize = 0;
/// Position of the left main leg in the tricycle layout.
pub(crate) const LEFT_MAIN: usize = 1;
/// Position of the right main leg in the tricycle layout.
pub(crate) const RIGHT_MAIN: usize = 2;

/// Position of the left brake channel in the tricycle layout.
pub(crate) const LEFT_CHANNEL: usize = 0;
/// Position of the right brake channel in the tricycle layout.
pub(crate) const RIGHT_CHANNEL: usize = 1;

impl GearLayout {
    /// The scenario's tricycle: the nose leg (steered, unbraked, nose tire model), the left
    /// main leg (the mirror image of `gear.main`) and the right main leg, each main braked by
    /// its own channel (left, right).
    pub(crate) fn tricycle(sc: &Scenario) -> Self {
        let mut right = sc.gear.main.clone();
        right.attachment_body_m[1] = right.attachment_body_m[1].abs();
        let left = right.mirrored();
        let main = |params: GearLegParams, lateral_sign: f64, channel: usize| LegModel {
            params,
            lateral_sign,
            steered: false,
            brake_channel: Some(channel),
            tire: TireSlot::Main,
            path: "gear.main",
        };
        let legs = vec![
            LegModel {
                params: sc.gear.nose.clone(),
                lateral_sign: 0.0,
                steered: true,
                brake_channel: None,
                tire: TireSlot::Nose,
                path: "gear.nose",
            },
            main(left, -1.0, LEFT_CHANNEL),
            main(right, 1.0, RIGHT_CHANNEL),
        ];
        let channels = vec![
            BrakeChannel {
                differential_sign: -1.0,
                pair: RIGHT_CHANNEL,
                legs: vec![LEFT_MAIN],
            },
            BrakeChannel {
                differential_sign: 1.0,
                pair: LEFT_CHANNEL,
                legs: vec![RIGHT_MAIN],
            },
        ];
        debug_assert!(legs.len() <= MAX_LEGS && channels.len() <= MAX_BRAKE_CHANNELS);
        let caster_leg = legs.iter().position(|l| l.steered);
        Self {
            legs,
            channels,
            caster_leg,
        }
    }

    /// The legs, in order.
    #[inline(always)]
    pub(crate) fn legs(&self) -> &[LegModel] {
        &self.legs
    }

    /// The brake channels, in order.
    #[inline(always)]
    pub(crate) fn channels(&self) -> &[BrakeChannel] {
        &self.channels
    }

    /// The steered leg whose slip angle the castering actuator trails (the first steered
    /// leg).
    #[inline(always)]
    pub(crate) fn caster_leg(&self) -> Option<usize> {
        self.caster_leg
    }
}
