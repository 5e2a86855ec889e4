//! Mutation fuzzing of the scenario file: thousands of seeded mutations of the default
//! scenario's RON text (numbers replaced by extremes, fields dropped, duplicated, misspelt and
//! added at every level, truncations) go through the one validation. No mutant may panic;
//! every rejection must name a field of the file (or the unknown, misspelt or missing one);
//! every accepted mutant that is run (a sample, fast mode, short time cap) must give finite
//! outputs and an energy audit that closes.

use rollout_sim::{simulate, IntegrationMethod, Scenario, ScenarioError};

/// Number of mutants validated.
const MUTANTS: usize = 12_000;
/// One accepted mutant in this many is simulated (the rest are only validated).
const RUN_EVERY: usize = 100;
/// Time cap of the simulated mutants, s (the touchdown, spin-up, brakes-on and gust onset).
const RUN_TIME_CAP_S: f64 = 4.0;
/// Largest energy-audit residual of a run, as a fraction of the touchdown energy (the run
/// outcomes' guard, docs/model.md §9.1).
const AUDIT_TOLERANCE: f64 = 0.01;

/// SplitMix64: a small, seeded, platform-independent generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// Where things are in the RON text: number literals, field names and struct openings.
struct Layout {
    numbers: Vec<(usize, usize)>,
    /// (start of the name, end of the name, end of the field including its comma)
    fields: Vec<(usize, usize, usize)>,
    openings: Vec<usize>,
}

fn is_ident(c: u8) -> bool {
    c.is_ascii_alphanumeric() || c == b'_'
}

/// End of the value starting at `i` (exclusive), and the end including a trailing comma.
fn value_end(b: &[u8], mut i: usize) -> (usize, usize) {
    let mut depth = 0i32;
    let mut in_str = false;
    while i < b.len() {
        let c = b[i];
        if in_str {
            if c == b'"' {
                in_str = false;
            }
        } else {
            match c {
                b'"' => in_str = true,
                b'(' | b'[' => depth += 1,
                b')' | b']' if depth == 0 => return (i, i),
                b')' | b']' => depth -= 1,
                b',' if depth == 0 => return (i, i + 1),
                _ => {}
            }
        }
        i += 1;
    }
    (i, i)
}

fn layout(text: &str) -> Layout {
    let b = text.as_bytes();
    let mut l = Layout {
        numbers: Vec::new(),
        fields: Vec::new(),
        openings: Vec::new(),
    };
    let mut i = 0;
    let mut in_str = false;
    while i < b.len() {
        let c = b[i];
        if in_str {
            in_str = c != b'"';
            i += 1;
            continue;
        }
        if c == b'"' {
            in_str = true;
            i += 1;
        } else if c == b'(' {
            l.openings.push(i + 1);
            i += 1;
        } else if (c.is_ascii_digit() || c == b'-') && (i == 0 || !is_ident(b[i - 1])) {
            let start = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || b".eE+-".contains(&b[i])) {
                i += 1;
            }
            l.numbers.push((start, i));
        } else if c.is_ascii_alphabetic() || c == b'_' {
            let start = i;
            while i < b.len() && is_ident(b[i]) {
                i += 1;
            }
            let mut j = i;
            while j < b.len() && b[j] == b' ' {
                j += 1;
            }
            if j < b.len() && b[j] == b':' {
                let (_, with_comma) = value_end(b, j + 1);
                l.fields.push((start, i, with_comma));
            }
        } else {
            i += 1;
        }
    }
    l
}

/// Extreme and edge values a number is replaced by.
const EXTREMES: [&str; 16] = [
    "1e300", "-1e300", "1e-300", "-1e-300", "0.0", "-0.0", "NaN", "inf", "-inf", "1e308", "-1.0",
    "1e6", "1e-6", "0.5", "2.0", "1e400",
];

/// One mutant of `text` and what was done.
fn mutate(text: &str, l: &Layout, rng: &mut Rng) -> (String, String) {
    let mut s = text.to_owned();
    match rng.below(6) {
        0 => {
            let (a, b) = l.numbers[rng.below(l.numbers.len())];
            let v = EXTREMES[rng.below(EXTREMES.len())];
            s.replace_range(a..b, v);
            (s, format!("number {} -> {v}", &text[a..b]))
        }
        1 => {
            let (a, _, e) = l.fields[rng.below(l.fields.len())];
            s.replace_range(a..e, "");
            (s, format!("drop {}", &text[a..e]))
        }
        2 => {
            let (a, _, e) = l.fields[rng.below(l.fields.len())];
            let field = text[a..e].to_owned();
            let sep = if field.ends_with(',') { "" } else { "," };
            s.insert_str(e, &format!("{sep}{field}"));
            (s, format!("duplicate {field}"))
        }
        3 => {
            let (a, n, _) = l.fields[rng.below(l.fields.len())];
            let k = a + rng.below(n - a);
            let c = text.as_bytes()[k];
            let replacement = if c == b'x' { "q" } else { "x" };
            s.replace_range(k..k + 1, replacement);
            (s, format!("misspell {}", &text[a..n]))
        }
        4 => {
            let at = l.openings[rng.below(l.openings.len())];
            s.insert_str(at, "zz_unknown_field: 1.0, ");
            (s, format!("add a field at byte {at}"))
        }
        _ => {
            let at = rng.below(text.len());
            let at = (0..=at)
                .rev()
                .find(|&i| text.is_char_boundary(i))
                .unwrap_or(0);
            s.truncate(at);
            (s, format!("truncate at {at}"))
        }
    }
}

