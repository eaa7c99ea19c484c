//! The ledger `results.jsonl`: append-only, one JSON line per finished case, written and flushed as each case
//! finishes. A run killed at any moment loses at most the cases in flight; a torn last line is dropped when the
//! ledger is opened again.

use super::case::VERSION;
use agv_sim::Metrics;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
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

/// The records of a ledger file by hash (of this version), after dropping a torn last line from the file.
pub fn load(path: &Path) -> Result<HashMap<String, Record>, String> {
    let mut records = HashMap::new();
    let Ok(file) = OpenOptions::new().read(true).write(true).open(path) else {
        return Ok(records);
    };
    let mut good_length = 0u64;
    let mut reader = BufReader::new(&file);
    let mut line = String::new();
    loop {
        line.clear();
        let read = reader.read_line(&mut line).map_err(|e| format!("{}: {e}", path.display()))?;
        if read == 0 {
            break;
        }
        if !line.ends_with('\n') {
            break; // torn by a kill mid-write
        }
        let record: Record = serde_json::from_str(&line)
            .map_err(|e| format!("{}: line after byte {good_length}: {e}", path.display()))?;
        good_length += read as u64;
        if record.version == VERSION {
            records.insert(record.hash.clone(), record);
        }
    }
    if file.metadata().map_err(|e| e.to_string())?.len() != good_length {
        eprintln!("agv matrix: dropping a torn last line of {}", path.display());
        file.set_len(good_length).map_err(|e| format!("{}: {e}", path.display()))?;
    }
    Ok(records)
}

/// The ledger open for appending.
pub struct Ledger {
    file: File,
}

impl Ledger {
    /// Opens (or creates) the ledger for appending.
    pub fn open(path: &Path) -> Result<Ledger, String> {
        let mut file =
            OpenOptions::new().create(true).append(true).open(path).map_err(|e| format!("{}: {e}", path.display()))?;
        file.seek(std::io::SeekFrom::End(0)).map_err(|e| e.to_string())?;
        Ok(Ledger { file })
    }

    /// Appends one record as one line, in one write, and flushes it to the file.
    pub fn append(&mut self, record: &Record) -> Result<(), String> {
        let mut line = serde_json::to_string(record).map_err(|e| e.to_string())?;
        line.push('\n');
        self.file.write_all(line.as_bytes()).map_err(|e| format!("cannot write the ledger: {e}"))?;
        self.file.flush().map_err(|e| e.to_string())
    }
}
