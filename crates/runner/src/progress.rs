//! Progress on the terminal: indicatif bars (overall and one per running task,
//! the task's bar showing the work of its current stage, points of a branch or
//! grid points of a forced map, with an ETA) on a TTY; plain lines otherwise, one
//! per stage and at most one about the work per [`LINE_EVERY`] and task; nothing
//! when quiet. Everything goes to stderr; results go only to files.

use std::io::IsTerminal;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, PoisonError};
use std::time::{Duration, Instant};

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

use crate::study::listener::Listener;
use crate::tasks::Task;

/// The least time between two plain lines about the work of one task.
pub const LINE_EVERY: Duration = Duration::from_secs(5);

/// A task's bar while the size of its stage's work is not known.
const SPINNER: &str = "  {spinner} {prefix}: {msg} {elapsed}";

/// A task's bar once the stage has said how much work it has.
const BAR: &str = "  {prefix}: {msg} {bar:20} {pos}/{len} {elapsed}, ETA {eta}";

/// How progress is shown.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Bars when stderr is a terminal, plain lines otherwise.
    Auto,
    /// Nothing.
    Quiet,
}

enum Display {
    Bars {
        multi: MultiProgress,
        overall: ProgressBar,
    },
    Lines,
    Quiet,
}

/// The progress of a whole run; shared by the worker threads.
pub struct Progress {
    display: Display,
    total: usize,
    done: AtomicUsize,
}

/// The progress of one running task.
pub struct TaskProgress<'a> {
    parent: &'a Progress,
    bar: Option<ProgressBar>,
    label: String,
    meter: Mutex<Meter>,
}

/// The work of a task's current stage: how much is done, since when, and when a
/// plain line about it was last printed.
#[derive(Debug)]
struct Meter {
    /// When the current stage began.
    since: Instant,
    /// Units done (the largest reported: parallel workers may report out of order).
    done: usize,
    /// Units in the stage (0 until the stage reports work).
    total: usize,
    /// When the last plain line about the work was printed (or the task began).
    line: Instant,
}

/// What a report of work changed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Change {
    /// Nothing (an older report arriving late).
    None,
    /// The work done grew.
    Position,
    /// The amount of work is new (the first report of a stage, or a new budget).
    Length,
}

impl Meter {
    fn new(now: Instant) -> Self {
        Self {
            since: now,
            done: 0,
            total: 0,
            line: now,
        }
    }

    /// A new stage began at `now`: its work is not known yet.
    fn restart(&mut self, now: Instant) {
        self.since = now;
        self.done = 0;
        self.total = 0;
    }

    /// `done` of `total` units are done.
    fn record(&mut self, done: usize, total: usize) -> Change {
        if total != self.total {
            self.total = total;
            self.done = done;
            Change::Length
        } else if done > self.done {
            self.done = done;
            Change::Position
        } else {
            Change::None
        }
    }

    /// The time left at `now`, at the mean rate of the stage so far; `None`
    /// before the first unit is done.
    fn eta(&self, now: Instant) -> Option<Duration> {
        if self.done == 0 {
            return None;
        }
        let left = self.total.saturating_sub(self.done) as f64 / self.done as f64;
        Some(now.saturating_duration_since(self.since).mul_f64(left))
    }

    /// Whether a plain line about the work may be printed at `now` (then it
    /// counts as printed).
    fn line_due(&mut self, now: Instant) -> bool {
        let due = now.saturating_duration_since(self.line) >= LINE_EVERY;
        if due {
            self.line = now;
        }
        due
    }
}

impl Progress {
    /// Progress over `total` tasks.
    pub fn new(mode: Mode, total: usize) -> Self {
        let display = match mode {
            Mode::Quiet => Display::Quiet,
            Mode::Auto if std::io::stderr().is_terminal() => {
                let multi = MultiProgress::with_draw_target(ProgressDrawTarget::stderr());
                let overall = multi.add(ProgressBar::new(total as u64));
                overall.set_style(
                    ProgressStyle::with_template("{bar:30} {pos}/{len} tasks, {elapsed}")
                        .unwrap_or_else(|_| ProgressStyle::default_bar()),
                );
                Display::Bars { multi, overall }
            }
            Mode::Auto => Display::Lines,
        };
        Self {
            display,
            total,
            done: AtomicUsize::new(0),
        }
    }

    /// Starts showing `task`.
    pub fn task(&self, task: &Task) -> TaskProgress<'_> {
        let label = format!("task {} ({})", task.id, task.label());
        let bar = match &self.display {
            Display::Bars { multi, .. } => {
                let bar = multi.add(ProgressBar::new_spinner());
                bar.set_style(style(SPINNER));
                bar.set_prefix(label.clone());
                bar.enable_steady_tick(Duration::from_millis(100));
                Some(bar)
            }
            Display::Lines | Display::Quiet => None,
        };
        TaskProgress {
            parent: self,
            bar,
            label,
            meter: Mutex::new(Meter::new(Instant::now())),
        }
    }

    /// Clears the bars.
    pub fn finish(&self) {
        if let Display::Bars { overall, .. } = &self.display {
            overall.finish_and_clear();
        }
    }

    /// Prints a line above the bars, or on its own.
    fn line(&self, text: &str) {
        match &self.display {
            Display::Bars { multi, .. } => {
                // Drawing fails only when stderr is gone; then there is no one to tell.
                let _ = multi.println(text);
            }
            Display::Lines => eprintln!("{text}"),
            Display::Quiet => {}
        }
    }
}

