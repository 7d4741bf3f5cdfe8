//! Diagnostics: where a record stood, the errors that end a run with their exit status, the warnings,
//! and how both reach stderr (`rot: warning:`, `rot: error:`): each kind of warning once, with its
//! line, and at the end a summary of each kind with its count and its worst case; bad records up to a
//! limit per kind, then counted.

use crate::format::{short, shortest};
use crate::rotation;
use std::fmt;
use std::io::{self, Write};

/// Where a record came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// The values on the command line.
    Arguments,
    /// A line of the input stream, from 1.
    Line(u64),
    /// A line of the second of two input streams, from 1.
    Second(u64),
    /// A line of a named file of several read (the two trajectories compared), from 1.
    Of(u64, &'static str),
}

impl Location {
    /// The name of a file for [`Location::Of`], kept for the rest of the run (once for each name).
    pub fn intern(name: &str) -> &'static str {
        static NAMES: std::sync::Mutex<Vec<&'static str>> = std::sync::Mutex::new(Vec::new());
        let mut names = NAMES.lock().unwrap_or_else(|e| e.into_inner());
        match names.iter().find(|n| **n == name) {
            Some(n) => n,
            None => {
                let n: &'static str = Box::leak(name.to_string().into_boxed_str());
                names.push(n);
                n
            }
        }
    }
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Arguments => Ok(()),
            Location::Line(n) => write!(f, "line {n}: "),
            Location::Second(n) => write!(f, "line {n} of the second input: "),
            Location::Of(n, name) => write!(f, "line {n} of {name}: "),
        }
    }
}

/// The kinds of bad input, for the summaries of `--on-error skip|pass`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorKind {
    /// A value that is not a number, or not of its place.
    BadValue,
    /// The wrong number of values.
    WrongCount,
    /// A CSV record that cannot be split.
    MalformedCsv,
    /// A JSON record that cannot be read.
    MalformedJson,
    /// Values that are no rotation.
    NotARotation,
    /// Values that are no pose.
    NotAPose,
    /// A rotation or pose in space that a planar form cannot hold.
    OutOfPlane,
    /// Input that is wrong as a whole.
    BadInput,
    /// A warning, turned into an error by `--strict`.
    Strict(WarningKind),
}

impl fmt::Display for ErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            ErrorKind::BadValue => "bad value",
            ErrorKind::WrongCount => "wrong number of values",
            ErrorKind::MalformedCsv => "malformed CSV",
            ErrorKind::MalformedJson => "malformed JSON",
            ErrorKind::NotARotation => "not a rotation",
            ErrorKind::NotAPose => "not a pose",
            ErrorKind::OutOfPlane => "not in the plane",
            ErrorKind::BadInput => "bad input",
            ErrorKind::Strict(w) => w.name(),
        })
    }
}

/// What ends a run.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The command line asks for something that cannot be done (exit 2).
    #[error("{0}")]
    Usage(String),
    /// Input that is not a rotation, or not readable as one (exit 1).
    #[error("{at}{message}")]
    Input {
        at: Location,
        /// The kind of problem, for summaries.
        kind: ErrorKind,
        /// What was wrong, and what to do.
        message: String,
    },
    /// A warning under `--strict` (exit 1).
    #[error("{at}{warning} (an error under --strict)")]
    Strict { at: Location, warning: Warning },
    /// Reading the input failed (exit 1).
    #[error("reading {what}: {source}")]
    Read {
        /// What was read.
        what: String,
        /// Why it failed.
        source: io::Error,
    },
    /// The output file could not be made (exit 1).
    #[error("writing {what}: {source}")]
    Create {
        what: String,
        /// Why it failed.
        source: io::Error,
    },
    /// Writing the output failed (exit 1; a closed pipe ends the run quietly with 0).
    #[error("writing the output: {0}")]
    Write(#[from] io::Error),
}

