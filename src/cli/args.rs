//! The groups of options, each defined once and flattened into the commands that use it: a command
//! takes only the options it acts on, so that one it would ignore is a usage error.

use crate::form::layout::listed_names;
use crate::form::table::{ALL, OUTPUT_ONLY};
use crate::form::{AngleOrder, FormName, FormNameError, OutputName};
use crate::frame::Change;
use crate::io::stamp::StampUnit;
use crate::io::Format;
use crate::rotation::EulerSequence;
use crate::value::parse_plain;
use clap::builder::PossibleValue;
use clap::{Args, FromArgMatches};
use std::path::PathBuf;

/// `--from`: the form read.
#[derive(Args, Debug)]
#[command(next_help_heading = "Forms")]
pub struct FromArg {
    /// The form of the input (forms below) [default: the form the input names: CSV columns, JSON
    /// keys, a trajectory format; for text, quat where - is an operand]
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,
}

/// `--to` and `--rotation-only`: the forms written.
#[derive(Args, Debug)]
#[command(next_help_heading = "Forms")]
pub struct ToArgs {
    /// The forms of the output, comma-separated or repeated; their values share each output record
    /// (implied by a trajectory output: -o tum, kitti, euroc)
    #[arg(
        long,
        short = 't',
        value_name = "FORM",
        value_parser = output_names(),
        hide_possible_values = true,
        value_delimiter = ','
    )]
    pub to: Vec<OutputName>,

    /// Write a pose in a rotation form, dropping its translation
    #[arg(long)]
    pub rotation_only: bool,
}

/// What the values of forms mean: `--seq` and `--scalar-last` (what the names `euler`, `quat`, `tq`
/// and `t-euler` leave open) and `--degrees`, on input and output alike, and `--tolerance` of the
/// input; every command that reads rotations has them. Their defaults are a command's without them.
#[derive(Args, Debug)]
#[command(next_help_heading = "Forms")]
pub struct RotationArgs {
    /// Euler sequence of the forms euler and t-euler: uppercase intrinsic, lowercase extrinsic
    #[arg(long, value_name = "SEQ", default_value = "ZYX", value_parser = sequence_names(), hide_possible_values = true,
          long_help = "Euler sequence of the forms euler and t-euler: three of X, Y, Z with no two \
neighbours equal; uppercase intrinsic (each turn about the axes already turned), lowercase extrinsic \
(about the fixed axes). ZYX (the default) is yaw, pitch, roll: R = Rz(yaw)·Ry(pitch)·Rx(roll). Sequence \
names are also forms of their own (--from ZYX --to xyz).")]
    pub seq: EulerSequence,

    /// Quaternions of the forms quat and tq are x y z w (ROS, TUM, scipy) rather than w x y z, on input
    /// and output alike (wxyz and xyzw are quaternions in one order, whatever this says)
    #[arg(long)]
    pub scalar_last: bool,

    /// Angles in degrees, for input and output (a value's own suffix still wins)
    #[arg(long, short = 'd')]
    pub degrees: bool,

    /// The values of the forms euler and t-euler by axis rather than in --seq's order: x, y, z once
    /// each, in the order the values come, - before an angle counted the other way (xyz)
    #[arg(long, value_name = "AXES", allow_hyphen_values = true, long_help = ANGLE_ORDER_HELP)]
    pub angle_order: Option<AngleOrder>,

    /// Matrices are frame transformations C = Rᵀ (passive, as DCMs), and pose matrices the
    /// transformation of coordinates [C, −C t]; quaternions and Euler angles are the same numbers
    #[arg(long)]
    pub passive: bool,

    /// Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion (or complex number), accepted
    /// without a warning; and the largest tilt (radians) and height |tz| of a rotation or pose in
    /// space written in a planar form
    #[arg(long, value_name = "TOL", default_value = "1e-5", value_parser = parse_tolerance, help_heading = "Validation")]
    pub tolerance: f64,

    #[command(flatten)]
    pub frames: FrameArgs,
}

/// `--world`, `--body` and `--axes`: the changes of axes of the rotations a command writes (or
/// reports on). Every command that reads rotations has them.
#[derive(Args, Debug, Default)]
#[command(next_help_heading = "Frames")]
pub struct FrameArgs {
    /// Re-express the reference frame: from one axis convention to another (enu:ned)
    #[arg(long, value_name = "FROM:TO", help_heading = "Frames", long_help = FRAMES_HELP)]
    pub world: Option<Change>,

