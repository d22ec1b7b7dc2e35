//! The documentation's examples are true (QA: several printed outputs had gone stale).
//!
//! - Every `$ COMMAND` line in a fenced block of README.md and docs/*.md is run with bash in a
//!   scratch folder that links the repository's top-level entries (so `examples/…` and
//!   `testdata/…` resolve and written files stay out of the tree) and `../shared`. The lines
//!   the doc shows after it must all be in the output (stdout and stderr): lines with `…` are
//!   elisions; a JSON excerpt (first line `{`) is checked by its keys. A `$ cat FILE` block
//!   writes the file it shows, and so does a ```toml block whose first line is `# NAME.toml`,
//!   for the commands after it.
//! - Every `rotorlab …` line of README.md's `sh` blocks must exit 0.
//! - The annotated model file of docs/torsion.md runs as written.
//!
//! Commands that read `../shared` are skipped when it is not there.

mod common;
use common::*;
use std::path::{Path, PathBuf};
use std::process::Command;

struct Example {
    file: String,
    line: usize,
    cmd: String,
    expected: Vec<String>,
}

/// The `$` commands of one Markdown file with the lines shown after each.
fn examples(file: &Path) -> Vec<Example> {
    let text = std::fs::read_to_string(file).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let name = file.file_name().unwrap().to_string_lossy().into_owned();
    let mut out = Vec::new();
    let mut in_block = false;
    let mut i = 0;
    while i < lines.len() {
        let l = lines[i];
        if l.starts_with("```") {
            in_block = !in_block;
            i += 1;
            continue;
        }
        if in_block && let Some(c) = l.strip_prefix("$ ") {
            let line = i + 1;
            let mut cmd = c.to_string();
            while cmd.ends_with('\\') && i + 1 < lines.len() {
                i += 1;
                cmd.pop();
                cmd.push(' ');
                cmd.push_str(lines[i].trim());
            }
            let mut expected = Vec::new();
            i += 1;
            while i < lines.len() && !lines[i].starts_with("```") && !lines[i].starts_with("$ ") {
                expected.push(lines[i].to_string());
                i += 1;
            }
            out.push(Example {
                file: name.clone(),
                line,
                cmd,
                expected,
            });
            continue;
        }
        i += 1;
    }
    out
}

/// The files a Markdown text shows: a ```toml block whose first line is `# NAME.toml`.
fn shown_files(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(a) = rest.find("```toml\n# ") {
        let body = &rest[a + 8..];
        let end = body.find("\n```").map_or(body.len(), |e| e + 1);
        let first = body.lines().next().unwrap_or_default();
        let name = first.trim_start_matches("# ").trim();
        if name.ends_with(".toml") && !name.contains(char::is_whitespace) && !name.contains('/') {
            out.push((name.to_string(), body[..end].to_string()));
        }
        rest = &body[end..];
    }
    out
}

/// A scratch folder `…/w` linking the repository's top-level entries, with `../shared`.
fn scratch() -> PathBuf {
    let root = PathBuf::from(repo(""));
    let base = std::env::temp_dir().join(format!("rotorlab-doc-examples-{}", std::process::id()));
    let w = base.join("w");
    std::fs::create_dir_all(&w).unwrap();
    for e in std::fs::read_dir(&root).unwrap() {
        let e = e.unwrap();
        let n = e.file_name();
        if n == "target" || n == ".git" {
            continue;
        }
        let _ = std::os::unix::fs::symlink(e.path(), w.join(&n));
    }
    let shared = root.join("../shared");
    if shared.exists() {
        let _ = std::os::unix::fs::symlink(shared.canonicalize().unwrap(), base.join("shared"));
    }
    w
}

fn bash(cwd: &Path, cmd: &str) -> (i32, String) {
    let bin = PathBuf::from(env!("CARGO_BIN_EXE_rotorlab"));
    let path = format!(
        "{}:{}",
        bin.parent().unwrap().display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("bash")
        .arg("-c")
        .arg(format!("{{ {cmd}\n}} 2>&1"))
        .current_dir(cwd)
        .env("PATH", path)
        .output()
        .expect("run bash");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
    )
}

fn json_keys(lines: &[String]) -> Vec<String> {
    let mut keys = Vec::new();
    for l in lines {
        let mut rest = l.as_str();
        while let Some(a) = rest.find('"') {
            let after = &rest[a + 1..];
            let Some(b) = after.find('"') else { break };
            let key = &after[..b];
            let tail = &after[b + 1..];
            if tail.trim_start().starts_with(':')
                && !key.is_empty()
                && key.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
            {
                keys.push(key.to_string());
            }
            rest = tail;
        }
    }
    keys
}

