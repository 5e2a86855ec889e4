//! Particle filter: agreement with the exact Kalman filter on the linear-Gaussian model,
//! convergence and calibrated bands on synthetic truths with noisy tread-depth checks.

use approx::assert_relative_eq;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use rollout_phm::{
    rul_band_coverage, CheckMeasurement, CoverageConfig, FilterParams, ParticleFilter, PhmError,
    TreadGauge, DEFAULT_BAND_LEVELS,
};

const CM3: f64 = 1e-6;

fn params(particles: usize) -> FilterParams {
    FilterParams {
        particles,
        critical_volume_m3: TreadGauge::reference_main().critical_volume_m3(),
        initial_worn_mean_m3: 30.0 * CM3,
        initial_worn_std_dev_m3: 5.0 * CM3,
        rate_mean_m3: 4.0 * CM3,
        rate_std_dev_m3: 1.0 * CM3,
        landing_std_dev_m3: 1.0 * CM3,
        rate_drift_std_dev_m3: 0.01 * CM3,
        resample_threshold: 0.5,
        rul_horizon_landings: 100_000,
        kernel_bandwidth: 0.1,
        gauge: TreadGauge::reference_main(),
    }
}

/// Depth-gauge noise, m (0.1 mm): ≈ 19.3 cm³ of worn volume on the main tire.
const DEPTH_NOISE_M: f64 = 1e-4;

/// A synthetic tire: (V, r) drawn from the filter's prior, then per landing
/// V += r + σ_w·z, r += σ_r·z' (the filter's process model, written out independently).
struct Truth {
    worn: Vec<f64>, // worn volume after each landing (index 0 = start)
    rate: Vec<f64>,
    removal: usize, // first landing with worn ≥ critical
}

fn truth(p: &FilterParams, rng: &mut ChaCha8Rng) -> Truth {
    let z = |rng: &mut ChaCha8Rng| -> f64 { rng.sample(StandardNormal) };
    let mut v = p.initial_worn_mean_m3 + p.initial_worn_std_dev_m3 * z(rng);
    let mut r = p.rate_mean_m3 + p.rate_std_dev_m3 * z(rng);
    let (mut worn, mut rate) = (vec![v], vec![r]);
    while v < p.critical_volume_m3 && worn.len() < 100_000 {
        v += r + p.landing_std_dev_m3 * z(rng);
        r += p.rate_drift_std_dev_m3 * z(rng);
        worn.push(v);
        rate.push(r);
    }
    Truth {
        removal: worn.len() - 1,
        worn,
        rate,
    }
}

/// A depth-gauge reading of a worn volume: d = d_new − V/A + noise.
fn reading(v: f64, rng: &mut ChaCha8Rng) -> CheckMeasurement {
    let g = TreadGauge::reference_main();
    let noise: f64 = rng.sample(StandardNormal);
    CheckMeasurement::TreadDepth {
        depth_m: g.new_depth_m - v / g.band_area_m2 + DEPTH_NOISE_M * noise,
        std_dev_m: DEPTH_NOISE_M,
    }
}

/// Exact Kalman filter of x = (V, r): x' = F·x + (w, u), F = [[1, 1], [0, 1]],
/// Q = diag(σ_w², σ_r²); z = V + ε, R = σ_z².
struct Kalman {
    x: [f64; 2],
    p: [[f64; 2]; 2],
}
impl Kalman {
    fn new(fp: &FilterParams) -> Self {
        Self {
            x: [fp.initial_worn_mean_m3, fp.rate_mean_m3],
            p: [
                [fp.initial_worn_std_dev_m3.powi(2), 0.0],
                [0.0, fp.rate_std_dev_m3.powi(2)],
            ],
        }
    }
    fn predict(&mut self, fp: &FilterParams, landings: usize) {
        for _ in 0..landings {
            let [[a, b], [_, d]] = self.p;
            self.x = [self.x[0] + self.x[1], self.x[1]];
            // F·P·Fᵀ: [[a + 2b + d, b + d], [b + d, d]] + Q.
            self.p = [
                [a + 2.0 * b + d + fp.landing_std_dev_m3.powi(2), b + d],
                [b + d, d + fp.rate_drift_std_dev_m3.powi(2)],
            ];
        }
    }
    fn update(&mut self, z: f64, sigma: f64) {
        let [[a, b], [_, d]] = self.p;
        let s = a + sigma * sigma;
        let (k0, k1) = (a / s, b / s);
        let innovation = z - self.x[0];
        self.x = [self.x[0] + k0 * innovation, self.x[1] + k1 * innovation];
        self.p = [
            [(1.0 - k0) * a, (1.0 - k0) * b],
            [(1.0 - k0) * b, d - k1 * b],
        ];
    }
}