    /// Re-express the moving frame: from one axis convention to another (flu:frd, opencv:opengl)
    #[arg(long, value_name = "FROM:TO", help_heading = "Frames")]
    pub body: Option<Change>,

    /// Re-express both frames at once: the same as --world FROM:TO --body FROM:TO (unity:ros)
    #[arg(long, value_name = "FROM:TO", help_heading = "Frames", conflicts_with_all = ["world", "body"])]
    pub axes: Option<Change>,
}

impl FrameArgs {
    /// The axes values are read in: the FROM conventions of the world and body frames (the
    /// references, ENU's x y z and FLU, where none is named), as maps from the references.
    pub fn read_axes(&self) -> [crate::rotation::AxisMap; 2] {
        let from = |c: Option<crate::frame::Change>| {
            c.map_or(crate::rotation::AxisMap::IDENTITY, |c| {
                c.from.reference_map()
            })
        };
        [
            from(self.axes.or(self.world)),
            from(self.axes.or(self.body)),
        ]
    }

    /// The changes these options ask for.
    pub fn settle(&self) -> Result<crate::frame::Frames, crate::diag::Error> {
        crate::frame::Frames::new(self.world, self.body, self.axes)
    }
}

/// The long help of `--angle-order`, with the engines' recipes.
const ANGLE_ORDER_HELP: &str = "The values of the forms euler and t-euler (and of euler: literals) \
by axis rather than in the order of --seq: the letters x, y and z once each, in the order the values \
come, with - before an angle that is counted the other way. Unity's inspector shows x, y, z of the \
sequence zxy: --from euler --seq zxy --angle-order xyz; Unreal's FRotator(pitch, yaw, roll) is --from \
euler --seq ZYX --angle-order=-y,z,-x (pitch and roll counted the other way). For sequences of three \
different axes. The forms ypr, rpy and the sequences' names (--to ZYX) keep their own order, so that \
one run can read by axis and write in order.";

/// The long help of `--world`, which says what the conventions are.
const FRAMES_HELP: &str = "Re-express the reference frame: the rotations and poses read are in the \
axes FROM, and are written in the axes TO (R′ = S_w R S_bᵀ, with --body's S_b). A convention is three \
letters, the directions of x, y and z: F/B, L/R, U/D for a body frame, N/S, E/W, U/D for a world \
frame; or a preset: ros and flu (FLU), frd (FRD), opencv and ros-optical (RDF), opengl (RUB), unity \
(RUF, left-handed), unreal (FRU, left-handed), enu, ned. A change of handedness is allowed where both \
frames change it (--axes unity:ros).";

/// How forms are written: `--gimbal-tolerance` of Euler output and `--quat-sign` of quaternions;
/// the commands that convert have them. Their defaults are a command's without them.
#[derive(Args, Debug)]
#[command(next_help_heading = "Validation")]
pub struct OutputArgs {
    /// Largest uncertainty (radians) of the first and third Euler angles near gimbal lock accepted
    /// without a warning: the input's own error (one ulp for exact input) over the sine of the middle
    /// angle's distance to the singularity
    #[arg(long, value_name = "RAD", default_value = "1e-6", value_parser = parse_tolerance)]
    pub gimbal_tolerance: f64,

    /// Sign of output quaternions
    #[arg(
        long,
        value_name = "POLICY",
        value_enum,
        default_value = "positive",
        help_heading = "Output"
    )]
    pub quat_sign: SignPolicy,

    /// Make each record's Euler angles continuous with the last record's: every angle unwrapped by
    /// whole turns, and of the two equivalent sets of angles the one nearer (the angles then leave
    /// their ranges, as a plot of a turning vehicle needs); a planar angle (angle, pose2) is
    /// unwrapped by whole turns
    #[arg(long, help_heading = "Output")]
    pub euler_continuity: bool,

    /// Write a rotation or pose in space in a planar form (angle, complex, matrix2, pose2,
    /// pose2-matrix) by its turn about z (the yaw, ZYX), dropping its roll, pitch and height with a
    /// warning; without it, a tilt or height past --tolerance is an error
    #[arg(long, help_heading = "Output")]
    pub project: bool,
}

/// The sign of output quaternions in a stream.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum SignPolicy {
    /// w ≥ 0 (where w = 0, the first non-zero of x, y, z positive)
    Positive,
    /// Each quaternion takes the sign nearer to the previous one: no jumps, as plots and interpolation need
    Continuous,
    /// The sign the input had, where the input is a quaternion (otherwise as positive)
    Keep,
}