#[test]
fn documented_outputs_are_what_the_commands_print() {
    let root = PathBuf::from(repo(""));
    let mut files = vec![root.join("README.md")];
    let mut docs: Vec<PathBuf> = std::fs::read_dir(root.join("docs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    docs.sort();
    files.extend(docs);
    let w = scratch();
    let shared = root.join("../shared").exists();
    let (mut ran, mut skipped) = (0, 0);
    let mut failures = Vec::new();
    for f in &files {
        for (name, body) in shown_files(&std::fs::read_to_string(f).unwrap()) {
            std::fs::write(w.join(name), body).unwrap();
        }
        for ex in examples(f) {
            let at = format!("{}:{}: $ {}", ex.file, ex.line, ex.cmd);
            if let Some(rest) = ex.cmd.strip_prefix("cat ") {
                // the doc shows a file: write it for the commands after it
                let name = rest.split_whitespace().next().unwrap();
                if !w.join(name).exists() {
                    let mut text = ex.expected.join("\n");
                    text.push('\n');
                    std::fs::write(w.join(name), text).unwrap();
                }
                continue;
            }
            if ex.cmd.contains("../shared") && !shared {
                skipped += 1;
                continue;
            }
            ran += 1;
            let (code, out) = bash(&w, &ex.cmd);
            let got: Vec<&str> = out.lines().map(str::trim_end).collect();
            let shown: Vec<String> = ex
                .expected
                .iter()
                .map(|l| l.trim_end().to_string())
                .filter(|l| !l.trim().is_empty())
                .collect();
            let is_json = shown
                .first()
                .is_some_and(|l| l.trim_start().starts_with('{'));
            let missing: Vec<String> = if is_json {
                json_keys(&shown)
                    .into_iter()
                    .filter(|k| !out.contains(&format!("\"{k}\"")))
                    .map(|k| format!("JSON key \"{k}\""))
                    .collect()
            } else {
                shown
                    .iter()
                    .filter(|l| !l.contains('…') && !got.contains(&l.as_str()))
                    .cloned()
                    .collect()
            };
            if code == 101 {
                failures.push(format!("{at}\n  panicked:\n{out}"));
            } else if !missing.is_empty() {
                failures.push(format!(
                    "{at}\n  exit {code}; not in the output:\n    {}\n  output:\n{}",
                    missing.join("\n    "),
                    out.lines().take(40).collect::<Vec<_>>().join("\n")
                ));
            }
        }
    }
    println!("{ran} documented commands run, {skipped} skipped (no ../shared)");
    assert!(ran >= 40, "only {ran} documented commands found");
    assert!(
        failures.is_empty(),
        "{} documented examples differ:\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

#[test]
fn readme_commands_run() {
    let root = PathBuf::from(repo(""));
    let text = std::fs::read_to_string(root.join("README.md")).unwrap();
    let w = scratch();
    let shared = root.join("../shared").exists();
    let mut in_sh = false;
    let mut ran = 0;
    let mut failures = Vec::new();
    for (k, l) in text.lines().enumerate() {
        if l.starts_with("```") {
            in_sh = l.trim() == "```sh";
            continue;
        }
        let cmd = l.split("  #").next().unwrap().trim();
        if !in_sh || !cmd.starts_with("rotorlab ") || (cmd.contains("../shared") && !shared) {
            continue;
        }
        ran += 1;
        let (code, out) = bash(&w, cmd);
        if code != 0 {
            failures.push(format!("README.md:{}: {cmd}: exit {code}\n{out}", k + 1));
        }
    }
    assert!(ran >= 20, "only {ran} README commands found");
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

/// docs/torsion.md's annotated model file, as written (QA: it named undefined inertias, gave a
/// massless shaft an inertia and a mesh stiffness without base radii).
#[test]
fn torsion_model_file_of_the_docs_runs() {
    let text = std::fs::read_to_string(repo("docs/torsion.md")).unwrap();
    let from = text.find("## The model file").unwrap();
    let a = text[from..].find("```toml\n").unwrap() + from + 8;
    let b = text[a..].find("```").unwrap() + a;
    let f = tmp("torsion_doc_model.toml");
    std::fs::write(&f, &text[a..b]).unwrap();
    let v = json(&["torsion", f.to_str().unwrap(), "--json", "-q"]);
    let modes = v["modes"].as_array().expect("modes");
    assert!(modes.len() >= 4, "{v}");
}
