//! Progress of a matrix run: an indicatif bar (cases done of total, failures, ETA) on a terminal, plain
//! periodic lines otherwise (a CI log, a pipe).

use indicatif::{ProgressBar, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Seconds between plain progress lines.
const LINE_PERIOD: Duration = Duration::from_secs(5);

/// Counts finished cases and failures, and shows them.
pub struct Progress {
    bar: Option<ProgressBar>,
    done: AtomicU64,
    failed: AtomicU64,
    total: AtomicU64,
    last_line: Mutex<Instant>,
    start: Instant,
}

impl Progress {
    /// Progress over `total` cases to run (more may be added, e.g. by the boundary search).
    pub fn new(total: u64) -> Progress {
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(total);
            bar.set_style(
                ProgressStyle::with_template("{bar:40} {pos}/{len} cases, {msg} [{elapsed_precise}, ETA {eta}]")
                    .expect("valid template"),
            );
            bar
        });
        Progress {
            bar,
            done: AtomicU64::new(0),
            failed: AtomicU64::new(0),
            total: AtomicU64::new(total),
            last_line: Mutex::new(Instant::now()),
            start: Instant::now(),
        }
    }

    /// More cases to run.
    pub fn add(&self, cases: u64) {
        let total = self.total.fetch_add(cases, Ordering::Relaxed) + cases;
        if let Some(bar) = &self.bar {
            bar.set_length(total);
        }
    }

    /// One case finished; `failed` when it did not pass.
    pub fn finished(&self, failed: bool) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        let failures = self.failed.fetch_add(u64::from(failed), Ordering::Relaxed) + u64::from(failed);
        match &self.bar {
            Some(bar) => {
                bar.set_position(done);
                bar.set_message(format!("{failures} failing"));
            }
            None => {
                let mut last = self.last_line.lock().expect("progress lock");
                if last.elapsed() >= LINE_PERIOD {
                    *last = Instant::now();
                    let total = self.total.load(Ordering::Relaxed);
                    eprintln!(
                        "agv matrix: {done}/{total} cases run, {failures} failing, {:.0} s",
                        self.start.elapsed().as_secs_f64()
                    );
                }
            }
        }
    }

    /// Ends the bar and says how many ran.
    pub fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
        let done = self.done.load(Ordering::Relaxed);
        eprintln!(
            "agv matrix: ran {done} cases in {:.1} s ({} failing)",
            self.start.elapsed().as_secs_f64(),
            self.failed.load(Ordering::Relaxed)
        );
    }
}
