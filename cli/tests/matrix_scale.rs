//! `agv matrix` at scale and under bad input: designs counted and refused before they are made, a streaming
//! plan and run, a ledger with bad lines in it, results recorded through `agv matrix record`.

mod common;
use common::{agv, agv_ok, agv_with, arg, stderr, temp, with_spec};

/// 3 x 3 ideal-plant cases of 2 s.
const SMALL: &str = "[base]\nplant = \"ideal\"\nstop_time = 2.0\n[axes]\n\"controller.k1\" = { values = [5.0, 9.0, \
    12.0] }\n\"initial_pose.y\" = { values = [0.0, 0.01, 0.02] }\n";

#[test]
fn a_design_above_the_limit_is_refused_before_it_is_made() {
    let dir = temp("limit");
    // 1e8 values on one axis: refused at once by name, not materialised.
    let huge = dir.join("huge.toml");
    std::fs::write(&huge, "[axes]\n\"controller.k2\" = { range = { start = 1.0, stop = 2.0, num = 100000000 } }\n")
        .unwrap();
    let out = agv(&["matrix", "plan", arg(&huge)]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("controller.k2") && stderr(&out).contains("num = 100000000"), "{}", stderr(&out));
    // 1000^3 = 1e9 cases from axes that are each allowed: refused by count, naming the limit and the option.
    let cube = dir.join("cube.toml");
    let axis = |key: &str| format!("\"{key}\" = {{ range = {{ start = 1.0, stop = 2.0, num = 1000 }} }}\n");
    std::fs::write(
        &cube,
        format!("[axes]\n{}{}{}", axis("controller.k1"), axis("controller.k2"), axis("controller.k3")),
    )
    .unwrap();
    let out = agv(&["matrix", arg(&cube), "--out", dir.join("cube").to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("1000000000 cases") && stderr(&out).contains("--max-cases"), "{}", stderr(&out));
    // The limit is the option's: 9 cases pass at 9, not at 8.
    let small = dir.join("small.toml");
    std::fs::write(&small, SMALL).unwrap();
    let out = agv(&["matrix", "plan", arg(&small), "--max-cases", "8"]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    let out = agv_ok(&["matrix", "plan", arg(&small), "--max-cases", "9"]);
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 9);
}

#[test]
fn the_matrix_says_its_size_and_an_estimate_before_it_runs() {
    let (dir, spec) = with_spec("estimate", SMALL);
    let out = agv_ok(&["matrix", arg(&spec), "--out", dir.join("m").to_str().unwrap(), "--jobs", "2"]);
    assert!(stderr(&out).contains("9 cases, 9 to run (about 0 s on 2 threads)"), "{}", stderr(&out));
}

/// The planned lines of SMALL in a folder, and the ledger lines that `agv matrix run` makes of them.
fn planned_and_run(dir: &std::path::Path) -> (Vec<u8>, Vec<u8>) {
    let spec = dir.join("spec-in.toml");
    std::fs::write(&spec, SMALL).unwrap();
    let folder = dir.join("m");
    let plan = agv_ok(&["matrix", "plan", arg(&spec), "--out", arg(&folder)]);
    let run = agv_with(&["matrix", "run", "--jobs", "2"], &plan.stdout);
    assert!(run.status.success(), "{}", stderr(&run));
    (plan.stdout, run.stdout)
}

#[test]
fn results_are_recorded_by_agv_each_case_once() {
    let dir = temp("record");
    let (plan, results) = planned_and_run(&dir);
    assert_eq!(String::from_utf8_lossy(&results).lines().count(), 9);
    let folder = dir.join("m");
    let f = arg(&folder);
    // Twice the same lines: each case is recorded once.
    let twice = [results.clone(), results.clone()].concat();
    let out = agv_with(&["matrix", "record", f], &twice);
    assert!(out.status.success(), "{}", stderr(&out));
    let ledger = std::fs::read_to_string(folder.join("results.jsonl")).unwrap();
    assert_eq!(ledger.lines().count(), 9, "{ledger}");
    // Now the plan is empty and the report can be written.
    let again = agv(&["matrix", "plan", folder.join("spec.toml").to_str().unwrap(), "--out", f]);
    assert!(again.status.success() && again.stdout.is_empty(), "{}", stderr(&again));
    assert!(agv(&["matrix", "report", f]).status.success());
    // A line that is not a ledger line is refused, and nothing of its batch is written.
    let out = agv_with(&["matrix", "record", f], b"{\"hash\": 3}\n");
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("result line 1"), "{}", stderr(&out));
    // A plan line whose scenario was edited is refused by its hash.
    let edited = String::from_utf8_lossy(&plan).replacen("\"k1\":5.0", "\"k1\":5.5", 1);
    let out = agv_with(&["matrix", "run"], edited.as_bytes());
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("its hash is"), "{}", stderr(&out));
}

#[test]
fn bad_ledger_lines_are_skipped_with_a_warning_and_valid_ones_kept() {
    let dir = temp("ledger");
    let (_, results) = planned_and_run(&dir);
    let folder = dir.join("m");
    let lines: Vec<&[u8]> = results.split_inclusive(|b| *b == b'\n').collect();
    // Line 2 is edited away, line 4 is bytes that are not UTF-8, and the file ends in a torn write of
    // invalid bytes.
    let mut ledger = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        match i {
            1 => ledger.extend_from_slice(b"this is not a ledger line\n"),
            3 => ledger.extend_from_slice(b"\xff\xfe{\"hash\"\n"),
            _ => ledger.extend_from_slice(line),
        }
    }
    ledger.extend_from_slice(b"{\"hash\":\"\xc3");
    std::fs::write(folder.join("results.jsonl"), &ledger).unwrap();
    let spec = folder.join("spec.toml");
    let out = agv_ok(&["matrix", "plan", arg(&spec), "--out", arg(&folder)]);
    let warnings = stderr(&out);
    assert!(warnings.contains("line 2: not a ledger line"), "{warnings}");
    assert!(warnings.contains("line 4: not UTF-8"), "{warnings}");
    assert!(warnings.contains("torn last line"), "{warnings}");
    // The two bad lines' cases are planned again; the 7 valid lines are kept, the torn tail is cut.
    assert_eq!(String::from_utf8_lossy(&out.stdout).lines().count(), 2);
    let kept = std::fs::read(folder.join("results.jsonl")).unwrap();
    assert!(kept.ends_with(b"\n") && kept.starts_with(lines[0]));
    let valid: usize = lines.iter().enumerate().filter(|(i, _)| *i != 1 && *i != 3).count();
    assert_eq!(valid, 7);
    for (i, line) in lines.iter().enumerate().filter(|(i, _)| *i != 1 && *i != 3) {
        assert!(kept.windows(line.len()).any(|w| w == *line), "valid line {} lost", i + 1);
    }
}
