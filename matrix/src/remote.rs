//! Cases run elsewhere over two streams: each case the ledger lacks goes out as a plan line (as `agv matrix
//! plan` writes them, with its stop criteria), and its ledger line (as `agv matrix run` writes them) comes back
//! in any order. A scheduler in between (`python -m agv_matrix tune`) hands the lines to its workers. Used by
//! `agv tune --remote`, whose search then runs where the cases run, with the same bytes.

use super::case::Case;
use super::error::MatrixError;
use super::ledger::Record;
use super::runner::RecordSource;
use super::spec::Spec;
use super::steps::PlannedCase;
use std::collections::HashMap;
use std::io::{BufRead, Write};
use std::sync::{Arc, Condvar, Mutex};

/// The records that came back, by case hash, and whether the stream has ended (and why).
#[derive(Default)]
struct Arrived {
    records: HashMap<String, Record>,
    ended: Option<String>,
}

/// A [`RecordSource`] that writes plan lines to `out` and waits for their ledger lines, read from another stream
/// on a thread of its own.
pub struct LineSource<W: Write + Send> {
    out: Mutex<W>,
    arrived: Arc<(Mutex<Arrived>, Condvar)>,
}

impl<W: Write + Send> LineSource<W> {
    /// Writes the cases to `out` and reads their records from `input` (until it ends).
    pub fn new(out: W, input: impl BufRead + Send + 'static) -> Self {
        let arrived = Arc::new((Mutex::new(Arrived::default()), Condvar::new()));
        let shared = Arc::clone(&arrived);
        std::thread::spawn(move || read_records(input, &shared));
        LineSource { out: Mutex::new(out), arrived }
    }
}

/// Files each ledger line of `input` by its hash, until the stream ends or a line is not a record.
fn read_records(input: impl BufRead, arrived: &(Mutex<Arrived>, Condvar)) {
    let mut ended = "the scheduler closed the stream of results".to_string();
    for (number, line) in input.lines().enumerate() {
        let parsed = line.map_err(|e| e.to_string()).and_then(|l| {
            (!l.trim().is_empty()).then(|| serde_json::from_str::<Record>(&l).map_err(|e| e.to_string())).transpose()
        });
        match parsed {
            Ok(None) => {}
            Ok(Some(record)) => {
                let mut state = arrived.0.lock().expect("results lock");
                state.records.insert(record.hash.clone(), record);
                arrived.1.notify_all();
            }
            Err(why) => {
                ended = format!("result line {}: {why}", number + 1);
                break;
            }
        }
    }
    arrived.0.lock().expect("results lock").ended = Some(ended);
    arrived.1.notify_all();
}

impl<W: Write + Send> RecordSource for LineSource<W> {
    fn record(&self, spec: &Spec, case: &Case) -> Result<Record, MatrixError> {
        {
            let mut out = self.out.lock().expect("output lock");
            serde_json::to_writer(&mut *out, &PlannedCase::of_spec_case(spec, case))
                .map_err(MatrixError::io("a case line"))?;
            writeln!(out).and_then(|()| out.flush()).map_err(MatrixError::io("the stream of cases"))?;
        }
        let (lock, arrived) = &*self.arrived;
        let mut state = lock.lock().expect("results lock");
        loop {
            // Kept, not taken: two threads may ask for one case (two cases of one scenario share a hash).
            if let Some(record) = state.records.get(&case.hash).cloned() {
                return Ok(record);
            }
            if let Some(why) = &state.ended {
                return Err(MatrixError::input(format!("case {}", case.id), format!("no result: {why}")));
            }
            state = arrived.wait(state).expect("results lock");
        }
    }
}
