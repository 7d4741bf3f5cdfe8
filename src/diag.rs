//! Diagnostics: where a record stood, the errors that end a run with their exit status, and the
//! warnings on stderr (`rot: warning:`), shown up to a limit per kind and then summarised.

use crate::rotation::Warning;
use std::fmt;
use std::io::{self, Write};

/// Where a record came from, for messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Location {
    /// The values on the command line.
    Arguments,
    /// A line of an input stream, from 1.
    Line(u64),
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Location::Arguments => Ok(()),
            Location::Line(n) => write!(f, "line {n}: "),
        }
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
        /// Where.
        at: Location,
        /// The kind of problem, for summaries: "bad value", "malformed CSV", ...
        kind: &'static str,
        /// What was wrong, and what to do.
        message: String,
    },
    /// A warning under `--strict` (exit 1).
    #[error("{at}{warning} (an error under --strict)")]
    Strict {
        /// Where.
        at: Location,
        /// The warning.
        warning: Warning,
    },
    /// Reading the input failed (exit 1).
    #[error("reading {what}: {source}")]
    Read {
        /// What was read.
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
            kind: "bad input",
            message: message.to_string(),
        }
    }

    /// Whether this error concerns one record, so that `--on-error skip|pass` may go on past it.
    pub fn is_record_error(&self) -> bool {
        matches!(
            self,
            Error::Input {
                at: Location::Line(_),
                ..
            } | Error::Strict { .. }
        )
    }

    /// The kind of a record error, for summaries.
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Input { kind, .. } => kind,
            Error::Strict { warning, .. } => warning.kind(),
            _ => "error",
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

/// How many messages of one kind are shown before the rest are only counted.
pub const SHOWN_PER_KIND: usize = 20;

/// The warnings and record errors of a run: shown on stderr up to a number per kind and then only
/// counted, warnings turned into errors under `--strict` or silenced under `--quiet`.
#[derive(Debug, Default)]
pub struct Diagnostics {
    quiet: bool,
    strict: bool,
    silent: bool,
    warnings: Vec<(&'static str, usize)>,
    errors: Vec<(&'static str, usize)>,
}

/// Counts one more of `kind` in `counts`, and says whether it is still to be shown.
fn count(counts: &mut Vec<(&'static str, usize)>, kind: &'static str) -> bool {
    let n = match counts.iter_mut().find(|(k, _)| *k == kind) {
        Some((_, n)) => n,
        None => {
            counts.push((kind, 0));
            &mut counts.last_mut().expect("just pushed").1
        }
    };
    *n += 1;
    *n <= SHOWN_PER_KIND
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

    /// Reports `warning` for the record at `at`; under `--strict` it is returned as an error.
    pub fn warn(&mut self, at: Location, warning: Warning) -> Result<(), Error> {
        if self.strict {
            return Err(Error::Strict { at, warning });
        }
        if !self.quiet && count(&mut self.warnings, warning.kind()) {
            message(&format!("warning: {at}{warning}"));
        }
        Ok(())
    }

    /// Reports a warning about the whole run (not about one record); under `--strict` it is an error.
    pub fn note(&mut self, text: &str) -> Result<(), Error> {
        if self.strict {
            return Err(Error::Usage(format!("{text} (--strict)")));
        }
        if !self.quiet {
            message(&format!("warning: {text}"));
        }
        Ok(())
    }

    /// Reports a bad record that the run goes on past (`--on-error skip|pass`).
    pub fn record_error(&mut self, error: &Error) {
        if count(&mut self.errors, error.kind()) && !self.silent {
            message(&format!("error: {error}"));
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

    /// Prints the summary of what was counted but not shown.
    pub fn finish(&self) {
        if self.silent {
            return;
        }
        for (label, counts) in [("warning", &self.warnings), ("error", &self.errors)] {
            for (kind, n) in counts {
                if *n > SHOWN_PER_KIND {
                    message(&format!(
                        "{label}: ... and {} more {kind} {label}s ({n} in all)",
                        n - SHOWN_PER_KIND
                    ));
                }
            }
        }
    }
}

/// Writes `rot: {text}` to stderr as one line; a failing stderr is ignored, as there is nowhere left
/// to report it.
pub fn message(text: &str) {
    let _ = writeln!(io::stderr().lock(), "rot: {text}");
}
