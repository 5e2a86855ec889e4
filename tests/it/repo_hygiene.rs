//! The repository stands on its own: no tracked file points outside it, every relative
//! Markdown link resolves to a file in it, and every cited section of `docs/model.md` and
//! campaign of `docs/campaigns.md` exists.
//!
//! The file list is `git ls-files` (the tracked files); outside a git work tree (a source
//! archive) it is every file under the repository root except `target/`, `out/` and hidden
//! folders. This file is the only one exempt from the path scan: it has to spell the patterns.

use std::collections::BTreeSet;
use std::path::{Component, Path, PathBuf};
use std::process::Command;

/// The repository root (the root package's manifest folder).
fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// This file, relative to the root (exempt from the path scan).
const THIS_FILE: &str = "tests/it/repo_hygiene.rs";

/// References that point outside the repository: the sibling folder of reference material
/// and absolute paths of machines' file systems.
const OUTSIDE_PATTERNS: [&str; 12] = [
    // Spelt in two parts so that this file does not contain the pattern it forbids.
    concat!("../", "shared"),
    "/work/",
    "/root/",
    "/home/",
    "/Users/",
    "/tmp/",
    "/mnt/",
    "/opt/",
    "/srv/",
    "/var/",
    "/etc/",
    "C:\\",
];

/// Documents the repository no longer carries; a mention of one is a dangling reference.
const EXTERNAL_DOCUMENTS: [&str; 2] = ["MODEL.md", "CAMPAIGNS.md"];

/// Tracked files, relative to the root.
fn tracked_files() -> Vec<PathBuf> {
    let root = root();
    let git = Command::new("git")
        .args(["ls-files", "-z"])
        .current_dir(&root)
        .output();
    match git {
        Ok(out) if out.status.success() => out
            .stdout
            .split(|b| *b == 0)
            .filter(|s| !s.is_empty())
            .map(|s| PathBuf::from(String::from_utf8_lossy(s).into_owned()))
            .filter(|p| root.join(p).is_file())
            .collect(),
        _ => {
            let mut files = Vec::new();
            walk(&root, &root, &mut files);
            files
        }
    }
}

/// Every file under `dir`, skipping build output, run output and hidden folders.
fn walk(root: &Path, dir: &Path, files: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        if path.is_dir() {
            if name.starts_with('.') || name == "target" || name == "out" {
                continue;
            }
            walk(root, &path, files);
        } else if let Ok(rel) = path.strip_prefix(root) {
            files.push(rel.to_path_buf());
        }
    }
}

/// The text of a tracked file, `None` for binary (non-UTF-8) files.
fn text(rel: &Path) -> Option<String> {
    std::fs::read(root().join(rel))
        .ok()
        .and_then(|b| String::from_utf8(b).ok())
}

/// `line` with every URL (`scheme://...` up to whitespace or a closing delimiter) blanked, so
/// that a URL's path is not mistaken for a file-system path.
fn without_urls(line: &str) -> String {
    let mut out = String::with_capacity(line.len());
    let mut rest = line;
    while let Some(i) = rest.find("://") {
        let start = rest[..i]
            .rfind(|c: char| !(c.is_ascii_alphanumeric() || c == '+' || c == '-' || c == '.'))
            .map_or(0, |j| j + 1);
        out.push_str(&rest[..start]);
        let tail = &rest[i + 3..];
        let end = tail
            .find(|c: char| c.is_whitespace() || matches!(c, ')' | '>' | '"' | '`' | '\''))
            .unwrap_or(tail.len());
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
}

/// Lexically resolves `target` against the folder `base` (both relative to the root);
/// `None` if it climbs above the root.
fn resolve(base: &Path, target: &str) -> Option<PathBuf> {
    let mut parts: Vec<String> = base
        .components()
        .filter_map(|c| match c {
            Component::Normal(s) => Some(s.to_string_lossy().into_owned()),
            _ => None,
        })
        .collect();
    for piece in target.split('/') {
        match piece {
            "" | "." => {}
            ".." => {
                parts.pop()?;
            }
            p => parts.push(p.to_owned()),
        }
    }
    Some(parts.iter().collect())
}

/// Relative paths in `line` that climb above the repository root from the file's folder.
fn escaping_paths(base: &Path, line: &str) -> Vec<String> {
    let mut found = Vec::new();
    let mut search = 0;
    while let Some(i) = line[search..].find("../") {
        let start = search + i;
        let at_token_start = line[..start]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_ascii_alphanumeric() || c == '_' || c == '.' || c == '/'));
        let end = line[start..]
            .find(|c: char| !(c.is_ascii_alphanumeric() || matches!(c, '.' | '/' | '_' | '-')))
            .map_or(line.len(), |j| start + j);
        if at_token_start && resolve(base, &line[start..end]).is_none() {
            found.push(line[start..end].to_owned());
        }
        search = end.max(start + 3);
    }
    found
}

