//! 6-DOF rigid airframe with Euler angles 3-2-1 (yaw ψ, pitch θ, roll φ), docs/model.md §9.
//!
//! Formulation (flat, non-rotating Earth; runway frame R inertial, z down):
//!
//! - translation in the runway frame: M·r̈ = F_R with M = diag(m, m, m_s). The unsprung gear
//!   masses move with the airframe in the runway plane but along the (vertical) struts on
//!   their own: the gear legs integrate them, so the airframe's vertical equation uses the
//!   sprung mass m_s = m − Σ m_unsprung, and its horizontal equations the whole mass m. (The
//!   unsprung masses' share of the rotational inertia and of the centripetal accelerations of
//!   their attachment points is neglected; it is < 2 % of the mass.) Written this way the
//!   equations have no Coriolis terms and conserve energy exactly.
//! - rotation in body axes (Etkin; Stengel §4), with the product of inertia Ixz:
//!   Ixx·ṗ − Ixz·ṙ = L + (Iyy − Izz)·q·r + Ixz·p·q,
//!   Iyy·q̇ = M + (Izz − Ixx)·p·r + Ixz·(r² − p²),
//!   Izz·ṙ − Ixz·ṗ = N + (Ixx − Iyy)·p·q − Ixz·q·r;
//! - Euler kinematics: φ̇ = p + (q·sinφ + r·cosφ)·tanθ, θ̇ = q·cosφ − r·sinφ,
//!   ψ̇ = (q·sinφ + r·cosφ)/cosθ.
//!
//! The body-to-runway rotation is R = Rz(ψ)·Ry(θ)·Rx(φ); [`Attitude`] computes its six
//! sines and cosines once per derivative evaluation.

use crate::vec3::Vec3;
use core::ops::{Add, Mul};

/// Rigid-body state of the airframe.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct RigidBodyState {
    /// CG position in the runway frame (x along the runway, y right, z down), m.
    pub position_runway_m: Vec3,
    /// CG velocity in the runway frame, m/s.
    pub velocity_runway_m_s: Vec3,
    /// Euler angles (x: roll φ, y: pitch θ, z: yaw ψ), rad.
    pub euler_rad: Vec3,
    /// Body angular rates (p, q, r), rad/s.
    pub rates_body_rad_s: Vec3,
}

impl Add for RigidBodyState {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self {
            position_runway_m: self.position_runway_m + o.position_runway_m,
            velocity_runway_m_s: self.velocity_runway_m_s + o.velocity_runway_m_s,
            euler_rad: self.euler_rad + o.euler_rad,
            rates_body_rad_s: self.rates_body_rad_s + o.rates_body_rad_s,
        }
    }
}

impl Mul<f64> for RigidBodyState {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self {
            position_runway_m: self.position_runway_m * k,
            velocity_runway_m_s: self.velocity_runway_m_s * k,
            euler_rad: self.euler_rad * k,
            rates_body_rad_s: self.rates_body_rad_s * k,
        }
    }
}

impl crate::OdeState for RigidBodyState {}

impl RigidBodyState {
    /// Whether every component is finite.
    pub fn is_finite(&self) -> bool {
        self.position_runway_m.is_finite()
            && self.velocity_runway_m_s.is_finite()
            && self.euler_rad.is_finite()
            && self.rates_body_rad_s.is_finite()
    }

    /// Ground speed, the horizontal speed of the CG in the runway plane, m/s.
    pub fn ground_speed_m_s(&self) -> f64 {
        let v = self.velocity_runway_m_s;
        (v.x * v.x + v.y * v.y).sqrt()
    }
}

/// The attitude's trigonometry, computed once per evaluation, and the rotations it defines.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Attitude {
    /// sin φ.
    pub sin_roll: f64,
    /// cos φ.
    pub cos_roll: f64,
    /// sin θ.
    pub sin_pitch: f64,
    /// cos θ.
    pub cos_pitch: f64,
    /// sin ψ.
    pub sin_yaw: f64,
    /// cos ψ.
    pub cos_yaw: f64,
    /// Body-to-runway rotation matrix R (rows), R = Rz(ψ)·Ry(θ)·Rx(φ).
    pub matrix: [[f64; 3]; 3],
}