impl Error {
    /// An input error at `at` that concerns the whole input (not one record).
    pub fn input(at: Location, message: impl fmt::Display) -> Error {
        Error::Input {
            at,
            kind: ErrorKind::BadInput,
            message: message.to_string(),
        }
    }

    /// An error of the record at `at`.
    pub fn record(at: Location, kind: ErrorKind, message: impl fmt::Display) -> Error {
        Error::Input {
            at,
            kind,
            message: message.to_string(),
        }
    }

    /// A usage error.
    pub fn usage(message: impl Into<String>) -> Error {
        Error::Usage(message.into())
    }

    /// The same error, its location moved by `place` (to the second of two inputs).
    pub fn relocated(self, place: impl Fn(Location) -> Location) -> Error {
        match self {
            Error::Input { at, kind, message } => Error::Input {
                at: place(at),
                kind,
                message,
            },
            Error::Strict { at, warning } => Error::Strict {
                at: place(at),
                warning,
            },
            e => e,
        }
    }

    /// Whether this error concerns one record, so that `--on-error skip|pass` may go on past it.
    pub fn is_record_error(&self) -> bool {
        match self {
            Error::Input { at, .. } | Error::Strict { at, .. } => *at != Location::Arguments,
            _ => false,
        }
    }

    /// The kind of a record error, for summaries.
    pub fn kind(&self) -> ErrorKind {
        match self {
            Error::Input { kind, .. } => *kind,
            Error::Strict { warning, .. } => ErrorKind::Strict(warning.kind()),
            _ => ErrorKind::BadInput,
        }
    }

    /// The exit status this error ends the run with; `None` for a closed pipe, which is no error.
    pub fn exit_code(&self) -> Option<u8> {
        match self {
            Error::Usage(_) => Some(2),
            Error::Write(e) if e.kind() == io::ErrorKind::BrokenPipe => None,
            _ => Some(1),
        }
    }
}

/// The kinds of warning, each shown once and then summarised.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum WarningKind {
    /// [`rotation::Warning::NonOrthogonal`].
    NonOrthogonal,
    /// [`rotation::Warning::NonUnitQuaternion`].
    NonUnitQuaternion,
    /// [`rotation::Warning::NonUnitComplex`].
    NonUnitComplex,
    /// [`rotation::Warning::Projected`].
    Projected,
    /// [`rotation::Warning::GimbalLock`].
    GimbalLock,
    /// [`Warning::LargeAngle`].
    LargeAngle,
    /// [`Warning::StampOrder`].
    StampOrder,
    /// [`Warning::StampUnit`].
    StampUnit,
    /// [`Warning::StampRounded`].
    StampRounded,
}

impl WarningKind {
    /// Its name in summaries.
    pub fn name(&self) -> &'static str {
        match self {
            WarningKind::NonOrthogonal => "non-orthogonal matrix",
            WarningKind::NonUnitQuaternion => "non-unit quaternion",
            WarningKind::NonUnitComplex => "non-unit complex number",
            WarningKind::Projected => "projected to the plane",
            WarningKind::GimbalLock => "gimbal lock",
            WarningKind::LargeAngle => "angle past a turn",
            WarningKind::StampOrder => "timestamp out of order",
            WarningKind::StampUnit => "timestamp in another unit",
            WarningKind::StampRounded => "timestamp rounded",
        }
    }
}

/// Input that was accepted, but is not quite what it claims to be, or output that should be read with
/// care. Every variant says what was done about it.
#[derive(Clone, Debug, PartialEq)]
pub enum Warning {
    /// What the core says of a rotation.
    Rotation(rotation::Warning),
    /// An angle of more than a turn, read as radians: most often degrees without their unit.
    LargeAngle { value: f64 },
    /// A timestamp that is not later than the one before it.
    StampOrder {
        /// The timestamp, as written.
        stamp: Box<str>,
        /// The one before.
        previous: Box<str>,
    },
    /// A timestamp of seconds that looks like a smaller unit.
    StampUnit {
        /// The timestamp, as written.
        stamp: Box<str>,
        /// The unit it looks like.
        looks_like: &'static str,
    },
    /// A timestamp with digits past the nanosecond, rounded to the nearest.
    StampRounded {
        /// The timestamp, as written.
        stamp: Box<str>,
    },
}

