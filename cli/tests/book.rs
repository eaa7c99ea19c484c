//! The book's shell blocks, run: every ```` ```sh ```` block of book/src is run by bash (`set -euo pipefail`),
//! a page's blocks in order in one scratch folder of that page, with `agv` (this build) and the test venv's
//! programs on the path. The folder links the clone's `docs/`, `.venv` and `target/fmu` (the test command has
//! built the FMUs), so the blocks' paths work as they do in a clone. Two rewrites: `cargo run --release -p agv
//! --` is `agv`, and a line `cargo xtask fmu` is left out (the FMUs are built). A block that is shown but not
//! run is marked ```` ```sh,norun ````; any other shell fence (`bash`, `console`, `shell`) fails the test, so
//! that no block escapes it. Without `$AGV_PYTHON` and `$AGV_FMU_DIR` it says it is skipped.

mod common;
use std::path::{Path, PathBuf};
use std::process::Command;

/// One fenced block of a page: its info string, its first line's number and its text.
struct Block {
    info: String,
    line: usize,
    text: String,
}

fn book_pages(dir: &Path, found: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            book_pages(&path, found);
        } else if path.extension().is_some_and(|e| e == "md") {
            found.push(path);
        }
    }
}

fn blocks(page: &str) -> Vec<Block> {
    let mut out = Vec::new();
    let mut open: Option<Block> = None;
    for (n, line) in page.lines().enumerate() {
        match (&mut open, line.strip_prefix("```")) {
            (None, Some(info)) => {
                open = Some(Block { info: info.trim().to_string(), line: n + 1, text: String::new() })
            }
            (Some(_), Some(_)) => out.extend(open.take()),
            (Some(block), None) => {
                block.text.push_str(line);
                block.text.push('\n');
            }
            (None, None) => {}
        }
    }
    out
}

/// The script a block runs: the two rewrites of the module's doc.
fn script(block: &str) -> String {
    let lines = block.lines().filter(|l| l.trim() != "cargo xtask fmu");
    let lines: Vec<String> = lines.map(|l| l.replace("cargo run --release -p agv --", "agv")).collect();
    format!("set -euo pipefail\n{}\n", lines.join("\n"))
}

/// A fresh folder for `page`'s blocks, linking the clone's docs/, .venv and target/fmu.
fn scratch(root: &Path, page: &Path, venv: &Path, fmus: &Path) -> PathBuf {
    let name = page.strip_prefix(root.join("book/src")).unwrap().to_string_lossy().replace(['/', '.'], "-");
    let dir = common::temp(&format!("book-{name}"));
    std::os::unix::fs::symlink(root.join("docs"), dir.join("docs")).unwrap();
    std::os::unix::fs::symlink(venv, dir.join(".venv")).unwrap();
    std::fs::create_dir_all(dir.join("target")).unwrap();
    std::os::unix::fs::symlink(fmus, dir.join("target/fmu")).unwrap();
    dir
}

fn tools() -> Option<(PathBuf, PathBuf)> {
    let python = std::env::var_os("AGV_PYTHON").map(PathBuf::from);
    let fmus = std::env::var_os("AGV_FMU_DIR").map(PathBuf::from);
    match (python, fmus) {
        (Some(p), Some(f)) if p.exists() && f.is_dir() => {
            let venv = p.parent().and_then(Path::parent).expect("the venv's bin/python").to_path_buf();
            Some((venv, f))
        }
        _ => {
            common::required::missing(
                "$AGV_PYTHON and $AGV_FMU_DIR name no venv and FMUs (`cargo xtask test` sets them)",
            );
            None
        }
    }
}

#[test]
fn the_books_shell_blocks_run() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf();
    let mut pages = Vec::new();
    book_pages(&root.join("book/src"), &mut pages);
    pages.sort();
    let mut runnable = Vec::new();
    for page in &pages {
        let text = std::fs::read_to_string(page).unwrap();
        for block in blocks(&text) {
            let shell =
                ["sh", "bash", "shell", "console", "zsh"].iter().any(|s| block.info.split(',').next() == Some(s));
            match block.info.as_str() {
                "sh" => runnable.push((page.clone(), block)),
                "sh,norun" => {}
                _ if shell => panic!("{}:{}: a shell block is `sh` or `sh,norun`", page.display(), block.line),
                _ => {}
            }
        }
    }
    assert!(runnable.len() >= 7, "the book has only {} runnable blocks", runnable.len());
    let Some((venv, fmus)) = tools() else { return };
    let path = format!(
        "{}:{}:{}",
        Path::new(env!("CARGO_BIN_EXE_agv")).parent().unwrap().display(),
        venv.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut folders = std::collections::BTreeMap::new();
    for (page, block) in &runnable {
        let dir = folders.entry(page.clone()).or_insert_with(|| scratch(&root, page, &venv, &fmus));
        let out =
            Command::new("bash").arg("-c").arg(script(&block.text)).current_dir(&*dir).env("PATH", &path).output();
        let out = out.unwrap();
        assert!(
            out.status.success(),
            "{}:{}: the block failed ({}):\n{}\n{}\n{}",
            page.display(),
            block.line,
            out.status,
            block.text,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
        eprintln!("ran {}:{}", page.strip_prefix(&root).unwrap().display(), block.line);
    }
}
