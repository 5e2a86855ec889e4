//! The tread model proper: heat partition, lumped two-node temperatures with a growing heated
//! layer, Archard wear with temperature-dependent hardness, flat spots. Pure functions.

use crate::params::TreadParams;
use crate::patch::ContactPatch;
use crate::sample::{ContactSample, MAX_SPEED_M_S};
use crate::state::TreadState;

/// Everything the model computes for one (state, sample): the derivative and the quantities a
/// caller may want to record (heat flux, wear rate, partition, …). Plain data, no allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TreadEvaluation {
    /// Time derivative of the state.
    pub derivative: TreadState,
    /// Footprint of the sample.
    pub patch: ContactPatch,
    /// Frictional power at the contact Q̇ = |Fx·Vsx| + |Fy·Vsy| \[W\].
    pub friction_power_w: f64,
    /// Heat partition η into the tire \[-\].
    pub partition: f64,
    /// Heat flow into the tire η·Q̇ \[W\].
    pub heat_into_tire_w: f64,
    /// Mean heat flux into the heated area η·Q̇/A_h \[W/m²\].
    pub heat_flux_w_m2: f64,
    /// Heated area A_h \[m²\].
    pub heated_area_m2: f64,
    /// Heated-layer depth d \[m\].
    pub heated_depth_m: f64,
    /// Convective heat loss of the whole tread \[W\].
    pub convection_w: f64,
    /// Shore A hardness at the surface temperature (at most T_dec) \[Shore A\].
    pub shore_a: f64,
    /// Archard hardness H(T_s) \[Pa\].
    pub hardness_pa: f64,
    /// Slip speed |V_slip| \[m/s\].
    pub slip_speed_m_s: f64,
    /// Volumetric wear rate dV/dt \[m³/s\].
    pub wear_rate_m3_s: f64,
    /// Weight ∈ [0, 1] of the locked-wheel (flat-spot) regime \[-\].
    pub lock_weight: f64,
}

/// Time derivative of the tread state for one contact sample (pure, no allocation).
///
/// This is what the simulator calls inside its RK4 for every tire. Inputs are not validated
/// here (validate samples with [`ContactSample::validate`] where they are made); a negative
/// load is treated as 0, the slip ratio is clamped to [−1, 1] and the three speeds to
/// ±[`MAX_SPEED_M_S`](crate::MAX_SPEED_M_S) (the admissible range: an RK4 stage of a stiff
/// vehicle transient may carry far larger, unphysical speeds).
///
/// ```
/// use rollout_wear::{rates, ContactSample, TreadParams, TreadState};
/// let p = TreadParams::reference_main();
/// let s = TreadState::initial(288.15);
/// let c = ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15);
/// let d = rates(&p, &s, &c);
/// // Friction power |Fx·Vsx| = 0.39·19,000·2.5 = 18.5 kW.
/// assert!((d.friction_work_j - 18_525.0).abs() < 1e-6);
/// assert!(d.worn_volume_m3 > 0.0 && d.surface_temp_k > 0.0);
/// ```
pub fn rates(p: &TreadParams, s: &TreadState, c: &ContactSample) -> TreadState {
    evaluate(p, s, c).derivative
}

/// Heat partition into the tire (Jaeger/Blok, docs/model.md §10):
/// η = 1/(1 + (e_runway/e_tire)·sqrt(r)), r = t_tire/t_runway = (1 + ε)/(1 − λ + ε),
/// ε = 1/R_lock, λ clamped to [−1, 1]. At λ = 0 (equal contact times) η = e_t/(e_t + e_r).
#[inline]
pub fn heat_partition(p: &TreadParams, slip_ratio: f64) -> f64 {
    Partition::new(p).at(slip_ratio)
}

/// The heat partition's parameter-only quantities: ε and the squared effusivity ratio
/// (runway over rubber).
#[derive(Clone, Copy, Debug)]
struct Partition {
    eps: f64,
    effusivity_ratio_sq: f64,
}

impl Partition {
    #[inline]
    fn new(p: &TreadParams) -> Self {
        Self {
            eps: 1.0 / p.locked_contact_time_ratio,
            effusivity_ratio_sq: p.runway_conductivity_w_mk
                * p.runway_density_kg_m3
                * p.runway_specific_heat_j_kgk
                / (p.rubber_conductivity_w_mk * p.rubber_volumetric_heat_j_m3k()),
        }
    }

