//! The antiskid controller on its own: modes, protections, slip target, anti-windup, slew.

use rollout_brakes::{Antiskid, AntiskidInput, AntiskidMode, AntiskidParams, HandOver};

const RE: f64 = 0.25;
const DT: f64 = 1e-3;
const P_MAX: f64 = 20.7e6;

/// Input for a wheel at slip `slip` on ground speed `v`, pair free rolling, full demand.
fn input(v: f64, slip: f64) -> AntiskidInput {
    AntiskidInput {
        time_s: 0.0,
        wheel_speed_rad_s: v * (1.0 - slip) / RE,
        pair_wheel_speed_rad_s: v / RE,
        ground_speed_m_s: v,
        brakes_on: true,
        demand_pa: P_MAX,
        slip_offset: 0.0,
        differential_active: false,
    }
}

fn controller() -> Antiskid {
    let mut p = AntiskidParams::reference();
    p.notch = None; // raw slip, so the expected values below are exact
    Antiskid::new(p).unwrap()
}

#[test]
fn no_pressure_before_brakes_on_or_before_spin_up() {
    let mut a = controller();
    // Touchdown: wheel not spun up (λ = 1), brakes on — protection holds the pressure at 0.
    for _ in 0..100 {
        let out = a.update(&input(50.0, 1.0), DT);
        assert_eq!(out.mode, AntiskidMode::TouchdownProtection);
        assert_eq!(out.pressure_command_pa.to_bits(), 0.0_f64.to_bits());
    }
    // Spun up but brakes still off: no pressure.
    let mut off = input(50.0, 0.0);
    off.brakes_on = false;
    let out = a.update(&off, DT);
    assert_eq!(out.mode, AntiskidMode::Off);
    assert_eq!(out.pressure_command_pa.to_bits(), 0.0_f64.to_bits());
    assert!(a.spun_up());
    // Brakes on: modulation starts.
    assert_eq!(
        a.update(&input(50.0, 0.0), DT).mode,
        AntiskidMode::Modulating
    );
}

#[test]
fn command_builds_at_the_slew_limit_and_saturates_at_the_demand() {
    let mut a = controller();
    let mut last = 0.0;
    for k in 0..1000 {
        let out = a.update(&input(40.0, 0.0), DT);
        // Slip far below target: the command climbs at exactly 60 MPa/s · 1 ms per sample
        // until it reaches the demand (20.7 MPa after 345 samples).
        let expected = (60.0e6 * DT * (k + 1) as f64).min(P_MAX);
        assert!((out.pressure_command_pa - expected).abs() < 1.0, "k {k}");
        assert!(out.pressure_command_pa - last <= 60.0e6 * DT * (1.0 + 1e-12));
        last = out.pressure_command_pa;
    }
}

#[test]
fn anti_windup_lets_the_command_fall_at_once_when_slip_overshoots() {
    let mut a = controller();
    // Two seconds with the slip stuck below target (e = −0.05): an unprotected integrator
    // would hold K_i·0.05·2 s = 2.4e8 Pa of windup and keep the command at the demand.
    for _ in 0..2000 {
        a.update(&input(40.0, 0.0), DT);
    }
    // Now the slip jumps to 0.15 (e = +0.10): from the very next sample the command falls by
    // the full slew step (60 kPa per sample) and keeps falling — the PI part alone asks for
    // K_p·0.15 = 11 MPa less, i.e. 183 samples of slew — instead of bouncing back as the
    // derivative kick decays.
    for k in 1..=150 {
        let out = a.update(&input(40.0, 0.15), DT);
        let expected = P_MAX - 60.0e6 * DT * k as f64;
        assert!(
            (out.pressure_command_pa - expected).abs() < 1.0,
            "sample {k}"
        );
    }
}

#[test]
fn command_floors_at_zero_and_never_exceeds_the_demand() {
    let mut a = controller();
    for k in 0..3000 {
        let slip = if (k / 300) % 2 == 0 { 0.0 } else { 0.6 };
        let mut i = input(40.0, slip);
        i.demand_pa = 12.0e6;
        let out = a.update(&i, DT);
        assert!(out.pressure_command_pa >= 0.0 && out.pressure_command_pa <= 12.0e6);
    }
}

#[test]
fn slip_target_follows_the_differential_channel_and_never_goes_below_zero() {
    let mut a = controller();
    let mut i = input(40.0, 0.05);
    i.slip_offset = 0.03;
    // Channel inactive: the offset is ignored.
    assert!((a.update(&i, DT).slip_target - 0.05).abs() < 1e-15);
    i.differential_active = true;
    assert!((a.update(&i, DT).slip_target - 0.08).abs() < 1e-15);
    i.slip_offset = -0.2;
    assert_eq!(a.update(&i, DT).slip_target.to_bits(), 0.0_f64.to_bits());
    i.slip_offset = 3.0;
    assert!((a.update(&i, DT).slip_target - 1.0).abs() < 1e-15); // λ_max,DB = 1
}

#[test]
fn locked_wheel_protection_releases_a_slow_wheel_above_12_m_s() {
    let mut a = controller();
    a.update(&input(40.0, 0.0), DT); // spin up
                                     // Wheel at 25 % of its pair (< 30 %) at 20 m/s: released.
    let mut i = input(20.0, 0.75);
    let out = a.update(&i, DT);
    assert_eq!(out.mode, AntiskidMode::LockedWheelRelease);
    assert_eq!(out.pressure_command_pa.to_bits(), 0.0_f64.to_bits());
    // 35 % of the pair (> 30 %): modulating again.
    i.wheel_speed_rad_s = 0.35 * i.pair_wheel_speed_rad_s;
    assert_eq!(a.update(&i, DT).mode, AntiskidMode::Modulating);
    // Below 12 m/s the protection is off.
    let slow = input(10.0, 0.9);
    assert_eq!(a.update(&slow, DT).mode, AntiskidMode::Modulating);
}

#[test]
fn locked_wheel_protection_guards_the_differential_channel_only_if_asked() {
    let mut i = input(20.0, 0.8);
    i.differential_active = true;
    i.slip_offset = 0.95;
    let mut a = controller();
    a.update(&input(40.0, 0.0), DT);
    assert_eq!(a.update(&i, DT).mode, AntiskidMode::Modulating);
    let mut p = AntiskidParams::reference();
    p.locked_wheel_guards_differential = true;
    let mut b = Antiskid::new(p).unwrap();
    b.update(&input(40.0, 0.0), DT);
    assert_eq!(b.update(&i, DT).mode, AntiskidMode::LockedWheelRelease);
}

#[test]
fn below_the_hand_over_speed_modulation_stops() {
    // Hold: build a command, then cross 4 m/s with a slip far above target — the command
    // stays frozen instead of being cut.
    let mut a = controller();
    for _ in 0..50 {
        a.update(&input(10.0, 0.0), DT);
    }
    let held = a.update(&input(10.0, 0.0), DT).pressure_command_pa;
    for _ in 0..100 {
        let out = a.update(&input(3.9, 0.5), DT);
        assert_eq!(out.mode, AntiskidMode::HandOver);
        assert!((out.pressure_command_pa - held).abs() < 1e-9);
    }
    // Pass-demand: the demand goes straight through.
    let mut p = AntiskidParams::reference();
    p.hand_over = HandOver::PassDemand;
    let mut b = Antiskid::new(p).unwrap();
    b.update(&input(10.0, 0.0), DT);
    let out = b.update(&input(3.0, 0.5), DT);
    assert!((out.pressure_command_pa - P_MAX).abs() < 1e-9);
}