#[test]
fn no_tracked_file_refers_to_a_path_outside_the_repository() {
    let mut offences = Vec::new();
    for rel in tracked_files() {
        if rel == Path::new(THIS_FILE) {
            continue;
        }
        let Some(text) = text(&rel) else { continue };
        let base = rel.parent().unwrap_or(Path::new(""));
        for (n, raw) in text.lines().enumerate() {
            if n == 0 && raw.starts_with("#!") {
                continue; // an interpreter line (`#!/usr/bin/env bash`) names no file
            }
            let line = without_urls(raw);
            for pattern in OUTSIDE_PATTERNS {
                if line.contains(pattern) {
                    offences.push(format!(
                        "{}:{}: `{pattern}` in: {}",
                        rel.display(),
                        n + 1,
                        raw.trim()
                    ));
                }
            }
            for doc in EXTERNAL_DOCUMENTS {
                if line.contains(doc) {
                    offences.push(format!(
                        "{}:{}: `{doc}` is not in the repository (cite docs/model.md or \
                         docs/campaigns.md): {}",
                        rel.display(),
                        n + 1,
                        raw.trim()
                    ));
                }
            }
            for path in escaping_paths(base, &line) {
                offences.push(format!(
                    "{}:{}: `{path}` leaves the repository",
                    rel.display(),
                    n + 1
                ));
            }
        }
    }
    assert!(
        offences.is_empty(),
        "{} reference(s) outside the repository:\n{}",
        offences.len(),
        offences.join("\n")
    );
}

/// The link targets of a Markdown text: inline links `[text](target)` and reference
/// definitions `[label]: target`, outside fenced code blocks and inline code spans.
fn markdown_links(text: &str) -> Vec<(usize, String)> {
    let mut links = Vec::new();
    let mut fenced = false;
    for (n, raw) in text.lines().enumerate() {
        let trimmed = raw.trim_start();
        if trimmed.starts_with("```") || trimmed.starts_with("~~~") {
            fenced = !fenced;
            continue;
        }
        if fenced {
            continue;
        }
        // Blank inline code spans.
        let mut line = String::with_capacity(raw.len());
        let mut in_code = false;
        for c in raw.chars() {
            if c == '`' {
                in_code = !in_code;
            }
            line.push(if in_code || c == '`' { ' ' } else { c });
        }
        if let Some(rest) = line.trim_start().strip_prefix('[') {
            if let Some(close) = rest.find("]:") {
                let target = rest[close + 2..].split_whitespace().next().unwrap_or("");
                links.push((n + 1, target.to_owned()));
                continue;
            }
        }
        let mut search = 0;
        while let Some(i) = line[search..].find("](") {
            let start = search + i + 2;
            let Some(len) = line[start..].find(')') else {
                break;
            };
            let inner = line[start..start + len].trim();
            let target = inner.split_whitespace().next().unwrap_or("");
            let target = target.trim_start_matches('<').trim_end_matches('>');
            links.push((n + 1, target.to_owned()));
            search = start + len;
        }
    }
    links
}

/// The Markdown documents whose links must resolve: every tracked `.md` file.
fn markdown_files() -> Vec<PathBuf> {
    tracked_files()
        .into_iter()
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect()
}

#[test]
fn relative_markdown_links_resolve_to_repository_files() {
    let root = root();
    let files = markdown_files();
    assert!(
        files.iter().any(|f| f == Path::new("README.md"))
            && files.iter().any(|f| f == Path::new("docs/model.md")),
        "the scan must see README.md and docs/model.md, saw {files:?}"
    );
    let mut broken = Vec::new();
    for rel in &files {
        let Some(text) = text(rel) else { continue };
        let base = rel.parent().unwrap_or(Path::new(""));
        for (line, target) in markdown_links(&text) {
            if target.is_empty()
                || target.starts_with('#')
                || target.contains("://")
                || target.starts_with("mailto:")
            {
                continue;
            }
            let path = target.split('#').next().unwrap_or("");
            let ok = !path.starts_with('/')
                && resolve(base, path).is_some_and(|p| root.join(p).exists());
            if !ok {
                broken.push(format!("{}:{line}: ({target})", rel.display()));
            }
        }
    }
    assert!(
        broken.is_empty(),
        "broken relative links:\n{}",
        broken.join("\n")
    );
}

/// The section numbers (`1`, `6.1`, …) of the headings of a Markdown document, and the
/// campaign names (`C1`, …) that open a heading.
fn headings(text: &str) -> (BTreeSet<String>, BTreeSet<String>) {
    let mut sections = BTreeSet::new();
    let mut campaigns = BTreeSet::new();
    for line in text.lines() {
        let Some(title) = line.strip_prefix('#') else {
            continue;
        };
        let first = title
            .trim_start_matches('#')
            .split_whitespace()
            .next()
            .unwrap_or("");
        let number = first.trim_end_matches('.');
        if !number.is_empty()
            && number
                .split('.')
                .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
        {
            sections.insert(number.to_owned());
        }
        if first.len() >= 2
            && first.starts_with('C')
            && first[1..].bytes().all(|b| b.is_ascii_digit())
        {
            campaigns.insert(first.to_owned());
        }
    }
    (sections, campaigns)
}