#[test]
fn particle_filter_matches_the_exact_kalman_filter() {
    let fp = params(8000);
    let mut rng = ChaCha8Rng::seed_from_u64(11);
    let t = truth(&fp, &mut rng);
    let mut pf = ParticleFilter::new(fp, 3).unwrap();
    let mut kf = Kalman::new(&fp);
    let sigma_z = fp.gauge.band_area_m2 * DEPTH_NOISE_M;
    for check in 1..=8 {
        let landing = 15 * check;
        pf.advance(15);
        kf.predict(&fp, 15);
        let m = reading(t.worn[landing], &mut rng);
        let CheckMeasurement::TreadDepth { depth_m, .. } = m else {
            unreachable!()
        };
        pf.update(&m).unwrap();
        kf.update(fp.gauge.worn_volume_m3(depth_m), sigma_z);
        let e = pf.estimate();
        let (sv, sr) = (kf.p[0][0].sqrt(), kf.p[1][1].sqrt());
        // Posterior means within a quarter of the exact posterior std (Monte Carlo error of
        // ≈ σ/√N_eff with N_eff in the thousands), stds within 15 %.
        assert!(
            (e.worn_mean_m3 - kf.x[0]).abs() < 0.25 * sv,
            "check {check}: V {} vs {} ± {sv}",
            e.worn_mean_m3,
            kf.x[0]
        );
        assert!(
            (e.rate_mean_m3 - kf.x[1]).abs() < 0.25 * sr,
            "check {check}: r {} vs {} ± {sr}",
            e.rate_mean_m3,
            kf.x[1]
        );
        assert_relative_eq!(e.worn_std_dev_m3, sv, max_relative = 0.15);
        assert_relative_eq!(e.rate_std_dev_m3, sr, max_relative = 0.15);
        assert_eq!(e.landings, landing as u64);
    }
}

