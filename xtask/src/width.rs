//! The tree's width: no line of a tracked source file over 120 columns (tables and strings included), the
//! width rustfmt formats Rust to. Markdown, data files (XML, CSV, JSON) and the vendored bundle are not source.

use crate::root;
use std::process::Command;

/// Most columns a source line may have.
const MAX_COLUMNS: usize = 120;

/// Source files by their ending: Rust, the page's script, style and template, Python, TOML, shell.
const SOURCE: [&str; 7] = [".rs", ".js", ".css", ".html", ".py", ".toml", ".sh"];

/// Fails, naming each file and line, when a tracked source file has a line over [`MAX_COLUMNS`] characters.
pub fn check() -> Result<(), String> {
    let listed = Command::new("git")
        .current_dir(root())
        .args(["ls-files", "-z"])
        .output()
        .map_err(|e| format!("cannot run git ls-files: {e}"))?;
    if !listed.status.success() {
        // Not a git checkout (an unpacked source archive): nothing to list.
        return Ok(());
    }
    let mut long = Vec::new();
    for path in String::from_utf8_lossy(&listed.stdout).split('\0').filter(|p| !p.is_empty()) {
        let source = SOURCE.iter().any(|e| path.ends_with(e)) || path == ".ci/run";
        if !source || path.contains("/vendor/") {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(root().join(path)) else { continue };
        for (n, line) in text.lines().enumerate() {
            if line.chars().count() > MAX_COLUMNS {
                long.push(format!("{path}:{}", n + 1));
            }
        }
    }
    if long.is_empty() {
        Ok(())
    } else {
        Err(format!("{} lines are longer than {MAX_COLUMNS} columns: {}", long.len(), long.join(", ")))
    }
}