    /// [`heat_partition`] at slip ratio `slip_ratio`.
    #[inline]
    fn at(&self, slip_ratio: f64) -> f64 {
        let lambda = slip_ratio.clamp(-1.0, 1.0);
        let ratio = (1.0 + self.eps) / (1.0 - lambda + self.eps);
        // (e_r/e_t)·sqrt(r) with a single square root.
        1.0 / (1.0 + (self.effusivity_ratio_sq * ratio).sqrt())
    }
}

/// Target heated fraction φ*(λ) = (1 − λ)^n for λ ∈ [0, 1], 1 for driving slip \[-\].
///
/// The exponents with an exact form in square roots (n = 1/4, 1/2, 1; the default is 1/4) are
/// evaluated that way, within an ulp or two of `powf` and several times cheaper.
#[inline]
pub fn heated_fraction_target(p: &TreadParams, slip_ratio: f64) -> f64 {
    pow_nonneg(1.0 - slip_ratio.clamp(0.0, 1.0), p.heated_area_exponent)
}

/// x^n for x ≥ 0: square roots for n = 1/4 and 1/2, x itself for n = 1, `powf` otherwise.
// Exact comparisons on purpose: only these exponents have the exact cheaper forms.
#[allow(clippy::float_cmp)]
#[inline]
fn pow_nonneg(x: f64, n: f64) -> f64 {
    if n == 0.25 {
        x.sqrt().sqrt()
    } else if n == 0.5 {
        x.sqrt()
    } else if n == 1.0 {
        x
    } else {
        x.powf(n)
    }
}

/// Heated area A_h = A_p + (A_band − A_p)·φ for the state's heated fraction \[m²\].
pub fn heated_area_m2(p: &TreadParams, s: &TreadState) -> f64 {
    let a_p = p.reference_patch_area_m2();
    a_p + (p.band_area_m2() - a_p) * s.heated_fraction.clamp(0.0, 1.0)
}

/// Heated-layer depth d(t) = (1/(d0² + c_d²·κ·t) + 1/d_max²)^(−1/2) \[m\]: the sqrt(κt) law,
/// regularised at t = 0 by d0 and saturating at d_max = half the bulk tread thickness.
pub fn heated_depth_m(p: &TreadParams, s: &TreadState) -> f64 {
    depth_and_rate(p, s.contact_time_s, 0.0).0
}

/// Depth and its time derivative for a contact-time rate `tau_rate`.
#[inline]
fn depth_and_rate(p: &TreadParams, contact_time_s: f64, tau_rate: f64) -> (f64, f64) {
    DepthLaw::new(p).at(contact_time_s, tau_rate)
}

/// The depth law's parameter-only quantities: d0², c_d²·κ and 1/d_max².
#[derive(Clone, Copy, Debug)]
struct DepthLaw {
    d0_sq: f64,
    cd2k: f64,
    inv_dmax_sq: f64,
}

impl DepthLaw {
    #[inline]
    fn new(p: &TreadParams) -> Self {
        let dmax = p.max_heated_depth_m();
        let d0 = p.initial_heated_depth_m;
        Self {
            d0_sq: d0 * d0,
            cd2k: p.heated_depth_factor * p.heated_depth_factor * p.rubber_diffusivity_m2_s(),
            inv_dmax_sq: 1.0 / (dmax * dmax),
        }
    }

    /// Depth and its time derivative at contact time `contact_time_s` for a contact-time rate
    /// `tau_rate`.
    #[inline]
    fn at(&self, contact_time_s: f64, tau_rate: f64) -> (f64, f64) {
        let u = self.d0_sq + self.cd2k * contact_time_s.max(0.0);
        let d = 1.0 / (1.0 / u + self.inv_dmax_sq).sqrt();
        let d_rate = 0.5 * d * d * d * self.cd2k * tau_rate / (u * u);
        (d, d_rate)
    }
}

/// Heat capacity of the heated surface layer ρ·c·A_h·d \[J/K\].
pub fn surface_heat_capacity_j_k(p: &TreadParams, s: &TreadState) -> f64 {
    p.rubber_volumetric_heat_j_m3k() * heated_area_m2(p, s) * heated_depth_m(p, s)
}

/// Heat stored in the tread, C_b·T_b + C_s·(T_s − T_b) \[J\] (relative to 0 K). Its change
/// equals `heat_into_tire_j − convected_heat_j − ablated_heat_j` (energy bookkeeping).
pub fn stored_heat_j(p: &TreadParams, s: &TreadState) -> f64 {
    p.bulk_heat_capacity_j_k() * s.bulk_temp_k
        + surface_heat_capacity_j_k(p, s) * (s.surface_temp_k - s.bulk_temp_k)
}