#[test]
fn rate_estimate_converges_and_bands_cover_the_truth() {
    let fp = params(1000);
    let trials = 400;
    let (checks, every, rul_check) = (10, 15, 5);
    let (mut err_first, mut err_last) = (0.0, 0.0);
    let (mut width_first, mut width_last) = (0.0, 0.0);
    let (mut rul_width_first, mut rul_width_last) = (0.0, 0.0);
    let (mut rate_covered, mut rul_covered, mut kf_covered) = (0, 0, 0);
    for trial in 0..trials {
        let mut rng = ChaCha8Rng::seed_from_u64(1000 + trial);
        let t = truth(&fp, &mut rng);
        assert!(
            t.removal > checks * every,
            "trial {trial}: removed at {}",
            t.removal
        );
        let mut pf = ParticleFilter::new(fp, trial).unwrap();
        let mut kf = Kalman::new(&fp);
        for check in 1..=checks {
            let landing = check * every;
            let m = reading(t.worn[landing], &mut rng);
            pf.advance(every as u64);
            pf.update(&m).unwrap();
            kf.predict(&fp, every);
            if let CheckMeasurement::TreadDepth { depth_m, std_dev_m } = m {
                kf.update(
                    fp.gauge.worn_volume_m3(depth_m),
                    fp.gauge.band_area_m2 * std_dev_m,
                );
            }
            let e = pf.estimate();
            let true_rate = t.rate[landing];
            let rel_err = (e.rate_mean_m3 - true_rate).abs() / true_rate;
            let width = e.rate_p95_m3 - e.rate_p05_m3;
            if check == 1 || check == rul_check || check == checks {
                let band = pf.rul(7 + trial);
                let rul_width = band.p95 - band.p05;
                if check == 1 {
                    (err_first, width_first, rul_width_first) = (
                        err_first + rel_err,
                        width_first + width,
                        rul_width_first + rul_width,
                    );
                }
                if check == rul_check {
                    let true_rul = (t.removal - landing) as f64;
                    rul_covered += usize::from(band.p05 <= true_rul && true_rul <= band.p95);
                }
                if check == checks {
                    (err_last, width_last, rul_width_last) = (
                        err_last + rel_err,
                        width_last + width,
                        rul_width_last + rul_width,
                    );
                    rate_covered +=
                        usize::from(e.rate_p05_m3 <= true_rate && true_rate <= e.rate_p95_m3);
                    // The exact posterior's 90 % band: mean ± 1.645·σ.
                    kf_covered +=
                        usize::from((kf.x[1] - true_rate).abs() <= 1.645 * kf.p[1][1].sqrt());
                }
            }
        }
    }
    let n = trials as f64;
    let (err_first, err_last) = (err_first / n, err_last / n);
    // Expected final error: rate posterior std ≈ 0.18 cm³ (regression of 10 checks of
    // σ_z ≈ 19 cm³ over 150 landings, plus σ_w/√150 and the drift) ≈ 4.5 % of 4 cm³, i.e. a
    // mean absolute error ≈ 0.8·4.5 % ≈ 3.6 %; after one check it is still prior-dominated (≈ 20 %).
    assert!(
        err_last < 0.06,
        "mean relative rate error after {checks} checks: {err_last}"
    );
    assert!(err_last < 0.4 * err_first, "{err_last} vs {err_first}");
    assert!(
        width_last < 0.4 * width_first,
        "rate band {width_last} vs {width_first}"
    );
    assert!(
        rul_width_last < 0.5 * rul_width_first,
        "RUL band {rul_width_last} vs {rul_width_first}"
    );
    // 90 % bands: coverage ≥ 85 % of the trials. The binomial spread of the coverage
    // of an exactly calibrated band over 400 trials is √(0.9·0.1/400) = 1.5 %; the exact Kalman
    // posterior of the same trials is the reference the particle filter must match.
    assert!(
        rate_covered.abs_diff(kf_covered) as f64 <= 0.02 * n,
        "PF {rate_covered} vs KF {kf_covered} of {trials}"
    );
    assert!(
        rate_covered as f64 >= 0.85 * n,
        "rate covered in {rate_covered}/{trials}"
    );
    assert!(
        rul_covered as f64 >= 0.85 * n,
        "RUL covered in {rul_covered}/{trials}"
    );
}

/// The RUL band's coverage over 400 synthetic tires whose truth follows the filter's own
/// model (prior, landing scatter, gauge noise; written out independently in `truth`): a
/// calibrated Bayesian band contains the truth in its nominal share of the checks. 400 tires
/// of ≈ 6 checks each: the binomial spread of a 90 % coverage over ≈ 2,400 checks is ≈ 0.6 %
/// (more with the correlation of one tire's checks), well inside 85–95 %.
#[test]
fn rul_band_covers_the_truth_at_its_level_over_400_tires() {
    let mut fp = params(500);
    // A shorter life (≈ 75 landings of 4 cm³) keeps the study lean; no rate drift in the truth.
    fp.critical_volume_m3 = 330.0 * CM3;
    fp.rate_drift_std_dev_m3 = 0.0;
    let histories: Vec<Vec<f64>> = (0..400)
        .map(|i| {
            let mut rng = ChaCha8Rng::seed_from_u64(50_000 + i);
            truth(&fp, &mut rng).worn[1..].to_vec()
        })
        .collect();
    let config = CoverageConfig {
        checks_every: 10,
        gauge_std_dev_m: DEPTH_NOISE_M,
        levels: DEFAULT_BAND_LEVELS.to_vec(),
        seed: 3,
    };
    let tally = rul_band_coverage(&histories, &fp, &config).unwrap();
    assert_eq!(tally.tires, 400);
    assert!(tally.checks > 1500, "{} checks", tally.checks);
    let levels = tally.levels();
    eprintln!("{} checks: {levels:?}", tally.checks);
    let at = |l: f64| levels.iter().find(|c| (c.level - l).abs() < 1e-12).unwrap();
    let c90 = at(0.9).coverage;
    assert!(
        (0.85..=0.95).contains(&c90),
        "90 % band coverage {c90}: {levels:#?}"
    );
    let c50 = at(0.5).coverage;
    assert!(
        (0.40..=0.60).contains(&c50),
        "50 % band coverage {c50}: {levels:#?}"
    );
    // Wider bands cover more and are wider.
    for w in levels.windows(2) {
        assert!(
            w[1].coverage >= w[0].coverage && w[1].mean_width_landings > w[0].mean_width_landings
        );
    }
}