/// Whether `name` is written as a field name (`name:`) in `text`.
fn has_field(text: &str, name: &str) -> bool {
    text.match_indices(name).any(|(i, _)| {
        let before = text[..i].bytes().last().is_none_or(|c| !is_ident(c));
        let after = text[i + name.len()..].trim_start();
        before && after.starts_with(':')
    })
}

/// The rejection names a field of the mutant (or of the default file, for a missing one).
fn assert_names_a_field(err: &ScenarioError, mutant: &str, default: &str, what: &str) {
    match err {
        ScenarioError::Parse { line, message, .. } => {
            assert!(*line <= mutant.lines().count() + 1, "{what}: line {line}");
            // serde names the unknown, duplicate or missing field (or the expected struct)
            // in backquotes: at least one of them is in the mutant or the default file.
            let names: Vec<&str> = message.split('`').skip(1).step_by(2).collect();
            if !names.is_empty() {
                let known = names.iter().any(|name| {
                    has_field(mutant, name)
                        || has_field(default, name)
                        || mutant.contains(name)
                        || name.starts_with(|c: char| c.is_ascii_uppercase())
                        // A syntax error names the token it expected (`[`, `(`, `:`).
                        || !name.chars().any(|c| c.is_alphanumeric())
                });
                assert!(known, "{what}: {names:?} are in neither file: {message}");
            }
        }
        other => {
            let path = other.path().expect("a validation error has a path");
            let last = path.rsplit('.').next().unwrap_or(path);
            let last = last.split('[').next().unwrap_or(last);
            assert!(
                has_field(mutant, last) || has_field(default, last),
                "{what}: the error names `{path}`, not a field of the file: {other}"
            );
            let msg = other.to_string();
            assert!(msg.len() < 600, "{what}: message too long: {msg}");
            assert!(
                !msg.contains("000000000000"),
                "{what}: unreadable number: {msg}"
            );
        }
    }
}

/// An accepted mutant runs to a finite result whose energy audit closes.
fn assert_runs(mut scenario: Scenario, what: &str) {
    scenario.stop.time_cap_s = scenario.stop.time_cap_s.min(RUN_TIME_CAP_S);
    let scenario = scenario.with_integrator(IntegrationMethod::Fast);
    let out = match simulate(&scenario) {
        Ok(out) => out,
        // A failure is a reported outcome, not a result: never a silent success.
        Err(e) => {
            assert!(
                !matches!(e, rollout_sim::SimError::Scenario(_)),
                "{what}: {e}"
            );
            return;
        }
    };
    let summary = ron::to_string(&out.summary).unwrap();
    assert!(
        !summary.contains("NaN") && !summary.contains("inf"),
        "{what}: non-finite output {summary}"
    );
    let w = &out.summary.work;
    let residual = w.residual_j().abs();
    assert!(
        residual <= AUDIT_TOLERANCE * w.initial_energy_j.abs(),
        "{what}: energy audit off by {residual} J of {} J",
        w.initial_energy_j
    );
}

#[test]
fn mutated_scenarios_are_rejected_by_name_or_run_to_finite_results() {
    let default = Scenario::default_scenario().to_ron();
    let l = layout(&default);
    assert!(l.numbers.len() > 100 && l.fields.len() > 100 && l.openings.len() > 20);
    let mut rng = Rng(0x005E_ED0F_F022);
    let (mut accepted, mut rejected, mut run) = (0, 0, 0);
    for _ in 0..MUTANTS {
        let (mutant, what) = mutate(&default, &l, &mut rng);
        match Scenario::from_ron(&mutant) {
            Ok(scenario) => {
                accepted += 1;
                if accepted % RUN_EVERY == 1 {
                    run += 1;
                    assert_runs(scenario, &what);
                }
            }
            Err(err) => {
                rejected += 1;
                assert_names_a_field(&err, &mutant, &default, &what);
            }
        }
    }
    eprintln!("{MUTANTS} mutants: {rejected} rejected, {accepted} accepted, {run} simulated");
    // Both outcomes are exercised in earnest.
    assert!(rejected > MUTANTS / 4, "{rejected} rejected");
    assert!(accepted > MUTANTS / 20, "{accepted} accepted");
    assert!(run >= 10, "{run} run");
}
