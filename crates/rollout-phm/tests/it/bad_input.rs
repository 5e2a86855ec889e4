//! Bad input gives typed errors carrying the offending data.

use rollout_phm::{
    ConditionShare, ConditionWear, InitialWorn, LandingCondition, LandingMix, LandingRecord,
    LifeModel, MonteCarloConfig, PhmError, PhmModel, PhmParams, RunwayCondition, TireChannel,
    WearDistribution,
};

fn cs(condition: LandingCondition, share: f64) -> ConditionShare {
    ConditionShare { condition, share }
}

fn constant_table() -> Vec<ConditionWear> {
    LandingMix::c7_default()
        .shares
        .iter()
        .map(|s| ConditionWear {
            condition: s.condition,
            wear: WearDistribution::Constant { wear_m3: 4e-6 },
        })
        .collect()
}

#[test]
fn shares_must_sum_to_one_within_1e_9() {
    let r = LandingMix::new(vec![
        cs(LandingCondition::DRY_CALM, 0.6),
        cs(LandingCondition::WET_CALM, 0.3),
    ]);
    assert!(
        matches!(r, Err(PhmError::SharesDoNotSumToOne { sum, tolerance }) if (sum - 0.9).abs() < 1e-12 && tolerance.to_bits() == 1e-9_f64.to_bits())
    );
    let over = LandingMix::new(vec![
        cs(LandingCondition::DRY_CALM, 0.5),
        cs(LandingCondition::WET_CALM, 0.5 + 2e-9),
    ]);
    assert!(matches!(over, Err(PhmError::SharesDoNotSumToOne { .. })));
    let within = LandingMix::new(vec![
        cs(LandingCondition::DRY_CALM, 0.5),
        cs(LandingCondition::WET_CALM, 0.5 + 5e-10),
    ]);
    assert!(within.is_ok());
    assert!(matches!(LandingMix::new(vec![]), Err(PhmError::EmptyMix)));
}

#[test]
fn negative_or_nan_shares_are_rejected_with_their_condition() {
    let r = LandingMix::new(vec![
        cs(LandingCondition::DRY_CALM, 1.2),
        cs(LandingCondition::WET_BUMP, -0.2),
    ]);
    assert!(
        matches!(&r, Err(PhmError::NegativeShare { condition, share }) if condition == "wet-bump" && share.to_bits() == (-0.2_f64).to_bits())
    );
    let nan = LandingMix::new(vec![cs(LandingCondition::DRY_CALM, f64::NAN)]);
    assert!(matches!(nan, Err(PhmError::NegativeShare { .. })));
    let dup = LandingMix::new(vec![
        cs(LandingCondition::DRY_CALM, 0.5),
        cs(LandingCondition::DRY_CALM, 0.5),
    ]);
    assert!(
        matches!(&dup, Err(PhmError::DuplicateCondition { condition, .. }) if condition == "dry-calm")
    );
}

#[test]
fn unknown_condition_names_are_rejected_and_known_ones_round_trip() {
    for bad in [
        "dry-foggy",
        "icy-calm",
        "dry",
        "",
        "dry-calm-steering",
        "DRY-CALM",
        "dry-calm-steering-failure-x",
    ] {
        let r = bad.parse::<LandingCondition>();
        assert!(
            matches!(&r, Err(PhmError::UnknownCondition { name }) if name == bad),
            "{bad}: {r:?}"
        );
        // The path serde takes for a condition name in a mix file.
        assert!(matches!(
            LandingCondition::try_from(bad.to_owned()),
            Err(PhmError::UnknownCondition { .. })
        ));
    }
    let names = [
        "dry-calm",
        "dry-bump",
        "dry-constant",
        "wet-calm",
        "wet-bump",
        "wet-constant",
        "dry-constant-steering-failure",
    ];
    let c7: Vec<String> = LandingMix::c7_default()
        .shares
        .iter()
        .map(|s| s.condition.to_string())
        .collect();
    assert_eq!(c7, names);
    for name in names {
        assert_eq!(name.parse::<LandingCondition>().unwrap().to_string(), name);
    }
}

#[test]
fn critical_volume_must_be_positive_and_finite() {
    for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        let r = LifeModel::new(bad, LandingMix::c7_default(), constant_table());
        assert!(
            matches!(r, Err(PhmError::NonPositiveCriticalVolume { value }) if value.to_bits() == bad.to_bits()),
            "{bad}"
        );
    }
}

#[test]
fn wear_table_problems_are_named() {
    let mut table = constant_table();
    table.retain(|w| w.condition != LandingCondition::WET_BUMP);
    let r = LifeModel::new(1e-3, LandingMix::c7_default(), table);
    assert!(matches!(&r, Err(PhmError::MissingWear { condition }) if condition == "wet-bump"));

    let mut table = constant_table();
    table[2].wear = WearDistribution::Normal {
        mean_m3: 4e-6,
        std_dev_m3: -1e-7,
    };
    let r = LifeModel::new(1e-3, LandingMix::c7_default(), table);
    assert!(
        matches!(&r, Err(PhmError::InvalidWear { condition, field: "std_dev_m3", .. }) if condition == "dry-constant")
    );

    let mut table = constant_table();
    table[0].wear = WearDistribution::Samples { wear_m3: vec![] };
    assert!(matches!(
        LifeModel::new(1e-3, LandingMix::c7_default(), table),
        Err(PhmError::InvalidWear { .. })
    ));

    let mut table = constant_table();
    table.push(table[0].clone());
    assert!(matches!(
        LifeModel::new(1e-3, LandingMix::c7_default(), table),
        Err(PhmError::DuplicateCondition { .. })
    ));

    let zero: Vec<ConditionWear> = constant_table()
        .into_iter()
        .map(|w| ConditionWear {
            wear: WearDistribution::Constant { wear_m3: 0.0 },
            ..w
        })
        .collect();
    assert!(matches!(
        LifeModel::new(1e-3, LandingMix::c7_default(), zero),
        Err(PhmError::NoWear { .. })
    ));
}

