//! Every summary JSON records the `rollout` version, a hash of what it ran and the seed.

use crate::common::{rollout, stderr, stdout, temp_dir};
use serde_json::Value;

/// FNV-1a 64-bit, written from its published definition (offset basis 14695981039346656037,
/// prime 1099511628211), independent of the program's own.
fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 14_695_981_039_346_656_037;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(1_099_511_628_211);
    }
    h
}

fn json_of(args: &[&str]) -> Value {
    let out = rollout(args);
    assert!(out.status.success(), "{args:?}: {}", stderr(&out));
    serde_json::from_str(stdout(&out).trim()).expect("JSON on stdout")
}

fn assert_provenance(doc: &Value, what: &str, seed: Option<u64>) {
    let p = &doc["provenance"];
    assert_eq!(
        p["rollout_version"],
        env!("CARGO_PKG_VERSION"),
        "{what}: {p}"
    );
    let hash = p["spec_hash"].as_str().unwrap_or("");
    assert!(
        hash.len() == "fnv1a64:".len() + 16 && hash.starts_with("fnv1a64:"),
        "{what}: {p}"
    );
    assert_eq!(p["seed"].as_u64(), seed, "{what}: {p}");
}

#[test]
fn the_test_hash_matches_the_published_fnv1a_vectors() {
    assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
    assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
}

#[test]
fn summaries_record_version_spec_hash_and_seed() {
    let dir = temp_dir("provenance");
    let at = |sub: &str| dir.join(sub).to_string_lossy().into_owned();

    // rollout run: the hash is that of the scenario.ron written beside the summary.
    let run = json_of(&["run", "--integrator", "fast", "--json", "--out", &at("run")]);
    assert_provenance(&run, "run --json", None);
    let ron = std::fs::read(dir.join("run/scenario.ron")).unwrap();
    assert_eq!(
        run["provenance"]["spec_hash"],
        format!("fnv1a64:{:016x}", fnv1a64(&ron))
    );
    let file: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("run/summary.json")).unwrap())
            .unwrap();
    assert_eq!(file["provenance"], run["provenance"]);
    // The summary's own fields are still there.
    assert!(run["max_yaw_deg"].is_f64(), "{run}");

    // Another scenario, another hash.
    let reference = json_of(&[
        "run",
        "--integrator",
        "reference",
        "--json",
        "--out",
        &at("ref"),
    ]);
    assert_ne!(
        reference["provenance"]["spec_hash"],
        run["provenance"]["spec_hash"]
    );

    for (args, what) in [
        (vec!["gear", "static", "--json"], "gear static"),
        (
            vec!["gear", "drop", "--json", "--out", &at("gear")],
            "gear drop",
        ),
        (
            vec!["brakes", "rig", "--json", "--out", &at("brakes")],
            "brakes rig",
        ),
    ] {
        assert_provenance(&json_of(&args), what, None);
    }
    for file in ["gear/summary.json", "brakes/summary.json"] {
        let doc: Value =
            serde_json::from_str(&std::fs::read_to_string(dir.join(file)).unwrap()).unwrap();
        assert_provenance(&doc, file, None);
    }

    let life = json_of(&[
        "life",
        "--dispersions",
        "0",
        "--seed",
        "7",
        "--json",
        "--out",
        &at("life"),
    ]);
    assert_provenance(&life, "life --json", Some(7));
    let doc: Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("life/life.json")).unwrap())
            .unwrap();
    assert_provenance(&doc, "life.json", Some(7));
}
