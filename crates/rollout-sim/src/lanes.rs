//! Element-wise arithmetic over every `f64` of a state, in place: the fused forms of the
//! integrators' linear combinations ([`crate::OdeState`]) for the aircraft's state.
//!
//! The operator forms (`y + (k1 + k2·2 + k3·2 + k4)·c`) build a temporary state per `+` and
//! `·`, each a copy of the whole ≈ 1 KB state; the fused forms walk the state once, doing on
//! every element the same floating-point operations in the same order, so the result is the
//! same bit for bit (checked by the tests below and by the runs' metrics).
//!
//! Each composite implements [`Lanes`] by destructuring itself exhaustively, so a field added
//! to a state struct is a compile error here until it is listed.

use crate::rigid_body::RigidBodyState;
use crate::state::{Slots, SlotsInUse, WorkLedger};
use crate::vec3::Vec3;
use rollout_brakes::BrakeState;
use rollout_control::{RudderActuatorState, SteeringActuatorState};
use rollout_gear::GearLegState;
use rollout_wear::TreadState;

/// Every `f64` of a state, combined element-wise with the matching elements of `K` other
/// states of the same type: `self ← op(self, [a, b, …])`.
pub(crate) trait Lanes {
    /// `self ← op(self, [others…])` on every element of the slots `used` (per-leg and
    /// per-channel arrays visit their first `used` slots only).
    fn lanes<const K: usize>(
        &mut self,
        others: [&Self; K],
        used: SlotsInUse,
        op: impl Fn(f64, [f64; K]) -> f64 + Copy,
    );
}

impl Lanes for f64 {
    #[inline(always)]
    fn lanes<const K: usize>(
        &mut self,
        others: [&Self; K],
        _: SlotsInUse,
        op: impl Fn(f64, [f64; K]) -> f64 + Copy,
    ) {
        *self = op(*self, others.map(|o| *o));
    }
}

impl<T: Lanes, const N: usize> Lanes for Slots<T, N> {
    #[inline(always)]
    fn lanes<const K: usize>(
        &mut self,
        others: [&Self; K],
        used: SlotsInUse,
        op: impl Fn(f64, [f64; K]) -> f64 + Copy,
    ) {
        for (i, slot) in self.0[..used.of(N)].iter_mut().enumerate() {
            slot.lanes(others.map(|o| &o.0[i]), used, op);
        }
    }
}

/// [`Lanes`] for a struct from the list of all its fields (destructured exhaustively, so a
/// field missing from the list does not compile).
macro_rules! lanes_by_field {
    ($ty:ident { $($f:ident),+ $(,)? }) => {
        impl $crate::lanes::Lanes for $ty {
            #[inline(always)]
            fn lanes<const K: usize>(
                &mut self,
                others: [&Self; K],
                used: $crate::state::SlotsInUse,
                op: impl Fn(f64, [f64; K]) -> f64 + Copy,
            ) {
                let $ty { $($f),+ } = self;
                $($f.lanes(others.map(|o| &o.$f), used, op);)+
            }
        }
    };
}

lanes_by_field!(Vec3 { x, y, z });
lanes_by_field!(RigidBodyState {
    position_runway_m,
    velocity_runway_m_s,
    euler_rad,
    rates_body_rad_s,
});
lanes_by_field!(GearLegState {
    axle_height_m,
    axle_velocity_m_s,
    walk_m,
    walk_rate_m_s,
});
lanes_by_field!(BrakeState {
    pressure_pa,
    pressure_rate_pa_s,
});
lanes_by_field!(RudderActuatorState { angle_rad });
lanes_by_field!(SteeringActuatorState {
    angle_rad,
    rate_rad_s,
});
lanes_by_field!(WorkLedger {
    brakes_j,
    tire_slip_j,
    rolling_resistance_j,
    gear_dissipation_j,
    aero_j,
    thrust_j,
});
lanes_by_field!(TreadState {
    surface_temp_k,
    bulk_temp_k,
    worn_volume_m3,
    flat_spot_depth_m,
    friction_work_j,
    heat_into_tire_j,
    convected_heat_j,
    ablated_heat_j,
    sliding_distance_m,
    contact_time_s,
    heated_fraction,
});

#[cfg(test)]
mod tests {
    use crate::state::{AircraftState, SlotsInUse};
    use crate::OdeState;

    /// A state whose every element is distinct and not exactly representable after scaling
    /// (so a missed or reordered element shows), built through the element-wise walk itself
    /// from a counter.
    fn distinct(seed: f64) -> AircraftState {
        use super::Lanes;
        let mut s = AircraftState::default();
        let n = core::cell::Cell::new(0.0_f64);
        let zero = s;
        s.lanes([&zero], SlotsInUse::ALL, |_, _| {
            n.set(n.get() + 1.0);
            seed * (1.0 + n.get().sqrt()) / 3.0
        });
        s
    }