/// Tokens after each mention of `doc` in `line`, up to the end of that citation (a closing
/// parenthesis, a semicolon or the next document).
fn citations<'a>(line: &'a str, doc: &str) -> Vec<&'a str> {
    line.match_indices(doc)
        .map(|(i, _)| {
            let rest = &line[i + doc.len()..];
            let end = [rest.find(')'), rest.find(';'), rest.find(".md")]
                .into_iter()
                .flatten()
                .min()
                .unwrap_or(rest.len());
            &rest[..end]
        })
        .collect()
}

/// Section numbers cited in a citation segment: `§7.3`, ranges `§7.1–7.2` (the range's end
/// joined to its start), lists `§2, §5`. Other numbers (`1–10 cm³`) are not sections.
fn cited_sections(segment: &str) -> Vec<String> {
    let chars: Vec<char> = segment.chars().collect();
    let number_at = |mut j: usize| {
        let start = j;
        while j < chars.len() && (chars[j].is_ascii_digit() || chars[j] == '.') {
            j += 1;
        }
        let number: String = chars[start..j].iter().collect();
        (number.trim_end_matches('.').to_owned(), j)
    };
    let mut out = Vec::new();
    let mut i = 0;
    while i < chars.len() {
        if chars[i] != '§' {
            i += 1;
            continue;
        }
        let (number, mut j) = number_at(i + 1);
        if !number.is_empty() {
            out.push(number);
            if j < chars.len() && chars[j] == '–' {
                let skip = usize::from(chars.get(j + 1) == Some(&'§'));
                let (end, k) = number_at(j + 1 + skip);
                if !end.is_empty() {
                    out.push(end);
                }
                j = k;
            }
        }
        i = j.max(i + 1);
    }
    out
}

#[test]
fn cited_model_sections_and_campaigns_exist() {
    let model = text(Path::new("docs/model.md")).expect("docs/model.md is readable");
    let campaigns = text(Path::new("docs/campaigns.md")).expect("docs/campaigns.md is readable");
    let (sections, _) = headings(&model);
    let (_, campaign_names) = headings(&campaigns);
    for s in ["1", "6.1", "7.4", "8.1", "9.1", "11"] {
        assert!(
            sections.contains(s),
            "docs/model.md has no §{s}: {sections:?}"
        );
    }
    assert!(
        campaign_names.contains("C1") && campaign_names.contains("C8"),
        "{campaign_names:?}"
    );
    let mut missing = Vec::new();
    for rel in tracked_files() {
        let Some(text) = text(&rel) else { continue };
        for (n, line) in text.lines().enumerate() {
            for segment in citations(line, "model.md") {
                for s in cited_sections(segment) {
                    if !sections.contains(&s) {
                        missing.push(format!("{}:{}: docs/model.md §{s}", rel.display(), n + 1));
                    }
                }
            }
            for segment in citations(line, "campaigns.md") {
                let words = segment.split(|c: char| !c.is_ascii_alphanumeric());
                for w in words.filter(|w| {
                    w.len() >= 2 && w.starts_with('C') && w[1..].bytes().all(|b| b.is_ascii_digit())
                }) {
                    if !campaign_names.contains(w) {
                        missing.push(format!(
                            "{}:{}: docs/campaigns.md {w}",
                            rel.display(),
                            n + 1
                        ));
                    }
                }
            }
        }
    }
    assert!(
        missing.is_empty(),
        "citations of sections that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn the_scanners_find_what_they_look_for() {
    // The checks above pass only if their scanners see a reference when there is one.
    assert_eq!(
        escaping_paths(
            Path::new("docs"),
            "see `../../outside/spec/x.md` and ../README.md"
        ),
        vec!["../../outside/spec/x.md".to_owned()]
    );
    assert!(escaping_paths(Path::new("crates/a"), "../../docs/model.md").is_empty());
    assert!(without_urls("<http://www.apache.org/licenses/>")
        .find("/licenses/")
        .is_none());
    assert!(without_urls("load /tmp/x").contains("/tmp/"));
    let links =
        markdown_links("[a](model.md#x) `[b](no.md)`\n```\n[c](code.md)\n```\n[d]: ../e.md\n");
    assert_eq!(
        links,
        vec![(1, "model.md#x".to_owned()), (5, "../e.md".to_owned())]
    );
    assert_eq!(
        cited_sections(" §7.1–7.2, §9; and §3"),
        vec!["7.1", "7.2", "9", "3"]
    );
    assert_eq!(
        cited_sections(" §10: 1–10 cm³, §7.2–§7.4"),
        vec!["10", "7.2", "7.4"]
    );
    assert_eq!(
        citations("(docs/model.md §2, §5) and docs/wear.md §4", "model.md"),
        vec![" §2, §5"]
    );
    let (s, c) = headings("## 6. Tires\n### 6.1 MF\n## C3 — latency\n");
    assert!(s.contains("6") && s.contains("6.1") && c.contains("C3"));
}