#[test]
fn filter_is_deterministic_and_depth_equals_volume_measurement() {
    let fp = params(500);
    let g = fp.gauge;
    let run = |depth: bool| {
        let mut pf = ParticleFilter::new(fp, 42).unwrap();
        pf.advance(40);
        let d = 5.0e-3;
        let m = if depth {
            CheckMeasurement::TreadDepth {
                depth_m: d,
                std_dev_m: 1e-4,
            }
        } else {
            CheckMeasurement::WornVolume {
                worn_m3: g.band_area_m2 * (g.new_depth_m - d),
                std_dev_m3: g.band_area_m2 * 1e-4,
            }
        };
        pf.update(&m).unwrap();
        (pf.estimate(), pf.rul(9))
    };
    let (a, b, c) = (run(true), run(true), run(false));
    assert_eq!(a, b);
    assert_relative_eq!(a.0.rate_mean_m3, c.0.rate_mean_m3, max_relative = 1e-9);
    // The check says 0.193 m²·1.5 mm ≈ 290 cm³ after 40 landings: far above the prior
    // 30 + 40·4 = 190 cm³, so the rate estimate moves up toward (290 − 30)/40 = 6.5 cm³.
    assert!(a.0.rate_mean_m3 > 5.0 * CM3, "{}", a.0.rate_mean_m3);
}

#[test]
fn bad_filter_input_is_rejected() {
    let mut p = params(1);
    assert!(matches!(
        ParticleFilter::new(p, 0),
        Err(PhmError::OutOfRange {
            name: "particles",
            ..
        })
    ));
    p = params(100);
    p.critical_volume_m3 = 0.0;
    assert!(matches!(
        ParticleFilter::new(p, 0),
        Err(PhmError::NonPositiveCriticalVolume { .. })
    ));
    p = params(100);
    p.rate_mean_m3 = -1e-6;
    assert!(matches!(
        ParticleFilter::new(p, 0),
        Err(PhmError::NotPositive {
            name: "rate_mean_m3",
            ..
        })
    ));
    p = params(100);
    p.landing_std_dev_m3 = f64::NAN;
    assert!(matches!(
        ParticleFilter::new(p, 0),
        Err(PhmError::OutOfRange {
            name: "landing_std_dev_m3",
            ..
        })
    ));
    let mut pf = ParticleFilter::new(params(100), 0).unwrap();
    let bad = CheckMeasurement::WornVolume {
        worn_m3: 1e-4,
        std_dev_m3: 0.0,
    };
    assert!(matches!(
        pf.update(&bad),
        Err(PhmError::NotPositive {
            name: "std_dev_m3",
            ..
        })
    ));
    let bad = CheckMeasurement::TreadDepth {
        depth_m: f64::NAN,
        std_dev_m: 1e-4,
    };
    assert!(matches!(
        pf.update(&bad),
        Err(PhmError::OutOfRange {
            name: "depth_m",
            ..
        })
    ));
}
