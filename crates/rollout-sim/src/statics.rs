//! Static leg loads of an airframe standing on any number of gear legs (at least three, not on
//! one line).
//!
//! # Model
//!
//! The airframe is rigid and its weight W acts at the CG (the origin of the body axes, loads
//! vertical, the aircraft level). Three legs not on one line carry W statically determinately:
//! vertical force balance and the two moment balances about the CG,
//!
//! ```text
//! Σ Fᵢ = W,   Σ Fᵢ·xᵢ = 0,   Σ Fᵢ·yᵢ = 0,
//! ```
//!
//! have one solution. With more legs the problem is statically indeterminate; the legs are then
//! taken as equally stiff, so that the rigid airframe's plane of deflection makes each load a
//! linear function of the attachment position, Fᵢ = a + b·xᵢ + c·yᵢ \[E\], and the three balances
//! fix (a, b, c) (with three legs this is the determinate solution again).
//!
//! When the legs stand at exactly two fore-aft stations, each station laterally balanced
//! (Σ yᵢ = 0 over the station: the tricycle, twin-wheel main legs), the solution is the lever
//! rule: station s carries W·(−x_o)/(x_s − x_o), x_o the other station, shared equally by its
//! legs — written out that way, it is the hand computation exactly.

use thiserror::Error;

/// Relative size of the determinant of the balance equations below which the legs count as on
/// one line (no lateral or no fore-aft support), \[-\] \[E\].
const COLLINEAR_TOLERANCE: f64 = 1e-9;

/// Why a set of gear legs cannot carry the airframe at rest.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum StaticsError {
    /// Fewer than three legs.
    #[error("{count} gear legs cannot stand: at least three are needed")]
    TooFewLegs {
        /// How many legs there are.
        count: usize,
    },
    /// The legs stand on one line.
    #[error("the gear legs stand on one line: the airframe would tip over")]
    Collinear,
    /// A leg would have to pull the airframe down: the CG is outside the legs' support.
    #[error("leg {leg} would carry {load_n} N at rest: the CG is outside the legs' support")]
    LegPulls {
        /// Position of the leg in the list.
        leg: usize,
        /// The load it would carry, N (≤ 0).
        load_n: f64,
    },
}

/// The static load on each leg, N, in the order of `positions_xy_m` (body x forward, y right,
/// relative to the CG, m), for the weight `weight_n` (module docs).
///
/// Errors: fewer than three legs, legs on one line, or a leg that would have to pull (the CG
/// outside the legs' support polygon).
///
/// ```
/// use rollout_sim::static_leg_loads_n;
/// // a tricycle: nose 4 m ahead, mains 1 m behind at ±1.5 m; lever rule W·1/5 on the nose
/// let f = static_leg_loads_n(1000.0, &[[4.0, 0.0], [-1.0, -1.5], [-1.0, 1.5]]).unwrap();
/// assert!((f[0] - 200.0).abs() < 1e-9 && (f[1] - 400.0).abs() < 1e-9);
/// ```
pub fn static_leg_loads_n(
    weight_n: f64,
    positions_xy_m: &[[f64; 2]],
) -> Result<Vec<f64>, StaticsError> {
    let count = positions_xy_m.len();
    if count < 3 {
        return Err(StaticsError::TooFewLegs { count });
    }
    let loads = match two_stations(positions_xy_m) {
        Some((x_a, x_b)) => lever_rule(weight_n, positions_xy_m, x_a, x_b),
        None => planar_distribution(weight_n, positions_xy_m)?,
    };
    if let Some(i) = loads.iter().position(|f| f.is_nan() || *f <= 0.0) {
        return Err(StaticsError::LegPulls {
            leg: i,
            load_n: loads[i],
        });
    }
    Ok(loads)
}

/// The two fore-aft stations (x) when every leg is at one of exactly two, each laterally
/// balanced and at least one with legs on both sides. (A station is the legs whose x is the
/// same number: exact comparisons on purpose.)
#[allow(clippy::float_cmp)]
fn two_stations(p: &[[f64; 2]]) -> Option<(f64, f64)> {
    let x_a = p[0][0];
    let x_b = p.iter().map(|q| q[0]).find(|&x| x != x_a)?;
    if !p.iter().all(|q| q[0] == x_a || q[0] == x_b) {
        return None;
    }
    let lateral_sum = |x: f64| p.iter().filter(|q| q[0] == x).map(|q| q[1]).sum::<f64>();
    let spread = p.iter().any(|q| q[1] != 0.0);
    (spread && lateral_sum(x_a) == 0.0 && lateral_sum(x_b) == 0.0).then_some((x_a, x_b))
}

