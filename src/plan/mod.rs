//! The plan of a run, settled once from the parsed arguments before any record is read (as
//! ripgrep's `HiArgs` from its low-level arguments): the options of forms, units, tolerances and
//! signs, and how to open the input ([`ReadSpec`]) and the output ([`WriteSpec`]). Reading and writing
//! are opened separately, so that a command may open two readers, or none. What the input says of
//! itself (its format, the form its columns or keys name) is found once, when it is opened.

mod read;
mod write;

pub use read::{Input, ReadSpec, NO_FORM};
pub use write::WriteSpec;

use crate::cli::{OnError, OutputArgs, ReportArgs, RotationArgs, SignPolicy, StreamArgs};
use crate::diag::{Diagnostics, Error};
use crate::form::{AngleOrder, Form, FormName, FormOptions, Output, OutputName};
use crate::frame::Frames;
use crate::io::{Format, Item, Writer};
use crate::rotation::{AngleUnit, EulerSequence};
use crate::stream::Run;
use std::path::{Path, PathBuf};

/// Everything a run needs, settled before any record is read.
pub struct Plan {
    /// How values are read and written.
    pub options: FormOptions,
    /// The sequence of `euler` and `t-euler`.
    pub seq: EulerSequence,
    /// Whether `quat` and `tq` are x y z w.
    pub scalar_last: bool,
    /// The order of the values of `euler` and `t-euler`, where by axis.
    pub angle_order: Option<AngleOrder>,
    /// The sign of output quaternions.
    pub sign: SignPolicy,
    /// Whether Euler angles are made continuous from record to record (`--euler-continuity`).
    pub euler_continuity: bool,
    /// What a bad record does.
    pub on_error: OnError,
    /// The threads a stream is converted on (one, but for the commands that take `-j`).
    pub threads: crate::parallel::Threads,
    /// The changes of axes of the rotations read.
    pub frames: Frames,
    /// The axes of the world and body frames that values are read in (what look-at: builds in).
    pub read_axes: [crate::rotation::AxisMap; 2],
    /// How the input is opened.
    pub read: ReadSpec,
    /// How the output is opened.
    pub write: WriteSpec,
}

/// Where the records of a run come from.
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// Values given on the command line: one record.
    Values(&'a [String]),
    /// `--file` or standard input.
    Stream,
}

impl<'a> Source<'a> {
    /// The values, or the stream where there are none.
    pub fn values_or_stream(values: &'a [String]) -> Source<'a> {
        if values.is_empty() {
            Source::Stream
        } else {
            Source::Values(values)
        }
    }
}

/// What the records of the input hold.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Holds {
    /// A rotation or pose in the form given, else in the one the input names, else (where the input
    /// names none: text, CSV columns named by `--columns`) in the fallback.
    Form {
        /// The form `--from` names.
        given: Option<Form>,
        /// The form of input that names none.
        fallback: Option<Form>,
    },
    /// The values of an item that is no form: vectors x y z (`Item::VECTOR`), pairs of them.
    Values(Item),
}

impl Holds {
    /// The form `--from` names, with no fallback.
    pub fn given(form: Option<Form>) -> Holds {
        Holds::Form {
            given: form,
            fallback: None,
        }
    }
}

/// Whether `path` is a file name rather than `-` (standard input or output).
fn named(path: &Option<PathBuf>) -> Option<&Path> {
    path.as_deref().filter(|p| p.as_os_str() != "-")
}

/// Whether two paths name one file (on Unix by its device and inode, so through links too).
fn same_file(a: &Path, b: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        let (Ok(a), Ok(b)) = (std::fs::metadata(a), std::fs::metadata(b)) else {
            return false;
        };
        a.is_file() && a.dev() == b.dev() && a.ino() == b.ino()
    }
    #[cfg(not(unix))]
    {
        a.canonicalize()
            .is_ok_and(|a| b.canonicalize().is_ok_and(|b| a == b))
    }
}

fn is_tsv(path: Option<&Path>) -> bool {
    path.and_then(Path::extension)
        .is_some_and(|e| e.eq_ignore_ascii_case("tsv"))
}

