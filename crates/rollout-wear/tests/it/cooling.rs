//! Cooling after a heat pulse against the analytic solution of the lumped two-node model.

use approx::assert_relative_eq;
use rollout_wear::{ContactSample, TreadModel, TreadParams, TreadState};

use crate::common::AMBIENT_K;

/// Capacities and conductances of the lumped model, written out from docs/wear.md §3 for a
/// frozen heated area and depth (the wheel is off the ground, so neither changes).
struct Network {
    c_s: f64,
    c_b: f64,
    g: f64,
    g_s: f64,
    g_b: f64,
}

fn network(p: &TreadParams, s: &TreadState) -> Network {
    let rc = p.rubber_density_kg_m3 * p.rubber_specific_heat_j_kgk;
    let kappa = p.rubber_conductivity_w_mk / rc;
    let band = std::f64::consts::PI * p.outside_diameter_m * p.tread_width_m;
    let patch = p.rated_load_n / p.inflation_pressure_pa;
    let area = patch + (band - patch) * s.heated_fraction;
    let d0 = p.initial_heated_depth_m;
    let dmax = p.tread_thickness_m / 2.0;
    let u = d0 * d0 + p.heated_depth_factor.powi(2) * kappa * s.contact_time_s;
    let depth = (1.0 / u + 1.0 / (dmax * dmax)).powf(-0.5);
    let h = p.convection_coefficient_w_m2k;
    Network {
        c_s: rc * area * depth,
        c_b: rc * band * p.tread_thickness_m,
        g: p.rubber_conductivity_w_mk * area / ((depth + p.tread_thickness_m) / 2.0),
        g_s: h * area,
        g_b: h * (band - area),
    }
}

/// System matrix of the excess temperatures (y_s, y_b).
fn matrix(n: &Network) -> [[f64; 2]; 2] {
    // y_b' = [G·(y_s − y_b) − g_b·y_b]/C_b.
    let yb_row = [n.g / n.c_b, -(n.g + n.g_b) / n.c_b];
    // θ' = [−G·(y_s − y_b) − g_s·y_s]/C_s, and y_s' = y_b' + θ'.
    let th_row = [-(n.g + n.g_s) / n.c_s, n.g / n.c_s];
    [
        [yb_row[0] + th_row[0], yb_row[1] + th_row[1]],
        [yb_row[0], yb_row[1]],
    ]
}

/// exp(M·t)·x0 for the 2×2 system in excess temperatures over ambient (y_s, y_b):
/// C_s·(y_s − y_b)' = −G·(y_s − y_b) − g_s·y_s, C_b·y_b' = G·(y_s − y_b) − g_b·y_b.
/// Closed form exp(Mt) = e^{mt}·(cosh(qt)·I + sinh(qt)/q·(M − m·I)), m = tr/2, q² = m² − det.
fn analytic(n: &Network, y0: [f64; 2], t: f64) -> [f64; 2] {
    let m = matrix(n);
    let half_tr = (m[0][0] + m[1][1]) / 2.0;
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let q = (half_tr * half_tr - det).sqrt();
    let (ch, sh) = ((q * t).cosh(), (q * t).sinh() / q);
    let e = (half_tr * t).exp();
    let a = [
        [ch + sh * (m[0][0] - half_tr), sh * m[0][1]],
        [sh * m[1][0], ch + sh * (m[1][1] - half_tr)],
    ];
    [
        e * (a[0][0] * y0[0] + a[0][1] * y0[1]),
        e * (a[1][0] * y0[0] + a[1][1] * y0[1]),
    ]
}

/// Time constants −1/eigenvalue of the 2×2 system, (slow, fast) [s].
fn time_constants(n: &Network) -> (f64, f64) {
    let m = matrix(n);
    let half_tr = (m[0][0] + m[1][1]) / 2.0;
    let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
    let q = (half_tr * half_tr - det).sqrt();
    (-1.0 / (half_tr + q), -1.0 / (half_tr - q))
}

#[test]
fn tread_cools_toward_ambient_with_the_lumped_time_constants() {
    let p = TreadParams::reference_main();
    let mut m = TreadModel::new(p.clone(), AMBIENT_K).unwrap();
    // Heat pulse: 3 s of braking at λ = 0.2, 40 m/s, 19 kN, μ = 0.8.
    let pulse = ContactSample::braking(19_000.0, 40.0, 0.2, 0.8, AMBIENT_K);
    for _ in 0..300 {
        m.advance(&pulse, 0.01).unwrap();
    }
    // Then the wheel leaves the ground: no heat, layer and area frozen.
    let s0 = *m.state();
    assert!(s0.surface_temp_k > s0.bulk_temp_k && s0.bulk_temp_k > AMBIENT_K);
    let n = network(&p, &s0);
    let y0 = [s0.surface_temp_k - AMBIENT_K, s0.bulk_temp_k - AMBIENT_K];
    let off = ContactSample::airborne(AMBIENT_K);
    let mut t = 0.0;
    for target in [0.5, 5.0, 50.0, 300.0] {
        while t < target - 1e-9 {
            m.advance(&off, 0.05).unwrap();
            t += 0.05;
        }
        let y = analytic(&n, y0, t);
        let s = m.state();
        assert_relative_eq!(s.surface_temp_k - AMBIENT_K, y[0], max_relative = 1e-6);
        assert_relative_eq!(s.bulk_temp_k - AMBIENT_K, y[1], max_relative = 1e-6);
    }
    // Slow mode, hand estimate: the thin layer stores little, so the bulk discharges through
    // the layer's conduction path in series with its convection, in parallel with the bare
    // band: τ ≈ C_b/(g_b + G·g_s/(G + g_s)). For a band-wide layer this is
    // ρc·t_tread·(1/h + t_tread/(2k)) ≈ 2.185e6·0.009·(1/150 + 0.009/0.48) ≈ 500 s (Biot ≈ 2.8).
    let quasi_steady = n.c_b / (n.g_b + n.g * n.g_s / (n.g + n.g_s));
    let (slow, fast) = time_constants(&n);
    assert!(
        (slow - quasi_steady).abs() < 0.05 * quasi_steady,
        "slow {slow} s vs {quasi_steady} s"
    );
    assert!(slow > 300.0 && slow < 600.0, "slow time constant {slow} s");
    assert!(fast < 10.0, "fast time constant {fast} s");
}