#[test]
fn prognosis_arguments_are_checked() {
    let life = LifeModel::new(1e-3, LandingMix::c7_default(), constant_table()).unwrap();
    assert!(matches!(
        life.expected_rul_landings(-1e-6),
        Err(PhmError::OutOfRange {
            name: "worn_m3",
            ..
        })
    ));
    let r = life.monte_carlo(
        InitialWorn::Known { worn_m3: 0.0 },
        &MonteCarloConfig::new(0, 1),
    );
    assert!(matches!(
        r,
        Err(PhmError::OutOfRange {
            name: "samples",
            ..
        })
    ));
    let short = MonteCarloConfig {
        max_landings: 10,
        ..MonteCarloConfig::new(5, 1)
    };
    let r = life.monte_carlo(InitialWorn::Known { worn_m3: 0.0 }, &short);
    assert!(matches!(
        r,
        Err(PhmError::HorizonExceeded {
            sample: 0,
            max_landings: 10
        })
    ));
    // Public fields can be mutated into an invalid state: every prognosis re-validates.
    let mut broken = life.clone();
    broken.critical_volume_m3 = -1.0;
    assert!(matches!(
        broken.expected_rul_landings(0.0),
        Err(PhmError::NonPositiveCriticalVolume { .. })
    ));
}

fn good_record() -> LandingRecord {
    let n = 10;
    LandingRecord {
        runway: RunwayCondition::Dry,
        sample_interval_s: 1e-3,
        ground_speed_m_s: vec![50.0; n],
        tires: vec![TireChannel {
            name: "main-right".into(),
            rolling_radius_m: 0.25,
            wheel_speed_rad_s: vec![190.0; n],
            brake_pressure_pa: vec![1e6; n],
            normal_load_n: vec![18_000.0; n],
            position: None,
        }],
        directional: None,
        outside_air_temperature_c: None,
    }
}

#[test]
fn bad_records_are_rejected_with_channel_and_sample() {
    let model = PhmModel::reference();
    assert!(model.estimate(&good_record()).is_ok());

    let mut r = good_record();
    r.tires[0].normal_load_n.pop();
    assert!(matches!(
        model.estimate(&r),
        Err(PhmError::LengthMismatch {
            channel: "normal_load_n",
            len: 9,
            expected: 10,
            ..
        })
    ));

    let mut r = good_record();
    r.tires[0].wheel_speed_rad_s[4] = f64::NAN;
    assert!(matches!(
        model.estimate(&r),
        Err(PhmError::InvalidSample {
            channel: "wheel_speed_rad_s",
            index: 4,
            ..
        })
    ));

    let mut r = good_record();
    r.ground_speed_m_s[7] = -1.0;
    assert!(
        matches!(&model.estimate(&r), Err(PhmError::InvalidSample { tire, channel: "ground_speed_m_s", index: 7, .. }) if tire == "aircraft")
    );

    let mut r = good_record();
    r.tires[0].brake_pressure_pa.truncate(3);
    assert!(matches!(
        model.estimate(&r),
        Err(PhmError::LengthMismatch {
            channel: "brake_pressure_pa",
            ..
        })
    ));

    for dt in [0.0, -1e-3, f64::NAN] {
        let r = LandingRecord {
            sample_interval_s: dt,
            ..good_record()
        };
        assert!(matches!(
            model.estimate(&r),
            Err(PhmError::NotPositive {
                name: "sample_interval_s",
                ..
            })
        ));
    }

    let mut r = good_record();
    r.tires[0].rolling_radius_m = 0.0;
    assert!(matches!(
        model.estimate(&r),
        Err(PhmError::NotPositive {
            name: "rolling_radius_m",
            ..
        })
    ));

    let r = LandingRecord {
        tires: vec![],
        ..good_record()
    };
    assert!(matches!(model.estimate(&r), Err(PhmError::NoTires)));

    let mut r = good_record();
    r.ground_speed_m_s.truncate(1);
    assert!(matches!(
        model.estimate(&r),
        Err(PhmError::TooFewSamples { len: 1, min: 2 })
    ));
}

#[test]
fn bad_estimator_parameters_are_rejected_by_name() {
    let mut p = PhmParams::reference();
    p.wear_coefficient = 0.0;
    assert!(matches!(
        PhmModel::new(p),
        Err(PhmError::NotPositive {
            name: "wear_coefficient",
            ..
        })
    ));
    let mut p = PhmParams::reference();
    p.reference_hardness_pa = -1.0;
    assert!(matches!(
        PhmModel::new(p),
        Err(PhmError::NotPositive {
            name: "reference_hardness_pa",
            ..
        })
    ));
    let mut p = PhmParams::reference();
    p.dry_curve.c = 2.5;
    assert!(matches!(
        PhmModel::new(p),
        Err(PhmError::OutOfRange {
            name: "magic_formula.c",
            ..
        })
    ));
    let mut p = PhmParams::reference();
    p.locked_slip = 1.5;
    let err = PhmModel::new(p).unwrap_err();
    assert_eq!(
        err.to_string(),
        "locked_slip = 1.5 is outside the allowed range [0, 1]"
    );
    let mut p = PhmParams::reference();
    p.min_ground_speed_m_s = 0.0;
    let err = PhmModel::new(p).unwrap_err();
    assert_eq!(
        err.to_string(),
        "min_ground_speed_m_s = 0 must be finite and > 0"
    );
}
