//! The ledger `results.jsonl`: append-only, one JSON line per finished case, written and flushed as each case
//! finishes. A run killed at any moment loses at most the cases in flight; a torn last line is dropped when the
//! ledger is opened again.

use super::case::VERSION;
use crate::error::LedgerError;
use agv_sim::Metrics;
use serde::{Deserialize, Serialize};
use std::collections::{HashMap, HashSet};
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Seek, Write};
use std::path::Path;

/// How a case ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// It ran to its stop time.
    Ok,
    /// The controller or plant refused its parameters (the message says which).
    Refused,
    /// Its state turned non-finite, ran away from the path, or the simulation panicked.
    Diverged,
}

impl Status {
    /// As in cases.csv.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Refused => "refused",
            Status::Diverged => "diverged",
        }
    }
}

/// One ledger line.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Record {
    /// Content hash of the case (see [`super::case::hash`]): the key.
    pub hash: String,
    /// Program version that ran it.
    pub version: String,
    /// Id of the case in the run that ran it.
    pub id: String,
    /// How it ended.
    pub status: Status,
    /// Why it was refused or diverged; empty when ok.
    pub message: String,
    /// The metrics of an ok case.
    pub metrics: Option<Metrics>,
    /// Wall time (s) the case took: kept here only, so that the other files stay byte-identical.
    pub wall_time: f64,
}

impl Record {
    /// A record of this program version.
    pub fn new(
        hash: String,
        id: String,
        status: Status,
        message: String,
        metrics: Option<Metrics>,
        wall_time: f64,
    ) -> Self {
        Record { hash, version: VERSION.to_string(), id, status, message, metrics, wall_time }
    }
}

/// The record on one whole line of a ledger, or what is wrong with the line.
fn parse(line: &[u8]) -> Result<Record, String> {
    let text = std::str::from_utf8(line).map_err(|e| format!("not UTF-8 ({e})"))?;
    serde_json::from_str(text).map_err(|e| format!("not a ledger line ({e})"))
}

/// The records of a ledger file by hash (of this version), after dropping a torn last line from the file.
///
/// A whole line that is not a ledger line (an edit, a disk fault, bytes that are not UTF-8) is skipped with a
/// warning on stderr naming its line: its case runs again, and every valid line around it is kept. A last line
/// without its newline is a write torn by a kill: it is cut from the file, whatever its bytes.
pub fn load(path: &Path) -> Result<HashMap<String, Record>, LedgerError> {
    let mut records = HashMap::new();
    scan(path, &mut |record| {
        records.insert(record.hash.clone(), record);
    })?;
    Ok(records)
}

/// The case hashes of a ledger file (of this version), as [`load`] reads it, without keeping the records:
/// what a plan needs to know of a ledger.
pub fn hashes(path: &Path) -> Result<HashSet<String>, LedgerError> {
    let mut hashes = HashSet::new();
    scan(path, &mut |record| {
        hashes.insert(record.hash);
    })?;
    Ok(hashes)
}

/// Hands each record of this version in the ledger file to `take`, as [`load`] says.
fn scan(path: &Path, take: &mut dyn FnMut(Record)) -> Result<(), LedgerError> {
    let file = match OpenOptions::new().read(true).write(true).open(path) {
        Ok(file) => file,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(LedgerError::at(path)(e)),
    };
    let mut good_length = 0u64;
    let mut reader = BufReader::new(&file);
    let mut line = Vec::new();
    for number in 1.. {
        line.clear();
        let read = reader.read_until(b'\n', &mut line).map_err(LedgerError::at(path))?;
        if read == 0 || line.last() != Some(&b'\n') {
            break; // the end, or a line torn by a kill mid-write
        }
        good_length += read as u64;
        match parse(&line) {
            Ok(record) if record.version == VERSION => take(record),
            Ok(_) => {}
            Err(why) => eprintln!("agv matrix: {} line {number}: {why}; skipped, its case runs again", path.display()),
        }
    }
    if file.metadata().map_err(LedgerError::at(path))?.len() != good_length {
        eprintln!("agv matrix: dropping a torn last line of {}", path.display());
        file.set_len(good_length).map_err(LedgerError::at(path))?;
    }
    Ok(())
}

/// The ledger open for appending.
pub struct Ledger {
    file: File,
    path: std::path::PathBuf,
}

impl Ledger {
    /// Opens (or creates) the ledger for appending.
    pub fn open(path: &Path) -> Result<Ledger, LedgerError> {
        let mut file = OpenOptions::new().create(true).append(true).open(path).map_err(LedgerError::at(path))?;
        file.seek(std::io::SeekFrom::End(0)).map_err(LedgerError::at(path))?;
        Ok(Ledger { file, path: path.to_path_buf() })
    }

    /// Appends one record as one line, in one write, and flushes it to the file.
    pub fn append(&mut self, record: &Record) -> Result<(), LedgerError> {
        let mut line = serde_json::to_string(record).expect("records serialize");
        line.push('\n');
        self.file.write_all(line.as_bytes()).and_then(|()| self.file.flush()).map_err(LedgerError::at(&self.path))
    }
}