impl Plan {
    /// The plan of a command whose forms' values mean what `rotations` says, written as `output`
    /// says (a command without one of the groups passes its defaults), reporting as `report`,
    /// streaming as `stream`.
    pub fn new(
        rotations: &RotationArgs,
        output: &OutputArgs,
        report: &ReportArgs,
        stream: &StreamArgs,
    ) -> Result<Plan, Error> {
        if let Some(output) = named(&stream.out) {
            // Standard input, where it is a file, is that file (`rot ... --out f < f`).
            let input = named(&stream.file).unwrap_or(Path::new("/dev/stdin"));
            if same_file(input, output) {
                return Err(Error::usage(format!(
                    "--out {} is the file read: writing it would destroy what is read; write to another file",
                    output.display()
                )));
            }
        }
        Ok(Plan {
            options: FormOptions {
                unit: if rotations.degrees {
                    AngleUnit::Degrees
                } else {
                    AngleUnit::Radians
                },
                tolerance: rotations.tolerance,
                gimbal_tolerance: output.gimbal_tolerance,
                quat_sign: crate::rotation::QuatSign::Positive,
                passive: rotations.passive,
                project: output.project,
            },
            angle_order: match rotations.angle_order {
                Some(order) => {
                    order
                        .places(rotations.seq)
                        .map_err(|e| Error::usage(e.to_string()))?;
                    Some(order)
                }
                None => None,
            },
            frames: rotations.frames.settle()?,
            read_axes: rotations.frames.read_axes(),
            seq: rotations.seq,
            scalar_last: rotations.scalar_last,
            sign: output.quat_sign,
            euler_continuity: output.euler_continuity,
            on_error: stream.on_error,
            threads: crate::parallel::Threads::new(1, None),
            read: ReadSpec::new(stream, rotations.scalar_last)?,
            write: WriteSpec::new(stream, report.precision.map(usize::from)),
        })
    }

    /// The plan, its streams converted on the threads `threads` asks for.
    pub fn with_threads(self, threads: &crate::cli::ThreadArgs) -> Plan {
        Plan {
            threads: threads.threads(),
            ..self
        }
    }

    /// The form a name stands for, with the run's `--seq` and `--scalar-last`.
    pub fn form(&self, name: FormName) -> Form {
        name.resolve_by(self.seq, self.scalar_last, self.angle_order)
    }