/// `--precision`, `--strict`, `--quiet`: how results and diagnostics are given.
#[derive(Args, Debug)]
#[command(next_help_heading = "Output")]
pub struct ReportArgs {
    /// Round output to N decimals, for people (default: shortest exact round-trip)
    #[arg(long, value_name = "N", value_parser = parse_precision)]
    pub precision: Option<u8>,

    /// Turn every warning into an error (exit 1)
    #[arg(long)]
    pub strict: bool,

    /// Do not print warnings
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// What `--on-error` does with a bad record.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OnError {
    /// Stop with status 1, after writing every earlier record
    Fail,
    /// Drop the record (with a message), and go on
    Skip,
    /// Write the record with empty (CSV, text) or null (JSON) results, so no row is lost
    Pass,
}

/// Streams: formats, files, CSV columns, and what to do with bad records.
#[derive(Args, Clone, Debug)]
#[command(next_help_heading = "Streams")]
pub struct StreamArgs {
    /// Input format [default: what the input says: JSON where it starts with { or [, CSV where its
    /// first line is a header of names, TUM or EuRoC where it has their header; else from the --file
    /// extension, else text]; for two trajectory files (rot diff GT EST), one for both or one each
    /// (-i euroc,tum)
    #[arg(
        long = "input",
        short = 'i',
        value_name = "FORMAT",
        value_enum,
        value_delimiter = ','
    )]
    pub input: Vec<Format>,

    /// Output format [default: from the --out extension, else the input's]
    #[arg(long = "output", short = 'o', value_name = "FORMAT", value_enum)]
    pub output: Option<Format>,

    /// Input and output format at once, as for a trajectory: rot compose T_a - T_b --format tum
    #[arg(long, value_name = "FORMAT", value_enum)]
    pub format: Option<Format>,

    /// Read from this file rather than standard input (- is standard input)
    #[arg(long, value_name = "PATH")]
    pub file: Option<PathBuf>,

    /// Write to this file rather than standard output (- is standard output)
    #[arg(long, value_name = "PATH")]
    pub out: Option<PathBuf>,

    /// CSV columns of the values read, in the form's order [default: the form's own: qw,qx,qy,qz;
    /// r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz) or
    /// euler_SEQ_1,euler_SEQ_2,euler_SEQ_3; tx,ty,tz,...]
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    pub columns: Vec<String>,

    /// JSON key of the member read [default: the form's own: quat, quat_xyzw, matrix, axis_angle,
    /// rotvec, ypr, rpy, euler_SEQ, tq, ...]
    #[arg(long, value_name = "KEY")]
    pub key: Option<String>,

    /// CSV without a header: the values read are the first fields, and no header is written
    #[arg(long)]
    pub no_header: bool,

    /// CSV delimiter: one character, or tab [default: the header's (a comma, a tab or a semicolon),
    /// tab for .tsv files, else ,]
    #[arg(long, value_name = "CHAR", value_parser = parse_delimiter)]
    pub delimiter: Option<u8>,

    /// The unit of a TUM or EuRoC input's timestamps, where the file does not hold its format's
    /// (seconds for TUM, nanoseconds for EuRoC): a TUM file of nanoseconds, as some tools write;
    /// for two trajectory files, one for both or one each (--stamp-unit s,ns)
    #[arg(long, value_name = "UNIT", value_enum, value_delimiter = ',')]
    pub stamp_unit: Vec<StampUnit>,

    /// Keep the input's columns (members) of the values read, and add the output's after them
    #[arg(long)]
    pub keep_input: bool,

    /// What to do with a bad record
    #[arg(long, value_name = "POLICY", value_enum, default_value = "fail")]
    pub on_error: OnError,
}

/// How many threads convert a stream.
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Streams")]
pub struct ThreadArgs {
    /// Convert a stream on N threads, 1 to 256 [default: the machine's cores]; -j1 reads, converts
    /// and writes on one. The output, the messages and the exit status are those of one thread, byte
    /// for byte. A run whose records carry state from one to the next (--quat-sign continuous,
    /// --euler-continuity) is on one thread, and so is what follows a record longer than several
    /// pieces, or input that most cuts fall within (pretty-printed JSON)
    #[arg(long, short = 'j', value_name = "N", value_parser = clap::value_parser!(u16).range(1..=256))]
    pub threads: Option<u16>,