impl Attitude {
    /// Attitude from Euler angles (x: roll φ, y: pitch θ, z: yaw ψ), rad.
    ///
    /// ```
    /// use rollout_sim::{Attitude, Vec3};
    /// let a = Attitude::new(Vec3::new(0.0, 0.0, std::f64::consts::FRAC_PI_2));
    /// let v = a.body_to_runway(Vec3::new(1.0, 0.0, 0.0)); // nose pointing along +y
    /// assert!((v.y - 1.0).abs() < 1e-12 && v.x.abs() < 1e-12);
    /// ```
    #[inline]
    pub fn new(euler_rad: Vec3) -> Self {
        // The small angles of a roll-out: the inlinable series (within a few ulps of libm).
        let (sin_roll, cos_roll) = crate::trig::sin_cos(euler_rad.x);
        let (sin_pitch, cos_pitch) = crate::trig::sin_cos(euler_rad.y);
        let (sin_yaw, cos_yaw) = crate::trig::sin_cos(euler_rad.z);
        let (sf, cf, st, ct, sp, cp) = (sin_roll, cos_roll, sin_pitch, cos_pitch, sin_yaw, cos_yaw);
        let matrix = [
            [ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
            [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
            [-st, sf * ct, cf * ct],
        ];
        Self {
            sin_roll,
            cos_roll,
            sin_pitch,
            cos_pitch,
            sin_yaw,
            cos_yaw,
            matrix,
        }
    }

    /// Rotates a body-axis vector into the runway frame (R·v).
    #[inline]
    pub fn body_to_runway(&self, v: Vec3) -> Vec3 {
        let m = &self.matrix;
        Vec3::new(
            m[0][0] * v.x + m[0][1] * v.y + m[0][2] * v.z,
            m[1][0] * v.x + m[1][1] * v.y + m[1][2] * v.z,
            m[2][0] * v.x + m[2][1] * v.y + m[2][2] * v.z,
        )
    }

    /// Rotates a runway-frame vector into body axes (Rᵀ·v).
    #[inline]
    pub fn runway_to_body(&self, v: Vec3) -> Vec3 {
        let m = &self.matrix;
        Vec3::new(
            m[0][0] * v.x + m[1][0] * v.y + m[2][0] * v.z,
            m[0][1] * v.x + m[1][1] * v.y + m[2][1] * v.z,
            m[0][2] * v.x + m[1][2] * v.y + m[2][2] * v.z,
        )
    }

    /// Rotates a runway-frame vector into the heading frame (runway plane, x along the
    /// heading ψ): (cosψ·x + sinψ·y, −sinψ·x + cosψ·y, z).
    #[inline]
    pub fn runway_to_heading(&self, v: Vec3) -> Vec3 {
        Vec3::new(
            self.cos_yaw * v.x + self.sin_yaw * v.y,
            -self.sin_yaw * v.x + self.cos_yaw * v.y,
            v.z,
        )
    }

    /// Rotates a heading-frame vector into the runway frame.
    #[inline]
    pub fn heading_to_runway(&self, v: Vec3) -> Vec3 {
        Vec3::new(
            self.cos_yaw * v.x - self.sin_yaw * v.y,
            self.sin_yaw * v.x + self.cos_yaw * v.y,
            v.z,
        )
    }

    /// Euler angle rates (φ̇, θ̇, ψ̇) from the body rates (p, q, r).
    #[inline]
    pub fn euler_rates(&self, rates_body_rad_s: Vec3) -> Vec3 {
        let (p, q, r) = (rates_body_rad_s.x, rates_body_rad_s.y, rates_body_rad_s.z);
        let qs_rc = q * self.sin_roll + r * self.cos_roll;
        Vec3::new(
            p + qs_rc * self.sin_pitch / self.cos_pitch,
            q * self.cos_roll - r * self.sin_roll,
            qs_rc / self.cos_pitch,
        )
    }
}

/// Mass properties of the airframe, with the inverse of the roll–yaw inertia block.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MassProperties {
    /// Mass in the runway plane (whole aircraft), kg.
    pub horizontal_mass_kg: f64,
    /// Mass along the vertical (sprung mass, whole aircraft minus the unsprung gear masses), kg.
    pub vertical_mass_kg: f64,
    /// Ixx, kg·m².
    pub ixx_kg_m2: f64,
    /// Iyy, kg·m².
    pub iyy_kg_m2: f64,
    /// Izz, kg·m².
    pub izz_kg_m2: f64,
    /// Ixz, kg·m².
    pub ixz_kg_m2: f64,
    /// Γ = Ixx·Izz − Ixz², kg²·m⁴.
    gamma: f64,
}

impl MassProperties {
    /// Mass properties from the total mass, the sum of the unsprung masses and the inertias.
    ///
    /// ```
    /// let mp = rollout_sim::MassProperties::new(4536.0, 95.0, 35_926.5, 33_940.7, 67_085.5, 3_418.17);
    /// assert_eq!(mp.vertical_mass_kg, 4441.0);
    /// ```
    pub fn new(mass_kg: f64, unsprung_kg: f64, ixx: f64, iyy: f64, izz: f64, ixz: f64) -> Self {
        Self {
            horizontal_mass_kg: mass_kg,
            vertical_mass_kg: mass_kg - unsprung_kg,
            ixx_kg_m2: ixx,
            iyy_kg_m2: iyy,
            izz_kg_m2: izz,
            ixz_kg_m2: ixz,
            gamma: ixx * izz - ixz * ixz,
        }
    }