/// Lever rule over two laterally balanced stations.
#[allow(clippy::float_cmp)]
fn lever_rule(weight_n: f64, p: &[[f64; 2]], x_a: f64, x_b: f64) -> Vec<f64> {
    let count = |x: f64| p.iter().filter(|q| q[0] == x).count() as f64;
    let station = |x_s: f64, x_o: f64| weight_n * -x_o / (x_s - x_o) / count(x_s);
    let (f_a, f_b) = (station(x_a, x_b), station(x_b, x_a));
    p.iter()
        .map(|q| if q[0] == x_a { f_a } else { f_b })
        .collect()
}

/// Fᵢ = a + b·xᵢ + c·yᵢ from the three balances (Cramer's rule on the 3×3 system).
fn planar_distribution(weight_n: f64, p: &[[f64; 2]]) -> Result<Vec<f64>, StaticsError> {
    let (mut sx, mut sy, mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for &[x, y] in p {
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        syy += y * y;
    }
    let n = p.len() as f64;
    // Σ(a + b·x + c·y)·[1, x, y] = [W, 0, 0]
    let m = [[n, sx, sy], [sx, sxx, sxy], [sy, sxy, syy]];
    let det = det3(m);
    let scale = n * sxx * syy;
    if det.is_nan() || det.abs() <= COLLINEAR_TOLERANCE * scale {
        return Err(StaticsError::Collinear);
    }
    let column = |k: usize| {
        let mut mk = m;
        for (row, rhs) in mk.iter_mut().zip([weight_n, 0.0, 0.0]) {
            row[k] = rhs;
        }
        det3(mk) / det
    };
    let (a, b, c) = (column(0), column(1), column(2));
    Ok(p.iter().map(|&[x, y]| a + b * x + c * y).collect())
}

fn det3(m: [[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

#[cfg(test)]
mod tests {
    use super::*;

    const W: f64 = 44_482.0;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs()
    }

    /// Three legs not symmetric: the determinate solution by hand. Nose A(4, 0), mains
    /// B(−1, −2), C(−1, 3): Σ Fx = 0 gives 4A = B + C, with A + B + C = W: A = W/5;
    /// Σ Fy = 0 gives 2B = 3C, B + C = 4W/5: C = 0.32·W, B = 0.48·W.
    #[test]
    fn three_asymmetric_legs_are_statically_determinate() {
        let f = static_leg_loads_n(W, &[[4.0, 0.0], [-1.0, -2.0], [-1.0, 3.0]]).unwrap();
        assert!(close(f[0], 0.2 * W, 1e-12), "{f:?}");
        assert!(close(f[1], 0.48 * W, 1e-12), "{f:?}");
        assert!(close(f[2], 0.32 * W, 1e-12), "{f:?}");
    }

    /// Four legs, indeterminate: whatever the distribution, it must balance the weight and
    /// have no moment about the CG; with equal stiffness a leg pair symmetric about the x
    /// axis shares equally. Nose (4, 0), tail wheel (−6, 0), mains (−1, ±2):
    /// F = a + b·x (c = 0 by symmetry); 4a − 4b = W (Σx = −4), −4a + 54b = 0 (Σx² = 54):
    /// b = 4a/54, a·(4 − 16/54) = W.
    #[test]
    fn four_legs_balance_the_weight_without_moment() {
        let p = [[4.0, 0.0], [-6.0, 0.0], [-1.0, -2.0], [-1.0, 2.0]];
        let f = static_leg_loads_n(W, &p).unwrap();
        let a = W / (4.0 - 16.0 / 54.0);
        let b = 4.0 * a / 54.0;
        for (fi, [x, _]) in f.iter().zip(p) {
            assert!(close(*fi, a + b * x, 1e-12), "{f:?}");
        }
        let sum: f64 = f.iter().sum();
        let mx: f64 = f.iter().zip(p).map(|(fi, q)| fi * q[0]).sum();
        let my: f64 = f.iter().zip(p).map(|(fi, q)| fi * q[1]).sum();
        assert!(close(sum, W, 1e-12) && mx.abs() < 1e-9 * W && my.abs() < 1e-9 * W);
    }

    #[test]
    fn legs_on_one_line_or_too_few_are_rejected() {
        let line = static_leg_loads_n(W, &[[4.0, 0.0], [-1.0, 0.0], [-2.0, 0.0]]);
        assert!(matches!(line, Err(StaticsError::Collinear)));
        let two = static_leg_loads_n(W, &[[4.0, 0.0], [-1.0, 0.0]]);
        assert!(matches!(two, Err(StaticsError::TooFewLegs { count: 2 })));
    }

    /// The CG behind the main legs: the nose leg would have to pull down.
    #[test]
    fn cg_outside_the_support_is_rejected() {
        let r = static_leg_loads_n(W, &[[4.0, 0.0], [1.0, -2.0], [1.0, 2.0]]);
        assert!(matches!(r, Err(StaticsError::LegPulls { leg: 0, .. })));
    }
}