    /// The operator forms of the integrators' combinations, as written before the fused ones.
    fn operators(y: AircraftState, k: [AircraftState; 4], c: f64) -> [AircraftState; 3] {
        [
            y + k[0] * c,
            y + (k[0] + k[1]) * c,
            y + (k[0] + k[1] * 2.0 + k[2] * 2.0 + k[3]) * c,
        ]
    }

    #[test]
    fn fused_combinations_equal_the_operator_forms_bit_for_bit() {
        let y = distinct(1.0);
        let k = [
            distinct(-0.7),
            distinct(2.3),
            distinct(1e3),
            distinct(-4.1e-5),
        ];
        for c in [1e-4 / 6.0, 0.5e-4, 7.8125e-6, 1.0 / 3.0] {
            let [a, b, r] = operators(y, k, c);
            let fused = [
                y.plus_scaled(&k[0], c),
                y.plus_sum_scaled(&k[0], &k[1], c),
                y.plus_rk4(&k[0], &k[1], &k[2], &k[3], c),
            ];
            for (f, o) in fused.iter().zip([a, b, r]) {
                // `PartialEq` on the derived struct compares every element; compare the bits
                // through the debug text too, so that −0.0 and 0.0 are told apart.
                assert_eq!(*f, o);
                assert_eq!(format!("{f:?}"), format!("{o:?}"));
            }
        }
    }

    /// The slots past `in_use` of a state, as debug text (their values, in order).
    fn spare_slots(s: &AircraftState) -> String {
        let u = s.in_use;
        format!(
            "{:?}{:?}{:?}{:?}",
            &s.legs.0[u.legs..],
            &s.wheel_speed_rad_s.0[u.legs..],
            &s.brakes.0[u.channels..],
            &s.tread.0[u.legs..]
        )
    }

    #[test]
    fn in_place_combinations_write_the_slots_in_use_and_keep_the_spare_ones() {
        let mut y = distinct(1.0);
        y.in_use = SlotsInUse::new(3, 2);
        let k = [
            distinct(-0.7),
            distinct(2.3),
            distinct(1e3),
            distinct(-4.1e-5),
        ];
        let c = 1e-4 / 6.0;
        let [a, _, r] = operators(y, k, c);
        // Buffers whose spare slots hold other values than the result's.
        let mut stage = distinct(5.0);
        stage.set_plus_scaled(&y, &k[0], c);
        let mut next = distinct(7.0);
        next.set_plus_rk4(&y, &k[0], &k[1], &k[2], &k[3], c);
        for (buffer, seed, operator) in [(stage, 5.0, a), (next, 7.0, r)] {
            assert_eq!(buffer.in_use, y.in_use);
            let before = AircraftState {
                in_use: y.in_use,
                ..distinct(seed)
            };
            assert_eq!(spare_slots(&buffer), spare_slots(&before));
            // Everything else is the operator form's, bit for bit: give the buffer the
            // operator form's spare slots and compare the whole state.
            let mut whole = operator;
            let u = y.in_use;
            whole.legs.0[..u.legs].copy_from_slice(&buffer.legs.0[..u.legs]);
            whole.wheel_speed_rad_s.0[..u.legs]
                .copy_from_slice(&buffer.wheel_speed_rad_s.0[..u.legs]);
            whole.brakes.0[..u.channels].copy_from_slice(&buffer.brakes.0[..u.channels]);
            whole.tread.0[..u.legs].copy_from_slice(&buffer.tread.0[..u.legs]);
            whole.body = buffer.body;
            whole.rudder = buffer.rudder;
            whole.steering = buffer.steering;
            whole.gust_distance_m = buffer.gust_distance_m;
            whole.work = buffer.work;
            assert_eq!(format!("{whole:?}"), format!("{operator:?}"));
        }
        // The value forms on a state with spare slots keep the receiver's spare slots.
        let v = y.plus_scaled(&k[0], c);
        assert_eq!(spare_slots(&v), spare_slots(&y));
    }

    #[test]
    fn the_walk_visits_every_element_once() {
        // Counting through the walk gives distinct values; the operator form of `y + y·1`
        // doubles every element, and so must the walk, wherever the element sits.
        let y = distinct(1.0);
        assert_eq!(y.plus_scaled(&y, 1.0), y + y);
        let mut ones = AircraftState::default();
        let zero = ones;
        {
            use super::Lanes;
            ones.lanes([&zero], SlotsInUse::ALL, |_, _| 1.0);
        }
        // Every element 1: the debug text has no element left at another value.
        let text = format!("{ones:?}");
        assert!(!text.contains("0.0") && !text.contains("288"), "{text}");
    }
}