    /// Angular accelerations (ṗ, q̇, ṙ) from the moment about the CG (body axes) and the rates.
    #[inline]
    pub fn angular_acceleration(&self, moment_body_nm: Vec3, rates: Vec3) -> Vec3 {
        let (p, q, r) = (rates.x, rates.y, rates.z);
        let (ixx, iyy, izz, ixz) = (
            self.ixx_kg_m2,
            self.iyy_kg_m2,
            self.izz_kg_m2,
            self.ixz_kg_m2,
        );
        let l = moment_body_nm.x + (iyy - izz) * q * r + ixz * p * q;
        let m = moment_body_nm.y + (izz - ixx) * p * r + ixz * (r * r - p * p);
        let n = moment_body_nm.z + (ixx - iyy) * p * q - ixz * q * r;
        Vec3::new(
            (izz * l + ixz * n) / self.gamma,
            m / iyy,
            (ixz * l + ixx * n) / self.gamma,
        )
    }

    /// Kinetic energy of the airframe (translation with this mass split, and rotation), J.
    pub fn kinetic_energy_j(&self, s: &RigidBodyState) -> f64 {
        let v = s.velocity_runway_m_s;
        let w = s.rates_body_rad_s;
        0.5 * self.horizontal_mass_kg * (v.x * v.x + v.y * v.y)
            + 0.5 * self.vertical_mass_kg * v.z * v.z
            + 0.5
                * (self.ixx_kg_m2 * w.x * w.x
                    + self.iyy_kg_m2 * w.y * w.y
                    + self.izz_kg_m2 * w.z * w.z
                    - 2.0 * self.ixz_kg_m2 * w.x * w.z)
    }
}

/// Time derivative of the rigid-body state under the total force (runway frame, gravity on
/// the sprung mass included by the caller) and the total moment about the CG (body axes).
#[inline]
pub fn rigid_body_derivative(
    mass: &MassProperties,
    state: &RigidBodyState,
    attitude: &Attitude,
    force_runway_n: Vec3,
    moment_body_nm: Vec3,
) -> RigidBodyState {
    RigidBodyState {
        position_runway_m: state.velocity_runway_m_s,
        velocity_runway_m_s: Vec3::new(
            force_runway_n.x / mass.horizontal_mass_kg,
            force_runway_n.y / mass.horizontal_mass_kg,
            force_runway_n.z / mass.vertical_mass_kg,
        ),
        euler_rad: attitude.euler_rates(state.rates_body_rad_s),
        rates_body_rad_s: mass.angular_acceleration(moment_body_nm, state.rates_body_rad_s),
    }
}