/// Archard wear rate dV/dt = k_w·Fn·|V_slip|/H(T) \[m³/s\] at surface temperature
/// `temperature_k` (docs/model.md §10).
pub fn archard_wear_rate_m3_s(
    p: &TreadParams,
    load_n: f64,
    slip_speed_m_s: f64,
    temperature_k: f64,
) -> f64 {
    p.wear_coefficient * load_n.max(0.0) * slip_speed_m_s.abs() / p.hardness_pa(temperature_k)
}

/// Locked-wheel weight: smoothstep from 0 at λ_lock − w/2 to 1 at λ_lock + w/2 \[-\].
#[inline]
pub fn lock_weight(p: &TreadParams, slip_ratio: f64) -> f64 {
    smoothstep((slip_ratio - (p.lock_slip_ratio - p.lock_blend_width / 2.0)) / p.lock_blend_width)
}

/// x·x·(3 − 2x) of x clamped to [0, 1].
#[inline]
fn smoothstep(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    x * x * (3.0 - 2.0 * x)
}

/// Full evaluation of the model for one (state, sample); see the crate docs for the equations.
///
/// Inlined, so a caller that reads only some of the outputs (the derivative inside an
/// integrator) does not pay for the others (the footprint length, the heat flux, …). A caller
/// evaluating the same parameters many times should make a [`TreadKernel`] once: the same
/// result, bit for bit, without recomputing the quantities of the parameters alone.
#[inline]
pub fn evaluate(p: &TreadParams, s: &TreadState, c: &ContactSample) -> TreadEvaluation {
    TreadKernel::new(p).evaluate(s, c)
}

/// The tread model of one parameter set with every quantity that depends on the parameters
/// alone computed once (areas, heat capacities, the effusivity ratio, the depth law's
/// constants): [`TreadKernel::evaluate`] is [`evaluate`], bit for bit — the same operations
/// in the same order, only the parameter-only ones hoisted.
///
/// ```
/// use rollout_wear::{evaluate, ContactSample, TreadKernel, TreadParams, TreadState};
/// let p = TreadParams::reference_main();
/// let s = TreadState::initial(288.15);
/// let c = ContactSample::braking(19_000.0, 50.0, 0.05, 0.39, 288.15);
/// assert_eq!(TreadKernel::new(&p).evaluate(&s, &c), evaluate(&p, &s, &c));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct TreadKernel<'a> {
    p: &'a TreadParams,
    partition: Partition,
    depth: DepthLaw,
    a_p: f64,
    a_band: f64,
    circumference: f64,
    rc: f64,
    c_b: f64,
    /// λ_lock − w/2.
    lock_start: f64,
    /// 2.3·sqrt(w·d) of the footprint.
    area_factor_root_wd: f64,
}