impl Warning {
    /// The kind of warning.
    pub fn kind(&self) -> WarningKind {
        match self {
            Warning::Rotation(rotation::Warning::NonOrthogonal { .. }) => {
                WarningKind::NonOrthogonal
            }
            Warning::Rotation(rotation::Warning::NonUnitQuaternion { .. }) => {
                WarningKind::NonUnitQuaternion
            }
            Warning::Rotation(rotation::Warning::NonUnitComplex { .. }) => {
                WarningKind::NonUnitComplex
            }
            Warning::Rotation(rotation::Warning::Projected { .. }) => WarningKind::Projected,
            Warning::Rotation(rotation::Warning::GimbalLock { .. }) => WarningKind::GimbalLock,
            Warning::LargeAngle { .. } => WarningKind::LargeAngle,
            Warning::StampOrder { .. } => WarningKind::StampOrder,
            Warning::StampUnit { .. } => WarningKind::StampUnit,
            Warning::StampRounded { .. } => WarningKind::StampRounded,
        }
    }

    /// How bad it is, where cases of a kind differ (larger is worse): what the summary names the worst
    /// case by.
    fn severity(&self) -> Option<f64> {
        match self {
            Warning::Rotation(rotation::Warning::NonOrthogonal { error, .. }) => Some(*error),
            Warning::Rotation(rotation::Warning::NonUnitQuaternion { norm, .. }) => {
                Some((norm - 1.0).abs())
            }
            Warning::Rotation(rotation::Warning::NonUnitComplex { norm, .. }) => {
                Some((norm - 1.0).abs())
            }
            Warning::Rotation(rotation::Warning::Projected {
                roll_pitch: [roll, pitch],
                ..
            }) => Some(roll.abs().max(pitch.abs())),
            Warning::Rotation(rotation::Warning::GimbalLock { uncertainty, .. }) => {
                Some(*uncertainty)
            }
            Warning::LargeAngle { value } => Some(value.abs()),
            Warning::StampOrder { .. }
            | Warning::StampUnit { .. }
            | Warning::StampRounded { .. } => None,
        }
    }
}

impl From<rotation::Warning> for Warning {
    fn from(w: rotation::Warning) -> Warning {
        Warning::Rotation(w)
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Warning::Rotation(w) => write!(f, "{w}"),
            Warning::LargeAngle { value } => write!(
                f,
                "the angle {} is read as radians, more than a turn ({}°); for degrees give -d, or \
                 write it with its unit: {}deg",
                shortest(*value),
                short(value.to_degrees()),
                shortest(*value)
            ),
            Warning::StampOrder { stamp, previous } => write!(
                f,
                "the timestamp {stamp} is not after the one before it ({previous}): the poses are \
                 not in time order, or one is there twice"
            ),
            Warning::StampUnit { stamp, looks_like } => write!(
                f,
                "the timestamp {stamp} looks like {looks_like}, but is read as seconds (as seconds \
                 it is past the year 5000); --stamp-unit ns reads nanoseconds"
            ),
            Warning::StampRounded { stamp } => write!(
                f,
                "the timestamp {stamp} has digits past the nanosecond, which the output cannot hold: \
                 rounded to the nearest nanosecond"
            ),
        }
    }
}

/// How many bad records of one kind are shown before the rest are only counted.
pub const SHOWN_PER_KIND: usize = 20;

/// The warnings of one kind so far: how many, and the worst (or first).
#[derive(Debug)]
struct Tally {
    kind: WarningKind,
    count: usize,
    worst: (Location, Warning),
}