/// The style of a task's bar from `template` (both templates are valid).
fn style(template: &str) -> ProgressStyle {
    ProgressStyle::with_template(template).unwrap_or_else(|_| ProgressStyle::default_spinner())
}

/// `d` in whole seconds, as a plain line shows an ETA.
fn seconds(d: Duration) -> String {
    format!("{} s", d.as_secs_f64().round())
}

impl Listener for TaskProgress<'_> {
    fn stage(&self, what: &str) {
        self.meter().restart(Instant::now());
        match &self.bar {
            Some(bar) => {
                bar.set_style(style(SPINNER));
                bar.set_position(0);
                bar.reset_eta();
                bar.set_message(what.to_string());
            }
            None => self.parent.line(&format!("{}: {what}", self.label)),
        }
    }

    fn work(&self, done: usize, total: usize, unit: &str) {
        let now = Instant::now();
        let mut meter = self.meter();
        let change = meter.record(done, total);
        match &self.bar {
            Some(bar) => match change {
                Change::Length => {
                    bar.set_style(style(&BAR.replace("{len}", &format!("{{len}} {unit}"))));
                    bar.set_length(meter.total as u64);
                    bar.reset_eta();
                    bar.set_position(meter.done as u64);
                }
                Change::Position => bar.set_position(meter.done as u64),
                Change::None => {}
            },
            None if change != Change::None && meter.line_due(now) => {
                let eta = meter.eta(now).map_or_else(|| "?".into(), seconds);
                let (done, total) = (meter.done, meter.total);
                drop(meter);
                self.parent
                    .line(&format!("{}: {done}/{total} {unit}, ETA {eta}", self.label));
            }
            None => {}
        }
    }
}

impl TaskProgress<'_> {
    /// The meter (still usable after a panic elsewhere: it holds plain counters).
    fn meter(&self) -> std::sync::MutexGuard<'_, Meter> {
        self.meter.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The task ended; `summary` says how.
    pub fn finish(self, summary: &str) {
        let done = self.parent.done.fetch_add(1, Ordering::SeqCst) + 1;
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
        if let Display::Bars { overall, .. } = &self.parent.display {
            overall.inc(1);
        }
        self.parent.line(&format!(
            "[{done}/{}] {}: {summary}",
            self.parent.total, self.label
        ));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_meter_keeps_the_most_work_reported_and_restarts_with_a_stage() {
        let t0 = Instant::now();
        let mut m = Meter::new(t0);
        assert_eq!(m.record(1, 400), Change::Length);
        assert_eq!(m.record(3, 400), Change::Position);
        // A worker that finished earlier reports after a later one.
        assert_eq!(m.record(2, 400), Change::None);
        assert_eq!((m.done, m.total), (3, 400));
        // A new budget (another branch in the same stage) is a new length.
        assert_eq!(m.record(5, 900), Change::Length);
        assert_eq!((m.done, m.total), (5, 900));
        m.restart(t0 + Duration::from_secs(1));
        assert_eq!((m.done, m.total), (0, 0));
        assert_eq!(m.record(1, 900), Change::Length);
    }

    #[test]
    fn the_eta_is_the_time_left_at_the_mean_rate_of_the_stage() {
        let t0 = Instant::now();
        let mut m = Meter::new(t0);
        m.record(0, 100);
        assert_eq!(m.eta(t0 + Duration::from_secs(3)), None);
        m.record(25, 100);
        // 25 points in 10 s: 75 more take 30 s.
        assert_eq!(
            m.eta(t0 + Duration::from_secs(10)),
            Some(Duration::from_secs(30))
        );
        m.record(100, 100);
        assert_eq!(m.eta(t0 + Duration::from_secs(40)), Some(Duration::ZERO));
    }

    #[test]
    fn plain_lines_about_the_work_come_at_most_once_per_interval() {
        let t0 = Instant::now();
        let mut m = Meter::new(t0);
        let at = |s: f64| t0 + Duration::from_secs_f64(s);
        let printed: Vec<f64> = (0..=60)
            .map(|i| f64::from(i) * 0.5)
            .filter(|&s| m.line_due(at(s)))
            .collect();
        assert_eq!(printed, vec![5.0, 10.0, 15.0, 20.0, 25.0, 30.0]);
        // A new stage does not make the next line due sooner.
        m.restart(at(31.0));
        assert!(!m.line_due(at(34.0)));
        assert!(m.line_due(at(35.0)));
    }
}