impl<'a> TreadKernel<'a> {
    /// The kernel of parameters `p`.
    #[inline]
    pub fn new(p: &'a TreadParams) -> Self {
        Self {
            p,
            partition: Partition::new(p),
            depth: DepthLaw::new(p),
            a_p: p.reference_patch_area_m2(),
            a_band: p.band_area_m2(),
            circumference: p.circumference_m(),
            rc: p.rubber_volumetric_heat_j_m3k(),
            c_b: p.bulk_heat_capacity_j_k(),
            lock_start: p.lock_slip_ratio - p.lock_blend_width / 2.0,
            area_factor_root_wd: crate::patch::AREA_FACTOR
                * (p.section_width_m * p.outside_diameter_m).sqrt(),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &'a TreadParams {
        self.p
    }

    /// Full evaluation of the model for one (state, sample): [`evaluate`].
    #[inline]
    pub fn evaluate(&self, s: &TreadState, c: &ContactSample) -> TreadEvaluation {
        let p = self.p;
        let load = c.load_n.max(0.0);
        let in_contact = if load > 0.0 { 1.0 } else { 0.0 };
        let patch = ContactPatch::from_sample_with(p, self.area_factor_root_wd, c);
        // Admissible kinematics (see `MAX_SPEED_M_S`): keeps every rate bounded on the
        // unphysical samples an RK4 stage of a stiff vehicle transient can produce.
        let rolling_speed = c.rolling_speed_m_s.clamp(-MAX_SPEED_M_S, MAX_SPEED_M_S);
        let vsx = c.slip_velocity_x_m_s.clamp(-MAX_SPEED_M_S, MAX_SPEED_M_S);
        let vsy = c.slip_velocity_y_m_s.clamp(-MAX_SPEED_M_S, MAX_SPEED_M_S);

        // Heat generation and partition.
        let friction_power_w = (c.force_x_n * vsx).abs() + (c.force_y_n * vsy).abs();
        let partition = self.partition.at(c.slip_ratio);
        let heat_in = partition * friction_power_w;

        // Heated area: relaxes toward φ*(λ) over one tread circumference of rolled ground.
        // The area is a function of the clamped fraction, so its rate is the fraction's rate
        // only inside [0, 1]: outside (an RK4 overshoot) the fraction relaxes back while the
        // area, and the heat the released-area term hands to the bulk, stay put.
        let (a_p, a_band) = (self.a_p, self.a_band);
        let phi = s.heated_fraction.clamp(0.0, 1.0);
        let area = a_p + (a_band - a_p) * phi;
        let phi_rate = in_contact
            * (heated_fraction_target(p, c.slip_ratio) - s.heated_fraction)
            * rolling_speed.abs()
            / self.circumference;
        let area_rate = if (0.0..=1.0).contains(&s.heated_fraction) {
            (a_band - a_p) * phi_rate
        } else {
            0.0
        };

        // Heated layer: depth grows with the contact time.
        let tau_rate = in_contact;
        let (depth, depth_rate) = self.depth.at(s.contact_time_s, tau_rate);
        let rc = self.rc;
        let c_s = rc * area * depth;
        let c_s_rate = rc * (area_rate * depth + area * depth_rate);
        let c_b = self.c_b;

        // Wear.
        // Physical slip speeds cannot overflow the square; hypot is several times slower.
        let slip_speed = (vsx * vsx + vsy * vsy).sqrt() * in_contact;
        let shore_a = p.shore_a(s.surface_temp_k.min(p.decomposition_temp_k));
        let hardness_pa = crate::params::gent_modulus_pa(shore_a);
        let wear_rate = p.wear_coefficient * load * slip_speed / hardness_pa;
        let w_lock = smoothstep((c.slip_ratio - self.lock_start) / p.lock_blend_width);
        let flat_rate = if patch.area_m2 > 0.0 {
            w_lock * wear_rate / patch.area_m2
        } else {
            0.0
        };

        // Two-node network.
        let theta = s.surface_temp_k - s.bulk_temp_k;
        let conductance = p.rubber_conductivity_w_mk * area / ((depth + p.tread_thickness_m) / 2.0);
        let h = p.convection_coefficient_w_m2k;
        let q_conv_s = h * area * (s.surface_temp_k - c.ambient_k);
        let q_conv_b = h * (a_band - area) * (s.bulk_temp_k - c.ambient_k);
        // Area given up by a shrinking heated zone hands its excess heat to the bulk.
        let q_release = theta * rc * depth * (-area_rate).max(0.0);
        let q_sb = conductance * theta;
        // Worn-off rubber leaves at the surface temperature: it takes the layer's excess with
        // it.
        let q_ablation = theta * rc * wear_rate;
        let e_s_rate = heat_in - q_conv_s - q_sb - q_release - q_ablation;
        let theta_rate_free = (e_s_rate - theta * c_s_rate) / c_s;
        let bulk_rate = (q_sb + q_release - q_conv_b) / c_b;
        // Decomposition limit: near and at T_dec the heat that would heat the layer further
        // leaves with the pyrolysis products (the layer is pinned at T_dec, never above).
        let q_decomposition = p.decomposition_weight(s.surface_temp_k)
            * (c_s * (bulk_rate + theta_rate_free)).max(0.0);
        let theta_rate = theta_rate_free - q_decomposition / c_s;

        TreadEvaluation {
            derivative: TreadState {
                surface_temp_k: bulk_rate + theta_rate,
                bulk_temp_k: bulk_rate,
                worn_volume_m3: wear_rate,
                flat_spot_depth_m: flat_rate,
                friction_work_j: friction_power_w,
                heat_into_tire_j: heat_in,
                convected_heat_j: q_conv_s + q_conv_b,
                ablated_heat_j: q_ablation + q_decomposition,
                sliding_distance_m: slip_speed,
                contact_time_s: tau_rate,
                heated_fraction: phi_rate,
            },
            patch,
            friction_power_w,
            partition,
            heat_into_tire_w: heat_in,
            heat_flux_w_m2: heat_in / area,
            heated_area_m2: area,
            heated_depth_m: depth,
            convection_w: q_conv_s + q_conv_b,
            shore_a,
            hardness_pa,
            slip_speed_m_s: slip_speed,
            wear_rate_m3_s: wear_rate,
            lock_weight: w_lock,
        }
    }
}
