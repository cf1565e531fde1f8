//! Hostile inputs (issue 14): each class of failure a hostile user found, with the exact
//! exit code and message the command must give now. Classes: silently changed models,
//! success claimed without checking, crashes, hangs, valid requests that failed, wrong
//! values reported as fine, poor messages, housekeeping; and every command under an
//! 8 GiB address-space limit.
mod audits;
mod files;
mod values;

use std::path::Path;
use std::process::{Command, Output, Stdio};

use crate::run::{pickarm, stderr, stdout, temp_dir};

fn json(out: &Output) -> serde_json::Value {
    serde_json::from_str(&stdout(out)).unwrap_or_else(|e| panic!("bad JSON ({e}): {}", stdout(out)))
}

/// The built-in eggplant model file.
fn eggplant() -> String {
    stdout(&pickarm(&["model", "eggplant"]))
}

/// Writes `text` to `dir/name` and returns the path as a string.
fn write(dir: &Path, name: &str, text: &str) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

/// The eggplant with the first occurrence of `from` replaced by `to`; the file's path and
/// the 1-based line of the replacement.
fn variant(dir: &Path, name: &str, from: &str, to: &str) -> (String, usize) {
    let text = eggplant();
    assert!(text.contains(from), "`{from}` not in the eggplant model");
    let changed = text.replacen(from, to, 1);
    let at = changed.find(to).unwrap();
    let line = changed[..at].matches('\n').count() + 1;
    (write(dir, name, &changed), line)
}

/// Asserts exit code `code` and that stderr contains `needle`.
#[track_caller]
fn fails_with(out: &Output, code: i32, needle: &str) {
    assert_eq!(
        out.status.code(),
        Some(code),
        "exit code; stderr: {}",
        stderr(out)
    );
    assert!(
        stderr(out).contains(needle),
        "stderr lacks `{needle}`: {}",
        stderr(out)
    );
}

// ---------------------------------------------------------------------------------------
// 1. Silently changed models: every fixed-length array has exactly its length, every
//    number is finite, and the error names file:line:column.