    /// About how many bytes of input each thread is given at a time (for tests) [default: 4 MiB
    /// shared out, 64 KiB to 1 MiB a piece]
    #[arg(long, value_name = "BYTES", hide = true, value_parser = clap::value_parser!(u32).range(1..))]
    pub piece_bytes: Option<u32>,
}

impl ThreadArgs {
    /// The threads asked for, by default the machine's.
    pub fn threads(&self) -> crate::parallel::Threads {
        let count = match self.threads {
            Some(n) => usize::from(n),
            None => std::thread::available_parallelism().map_or(1, |n| n.get()),
        };
        crate::parallel::Threads::new(count, self.piece_bytes.map(|b| b as usize))
    }
}

impl Default for RotationArgs {
    fn default() -> RotationArgs {
        defaults()
    }
}

impl Default for OutputArgs {
    fn default() -> OutputArgs {
        defaults()
    }
}

impl Default for StreamArgs {
    fn default() -> StreamArgs {
        defaults()
    }
}

/// A limit of a check: a number that is not negative.
pub(super) fn parse_limit(s: &str) -> Result<f64, String> {
    parse_tolerance(s)
}

pub(super) fn parse_number(s: &str) -> Result<f64, String> {
    parse_plain(s).map_err(|e| e.to_string())
}

/// A group's options at their defaults, as the command line defines them (so that they are written
/// once, there).
pub(super) fn defaults<T: Args + FromArgMatches>() -> T {
    let command = T::augment_args(clap::Command::new("rot"));
    T::from_arg_matches(&command.get_matches_from(["rot"])).expect("the defaults parse")
}

fn parse_delimiter(s: &str) -> Result<u8, String> {
    match s {
        "tab" | "\\t" | "\t" => Ok(b'\t'),
        _ if s.len() == 1 && s != "\"" && s != "\n" && s != "\r" => Ok(s.as_bytes()[0]),
        _ => Err(
            "a delimiter is one ASCII character other than a quote or a line break, or tab"
                .to_string(),
        ),
    }
}

fn parse_precision(s: &str) -> Result<u8, String> {
    s.parse()
        .ok()
        .filter(|n| *n <= 40)
        .ok_or_else(|| "a number of decimals is a whole number from 0 to 40".to_string())
}

pub(super) fn parse_tolerance(s: &str) -> Result<f64, String> {
    match parse_plain(s) {
        Ok(x) if x >= 0.0 => Ok(x),
        Ok(_) => Err("a tolerance cannot be negative".to_string()),
        Err(e) => Err(e.to_string()),
    }
}

/// A value parser that parses with `parse` and offers `names` to shell completions; it accepts more
/// than it offers (any case, `_` for `-`, hidden spellings).
#[derive(Clone)]
pub(super) struct Names<T> {
    names: fn() -> Vec<String>,
    parse: fn(&str) -> Result<T, FormNameError>,
}

impl<T: Clone + Send + Sync + 'static> clap::builder::TypedValueParser for Names<T> {
    type Value = T;

    fn parse_ref(
        &self,
        cmd: &clap::Command,
        arg: Option<&clap::Arg>,
        value: &std::ffi::OsStr,
    ) -> Result<T, clap::Error> {
        self.parse.parse_ref(cmd, arg, value)
    }

    fn possible_values(&self) -> Option<Box<dyn Iterator<Item = PossibleValue> + '_>> {
        Some(Box::new((self.names)().into_iter().map(PossibleValue::new)))
    }
}

/// The names of the 24 Euler sequences.
fn sequences() -> impl Iterator<Item = String> {
    EulerSequence::all().map(|s| s.to_string())
}

pub(super) fn form_names() -> Names<FormName> {
    Names {
        names: || {
            listed_names()
                .map(String::from)
                .chain(sequences())
                .collect()
        },
        parse: |s| s.parse(),
    }
}

fn output_names() -> Names<OutputName> {
    Names {
        names: || {
            let more = OUTPUT_ONLY.iter().map(|o| o.0).chain([ALL.0]);
            listed_names()
                .chain(more)
                .map(String::from)
                .chain(sequences())
                .collect()
        },
        parse: |s| s.parse(),
    }
}

fn sequence_names() -> Names<EulerSequence> {
    Names {
        names: || sequences().collect(),
        parse: |s| s.parse().map_err(FormNameError::from),
    }
}