/// The warnings and record errors of a run: each kind of warning shown once and summarised at the
/// end, bad records shown up to [`SHOWN_PER_KIND`] per kind and then counted; warnings turned into
/// errors under `--strict` or silenced under `--quiet`.
#[derive(Debug, Default)]
pub struct Diagnostics {
    quiet: bool,
    strict: bool,
    silent: bool,
    warnings: Vec<Tally>,
    errors: Vec<(ErrorKind, usize)>,
    /// Where messages are kept rather than printed (for tests), where they are.
    captured: Option<Vec<String>>,
    /// Where the diagnostics are recorded to be given later, in order (by a parallel run's
    /// worker): what was reported.
    recorded: Option<Vec<Event>>,
}

/// A warning or a bad record, as recorded by [`Diagnostics::recording`].
#[derive(Debug)]
pub enum Event {
    /// A warning of the record at a location.
    Warn(Location, Warning),
    /// A bad record gone past: its kind and its message.
    RecordError(ErrorKind, String),
}

impl Diagnostics {
    /// Warnings are silenced when `quiet`, and are errors when `strict`.
    pub fn new(quiet: bool, strict: bool) -> Diagnostics {
        Diagnostics {
            quiet,
            strict,
            ..Diagnostics::default()
        }
    }

    /// Diagnostics that count everything and print nothing, for library use.
    pub fn silent() -> Diagnostics {
        Diagnostics {
            quiet: true,
            silent: true,
            ..Diagnostics::default()
        }
    }

    /// Diagnostics as [`Diagnostics::new`] that keep their messages (as [`message`] would print
    /// them, without `rot: `) rather than print them, for tests to read.
    pub fn capturing(quiet: bool, strict: bool) -> Diagnostics {
        Diagnostics {
            captured: Some(Vec::new()),
            ..Diagnostics::new(quiet, strict)
        }
    }

    /// The messages kept by [`Diagnostics::capturing`] diagnostics.
    pub fn captured(&self) -> &[String] {
        self.captured.as_deref().unwrap_or_default()
    }

    /// Diagnostics that record warnings and bad records, to be given in order by
    /// [`Diagnostics::replay`] (those of a parallel run's worker); warnings are errors when `strict`,
    /// as they are of the run.
    pub fn recording(strict: bool) -> Diagnostics {
        Diagnostics {
            strict,
            recorded: Some(Vec::new()),
            ..Diagnostics::default()
        }
    }

    /// What was recorded since the last call, in order.
    pub fn take_recorded(&mut self) -> Vec<Event> {
        self.recorded
            .as_mut()
            .map(std::mem::take)
            .unwrap_or_default()
    }

    /// Gives the recorded `events`, in order, as if reported here.
    pub fn replay(&mut self, events: Vec<Event>) {
        for event in events {
            match event {
                // (Under --strict, a warning was recorded as the error it is.)
                Event::Warn(at, warning) => drop(self.warn(at, warning)),
                Event::RecordError(kind, text) => self.bad_record(kind, &text),
            }
        }
    }

    /// Reports `warning` for the record at `at`; under `--strict` it is returned as an error.
    pub fn warn(&mut self, at: Location, warning: impl Into<Warning>) -> Result<(), Error> {
        let warning = warning.into();
        if self.strict {
            return Err(Error::Strict { at, warning });
        }
        if let Some(recorded) = &mut self.recorded {
            recorded.push(Event::Warn(at, warning));
            return Ok(());
        }
        let kind = warning.kind();
        match self.warnings.iter_mut().find(|t| t.kind == kind) {
            Some(tally) => {
                tally.count += 1;
                if warning.severity() > tally.worst.1.severity() {
                    tally.worst = (at, warning);
                }
            }
            None => {
                if !self.quiet {
                    say(&mut self.captured, &format!("warning: {at}{warning}"));
                }
                self.warnings.push(Tally {
                    kind,
                    count: 1,
                    worst: (at, warning),
                });
            }
        }
        Ok(())
    }

