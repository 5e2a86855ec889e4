//! Helpers for driving the `rollout` binary from the end-to-end tests.

#![allow(dead_code)]

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the `rollout` binary with `args` and returns its output.
pub fn rollout(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_rollout"))
        .args(args)
        .output()
        .expect("the rollout binary starts")
}

/// The repository's root folder (this package lives in `crates/rollout-cli`).
pub fn repo_root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// The binary's stdout as text.
pub fn stdout(out: &Output) -> String {
    String::from_utf8_lossy(&out.stdout).into_owned()
}

/// The binary's stderr as text.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A fresh, empty temporary folder for one test's outputs.
pub fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("rollout-it-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Checks that `stderr` (not a terminal in tests) holds the plain closing progress line of
/// `what`: `<what>: <n>/<n> <unit> (<t> s)` with all `n` steps done.
pub fn assert_progress_done(stderr: &str, what: &str) {
    let prefix = format!("{what}: ");
    let done = stderr.lines().filter_map(|l| l.strip_prefix(&prefix)).any(|rest| {
        let counts = rest.split_whitespace().next().unwrap_or("");
        matches!(counts.split_once('/'), Some((a, b)) if a == b && a.parse::<u64>().is_ok_and(|n| n > 0))
    });
    assert!(
        done,
        "no finished `{what}` progress line in stderr:\n{stderr}"
    );
}
