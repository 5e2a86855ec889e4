//! Progress of long commands on stderr: a bar on a terminal, plain periodic lines otherwise
//! (a log file or a pipe), so `rollout campaign all 2>log` records how far it got.

use indicatif::{ProgressBar, ProgressStyle};
use std::io::{IsTerminal, Write};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Least time between two plain progress lines, s.
const PLAIN_LINE_INTERVAL_S: f64 = 2.0;

/// The progress of `len` steps of one kind (`runs`, `landings`).
#[derive(Debug)]
pub struct Progress {
    what: String,
    unit: &'static str,
    len: u64,
    done: AtomicU64,
    started: Instant,
    /// On a terminal, the bar; otherwise `None` and plain lines.
    bar: Option<ProgressBar>,
    /// When the last plain line was printed.
    last_line: Mutex<Instant>,
}

impl Progress {
    /// Starts the progress of `len` steps named `unit`, labelled `what`.
    pub fn new(len: usize, what: &str, unit: &'static str) -> Self {
        let len = len as u64;
        let bar = std::io::stderr().is_terminal().then(|| {
            let bar = ProgressBar::new(len);
            let template = format!("{{msg:>22}} [{{bar:30}}] {{pos}}/{{len}} {unit} {{elapsed}}");
            if let Ok(style) = ProgressStyle::with_template(&template) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_message(what.to_owned());
            bar
        });
        let now = Instant::now();
        Self {
            what: what.to_owned(),
            unit,
            len,
            done: AtomicU64::new(0),
            started: now,
            bar,
            last_line: Mutex::new(now),
        }
    }

    /// One step done (callable from any thread).
    pub fn inc(&self) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        match &self.bar {
            Some(bar) => bar.inc(1),
            None => {
                let Ok(mut last) = self.last_line.lock() else {
                    return;
                };
                if last.elapsed() >= Duration::from_secs_f64(PLAIN_LINE_INTERVAL_S) {
                    *last = Instant::now();
                    self.line(done);
                }
            }
        }
    }

    /// All done: clears the bar, or prints the closing plain line.
    pub fn finish(&self) {
        match &self.bar {
            Some(bar) => bar.finish_and_clear(),
            None => self.line(self.done.load(Ordering::Relaxed)),
        }
    }

    fn line(&self, done: u64) {
        // A closed stderr loses the line; progress is never worth failing the command for.
        let _ = writeln!(
            std::io::stderr(),
            "{}: {done}/{} {} ({:.0} s)",
            self.what,
            self.len,
            self.unit,
            self.started.elapsed().as_secs_f64()
        );
    }
}