    /// The run's handling of bad records and diagnostics, with the writer's note about the whole run.
    pub fn run<'a>(&self, diag: &'a mut Diagnostics, note: Option<String>) -> Run<'a> {
        Run {
            notes: note.into_iter().collect(),
            ..Run::new(diag, self.on_error)
        }
    }

    /// Opens the input of `source`, whose records hold `holds`.
    pub fn open(&self, source: Source, holds: Holds) -> Result<Input, Error> {
        let input = self.read.open(source, holds)?;
        let named = matches!(input.format, Format::Csv | Format::Json);
        if let Some(form) = input.form.filter(|f| named && f.angle_order().is_some()) {
            if !self.read.orders_values() {
                return Err(Error::usage(format!(
                    "--angle-order gives the axes of the values by their order, which the {} \
                     input's names for {form} already say (in the sequence's order); name the \
                     values in the order of --angle-order with {}, or drop --angle-order",
                    input.format.name(),
                    if input.format == Format::Csv {
                        "--columns"
                    } else {
                        "--key"
                    }
                )));
            }
        }
        Ok(input)
    }

    /// Checks that no input was asked for, for a command of literals only.
    pub fn no_input(&self) -> Result<(), Error> {
        self.read.none()
    }

    /// The form `quat` names: a quaternion in the order of `--scalar-last`.
    pub fn quat(&self) -> Form {
        Form::Quat(if self.scalar_last {
            crate::form::QuatOrder::ScalarLast
        } else {
            crate::form::QuatOrder::ScalarFirst
        })
    }

    /// The literals `texts` of a command that takes no stream operand, their warnings reported; `-`
    /// is refused with `dash`, which says what the command takes instead.
    pub fn literals(
        &self,
        texts: &[String],
        diag: &mut crate::diag::Diagnostics,
        dash: &str,
    ) -> Result<Vec<crate::literal::Literal>, Error> {
        texts
            .iter()
            .map(
                |text| match crate::literal::parse_operand(text, self.names(), &self.options)? {
                    crate::literal::Operand::Stream => Err(Error::usage(dash)),
                    crate::literal::Operand::Literal(literal) => {
                        diag.warn_if(crate::diag::Location::Arguments, literal.warning.clone())?;
                        Ok(literal)
                    }
                },
            )
            .collect()
    }

    /// How literals' names resolve.
    pub fn names(&self) -> crate::literal::Names {
        crate::literal::Names {
            seq: self.seq,
            scalar_last: self.scalar_last,
            angle_order: self.angle_order,
            read_axes: self.read_axes,
        }
    }

    /// Refuses an `--angle-order` that none of `forms` (those a run reads and writes) takes: it is
    /// for `euler` and `t-euler`, whose order `--seq` leaves open; `ypr`, `rpy` and the sequences'
    /// names say their own.
    pub fn check_angle_order_used(&self, forms: &[Form]) -> Result<(), Error> {
        match self.angle_order {
            Some(order) if forms.iter().all(|f| f.angle_order().is_none()) => {
                Err(Error::usage(format!(
                    "--angle-order {order} is for the forms euler and t-euler (in --seq), which \
                     this run neither reads nor writes; ypr, rpy and the sequences' names (ZYX, \
                     zxy) keep their own order: say --from euler or --to euler with --seq"
                )))
            }
            _ => Ok(()),
        }
    }

    /// The outputs: a trajectory output's poses, else what `to` names, else a trajectory input's
    /// poses (as the file has them), else `default`; and whether `--to all` was asked for.
    pub fn outputs(
        &self,
        to: &[OutputName],
        input: Format,
        default: Option<Output>,
    ) -> Result<(Vec<Output>, bool), Error> {
        let (outputs, all) = self.settle_outputs(to, input, default)?;
        let format = self.write.named_format().unwrap_or(input);
        let by_axis = outputs.iter().find_map(|o| match o {
            Output::Form(f) => f.angle_order().map(|order| (*f, order)),
            _ => None,
        });
        if let (Some((form, order)), true) = (by_axis, matches!(format, Format::Csv | Format::Json))
        {
            return Err(Error::usage(format!(
                "--angle-order {order} writes {form} by axis, which the {} names of {form}'s values \
                 (in the sequence's order) would mislabel; write text (-o text), or without \
                 --angle-order",
                format.name()
            )));
        }
        Ok((outputs, all))
    }

    fn settle_outputs(
        &self,
        to: &[OutputName],
        input: Format,
        default: Option<Output>,
    ) -> Result<(Vec<Output>, bool), Error> {
        if let Some(format) = self.write.named_format() {
            if let Some(form) = Form::of_trajectory(format) {
                if !to.is_empty() {
                    return Err(Error::usage(format!(
                        "{} output holds {form} poses; drop --to",
                        format.name()
                    )));
                }
                return Ok((vec![Output::Form(form)], false));
            }
        }
        if to.is_empty() {
            if let Some(form) = Form::of_trajectory(input) {
                return Ok((vec![Output::Form(form)], false));
            }
            return match default {
                Some(output) => Ok((vec![output], false)),
                None => Err(Error::usage(
                    "--to FORM is needed (or a trajectory output: -o tum, kitti or euroc)",
                )),
            };
        }
        let all = to.contains(&OutputName::All);
        let outputs = to
            .iter()
            .filter_map(|n| match n {
                OutputName::Form(f) => Some(Output::Form(self.form(*f))),
                OutputName::Other(o) => Some(*o),
                OutputName::All => None,
            })
            .collect();
        Ok((outputs, all))
    }

    /// Opens the writer of `items` for `input` (none: a command of literals only), and says what the
    /// run should warn about as a whole (timestamps dropped or made up).
    pub fn writer(
        &self,
        input: Option<&Input>,
        items: Vec<Item>,
        labelled: bool,
    ) -> Result<(Writer, Option<String>), Error> {
        self.write.open(input, items, labelled)
    }
}