    /// Reports `warning`, where there is one.
    #[inline(always)]
    pub fn warn_if(
        &mut self,
        at: Location,
        warning: Option<impl Into<Warning>>,
    ) -> Result<(), Error> {
        match warning {
            Some(w) => self.warn(at, w),
            None => Ok(()),
        }
    }

    /// Reports a warning about the whole run (not about one record); under `--strict` it is an error
    /// of the input (exit 1).
    pub fn note(&mut self, text: &str) -> Result<(), Error> {
        if self.strict {
            return Err(Error::input(
                Location::Arguments,
                format!("{text} (an error under --strict)"),
            ));
        }
        if !self.quiet {
            say(&mut self.captured, &format!("warning: {text}"));
        }
        Ok(())
    }

    /// Says what a run did that its user may want to know and may not expect (how many poses of a
    /// trajectory found a partner): not a warning, so never an error; silenced with `--quiet`.
    pub fn inform(&mut self, text: &str) {
        if !self.quiet {
            say(&mut self.captured, text);
        }
    }

    /// Reports a bad record that the run goes on past (`--on-error skip|pass`).
    pub fn record_error(&mut self, error: &Error) {
        match &mut self.recorded {
            Some(recorded) => recorded.push(Event::RecordError(error.kind(), error.to_string())),
            None => self.bad_record(error.kind(), error),
        }
    }

    /// Counts a bad record of `kind`, whose message is `text`, showing it where fewer of its kind
    /// were.
    fn bad_record(&mut self, kind: ErrorKind, text: &dyn fmt::Display) {
        let n = match self.errors.iter_mut().find(|(k, _)| *k == kind) {
            Some((_, n)) => n,
            None => {
                self.errors.push((kind, 0));
                &mut self.errors.last_mut().expect("just pushed").1
            }
        };
        *n += 1;
        if *n <= SHOWN_PER_KIND && !self.silent {
            say(&mut self.captured, &format!("error: {text}"));
        }
    }

    /// How many bad records were gone past.
    pub fn record_errors(&self) -> usize {
        self.errors.iter().map(|(_, n)| n).sum()
    }

    /// Whether bad records make the run fail although it went on (`--strict`).
    pub fn strict(&self) -> bool {
        self.strict
    }

    /// Prints the summaries: each kind of warning given more than once, with its count and its worst
    /// case, and the bad records counted but not shown.
    pub fn finish(&mut self) {
        if self.silent {
            return;
        }
        let mut captured = self.captured.take();
        if !self.quiet {
            for t in self.warnings.iter().filter(|t| t.count > 1) {
                let (at, worst) = &t.worst;
                let (kind, count) = (t.kind.name(), t.count);
                say(
                    &mut captured,
                    &match (worst.severity(), at) {
                        (Some(_), Location::Arguments) => {
                            format!("warning: {kind}: {count} times in all; the worst: {worst}")
                        }
                        (Some(_), _) => {
                            format!(
                                "warning: {kind}: {count} times in all; the worst at {at}{worst}"
                            )
                        }
                        (None, _) => format!(
                            "warning: {kind}: {count} times in all, the first at {}",
                            at.to_string().trim_end_matches([':', ' '])
                        ),
                    },
                );
            }
        }
        for (kind, n) in &self.errors {
            if *n > SHOWN_PER_KIND {
                say(
                    &mut captured,
                    &format!(
                        "error: ... and {} more {kind} errors ({n} in all)",
                        n - SHOWN_PER_KIND
                    ),
                );
            }
        }
        self.captured = captured;
    }
}

/// Keeps `text` in `captured`, where messages are kept, else prints it.
fn say(captured: &mut Option<Vec<String>>, text: &str) {
    match captured {
        Some(kept) => kept.push(text.to_string()),
        None => message(text),
    }
}

/// Writes `rot: {text}` to stderr as one line; a failing stderr is ignored, as there is nowhere left
/// to report it.
pub fn message(text: &str) {
    let _ = writeln!(io::stderr().lock(), "rot: {text}");
}
