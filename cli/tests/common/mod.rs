//! What the `agv` command-line tests share: running the binary and a fresh folder per test.

#![allow(dead_code)] // each test file uses some of these

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

/// `agv ARGS`, run to the end.
pub fn agv(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_agv")).args(args).output().unwrap()
}

/// `agv ARGS`, run to the end, which must succeed: the test fails with its stderr otherwise.
pub fn agv_ok(args: &[&str]) -> Output {
    let out = agv(args);
    assert!(out.status.success(), "agv {}: {}", args.join(" "), stderr(&out));
    out
}

/// `agv ARGS` with `input` on stdin.
pub fn agv_with(args: &[&str], input: &[u8]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_agv"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(input).unwrap();
    child.wait_with_output().unwrap()
}

/// An empty folder of this test process named `name` (see `tests/src/scratch.rs`).
pub fn temp(name: &str) -> PathBuf {
    scratch::scratch_dir(name)
}

/// A fresh folder `name` (as [`temp`]) with its `spec.toml` holding `text`: the folder and the spec's path.
pub fn with_spec(name: &str, text: &str) -> (PathBuf, PathBuf) {
    let dir = temp(name);
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, text).unwrap();
    (dir, spec)
}

#[path = "../../../tests/src/scratch.rs"]
mod scratch;

#[path = "../../../tests/src/required.rs"]
pub mod required;

/// A path as a command-line argument (the tests' paths are UTF-8).
pub fn arg(path: &Path) -> &str {
    path.to_str().expect("a UTF-8 path")
}

/// What the process wrote to stderr.
pub fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}
