//! The ledger `results.jsonl`: append-only, one JSON line per finished case, written and flushed as each case
//! finishes. A run killed at any moment loses at most the cases in flight; a torn last line is dropped when the
//! ledger is opened again.

use super::case::VERSION;
use crate::error::LedgerError;
use agv_sim::Metrics;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Seek, Write};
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
    /// Stopped early (`stop_early`) once a criterion was broken for good: never a pass.
    Stopped,
}

impl Status {
    /// As in cases.csv.
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Refused => "refused",
            Status::Diverged => "diverged",
            Status::Stopped => "stopped",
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

/// What is wrong with a line of a ledger.
#[derive(Debug, thiserror::Error)]
enum LineError {
    /// Its bytes are not text.
    #[error("not UTF-8 ({0})")]
    NotUtf8(#[from] std::str::Utf8Error),
    /// Its text is not a record.
    #[error("not a ledger line ({0})")]
    NotARecord(#[from] serde_json::Error),
}

/// The record on one whole line of a ledger, or what is wrong with the line.
fn parse(line: &[u8]) -> Result<Record, LineError> {
    Ok(serde_json::from_str(std::str::from_utf8(line)?)?)
}

/// The key a record is indexed by: the first 128 bits of its SHA-256, enough to tell 10^15 cases apart, in a
/// sixth of the memory of the hex text. A hash that is not 64 hex digits is no case's.
fn key(hash: &str) -> Option<u128> {
    (hash.len() == 64 && hash.bytes().all(|b| b.is_ascii_hexdigit()))
        .then(|| u128::from_str_radix(&hash[..32], 16).ok())
        .flatten()
}

/// The ledger file for reading and cutting, or none when there is none.
fn open_existing(path: &Path) -> Result<Option<File>, LedgerError> {
    match OpenOptions::new().read(true).write(true).open(path) {
        Ok(file) => Ok(Some(file)),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(LedgerError::at(path)(e)),
    }
}

/// Hands each record of this version in the ledger `file` to `take` with where its line lies, after dropping
/// a torn last line from the file.
///
/// A whole line that is not a ledger line (an edit, a disk fault, bytes that are not UTF-8) is skipped with a
/// warning on stderr naming its line: its case runs again, and every valid line around it is kept. A last line
/// without its newline is a write torn by a kill: it is cut from the file, whatever its bytes.
fn scan(file: &File, path: &Path, take: &mut dyn FnMut(Record, Span)) -> Result<u64, LedgerError> {
    let mut good_length = 0u64;
    let mut reader = BufReader::new(file);
    let mut line = Vec::new();
    for number in 1.. {
        line.clear();
        let read = reader.read_until(b'\n', &mut line).map_err(LedgerError::at(path))?;
        if read == 0 || line.last() != Some(&b'\n') {
            break; // the end, or a line torn by a kill mid-write
        }
        let span = Span { offset: good_length, length: read as u32 };
        good_length += read as u64;
        match parse(&line) {
            Ok(record) if record.version == VERSION => take(record, span),
            Ok(_) => {}
            Err(why) => eprintln!("agv matrix: {} line {number}: {why}; skipped, its case runs again", path.display()),
        }
    }
    if file.metadata().map_err(LedgerError::at(path))?.len() != good_length {
        eprintln!("agv matrix: dropping a torn last line of {}", path.display());
        file.set_len(good_length).map_err(LedgerError::at(path))?;
    }
    Ok(good_length)
}

/// Where a record's line lies in the ledger file (bytes).
#[derive(Clone, Copy, Debug)]
struct Span {
    offset: u64,
    length: u32,
}

/// The ledger open for appending, with an index of where each case's record lies: records are read back from
/// the file when asked for, so that memory holds about 40 bytes a case, not the record's 3 kB.
pub struct Ledger {
    file: File,
    path: std::path::PathBuf,
    index: HashMap<u128, Span>,
    end: u64,
}

impl Ledger {
    /// Opens (or creates) the ledger, dropping a torn last line and indexing every record of this version (the
    /// last line of a case wins).
    pub fn open(path: &Path) -> Result<Ledger, LedgerError> {
        let mut index = HashMap::new();
        let end = match open_existing(path)? {
            Some(file) => scan(&file, path, &mut |record, span| {
                if let Some(key) = key(&record.hash) {
                    index.insert(key, span);
                }
            })?,
            None => 0,
        };
        let file = OpenOptions::new().create(true).read(true).append(true).open(path).map_err(LedgerError::at(path))?;
        Ok(Ledger { file, path: path.to_path_buf(), index, end })
    }

    /// True when the ledger holds a record of the case with hash `hash`.
    pub fn contains(&self, hash: &str) -> bool {
        key(hash).is_some_and(|k| self.index.contains_key(&k))
    }

    /// How many cases the ledger holds.
    pub fn len(&self) -> usize {
        self.index.len()
    }

    /// True when the ledger holds no case.
    pub fn is_empty(&self) -> bool {
        self.index.is_empty()
    }

    /// The record of the case with hash `hash`, read from the file; none when the ledger lacks it.
    pub fn get(&mut self, hash: &str) -> Result<Option<Record>, LedgerError> {
        let Some(span) = key(hash).and_then(|k| self.index.get(&k).copied()) else { return Ok(None) };
        let mut line = vec![0; span.length as usize];
        self.file
            .seek(std::io::SeekFrom::Start(span.offset))
            .and_then(|_| self.file.read_exact(&mut line))
            .map_err(LedgerError::at(&self.path))?;
        let record = parse(&line).map_err(|why| {
            let changed = format!("the line at byte {} changed since it was read: {why}", span.offset);
            LedgerError::at(&self.path)(std::io::Error::new(std::io::ErrorKind::InvalidData, changed))
        })?;
        Ok((record.hash == hash).then_some(record))
    }

    /// Appends one record as one line, in one write, flushes it to the file and indexes it.
    pub fn append(&mut self, record: &Record) -> Result<(), LedgerError> {
        let mut line = serde_json::to_string(record).expect("records serialize");
        line.push('\n');
        self.file.write_all(line.as_bytes()).and_then(|()| self.file.flush()).map_err(LedgerError::at(&self.path))?;
        if let Some(key) = key(&record.hash) {
            self.index.insert(key, Span { offset: self.end, length: line.len() as u32 });
        }
        self.end += line.len() as u64;
        Ok(())
    }
}
