//! The command line, defined once: it parses the arguments and writes `--help`.

use crate::form::{FormName, OutputName, FORMS_HELP};
use crate::io::Format;
use crate::rotation::EulerSequence;
use crate::value::parse_plain;
use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;
use std::path::PathBuf;

const ABOUT: &str = "Convert and compose 3D rotations, exactly";

const LONG_ABOUT: &str = "\
Convert and compose 3D rotations, exactly.

A rotation is read actively: it turns a vector, v = R v′, and its matrix has the body axes as columns. \
Quaternions are w x y z (Hamilton, scalar first) unless --scalar-last; output quaternions have w ≥ 0. \
Euler sequences are spelt as in scipy: uppercase intrinsic (ZYX = yaw pitch roll, the default), \
lowercase extrinsic. Angles are radians unless --degrees or a suffix (90deg, 90°, 1.5rad).

Warnings (gimbal lock, a non-orthogonal matrix, a non-unit quaternion) and errors go to stderr. \
Exit status: 0 success (warnings allowed), 1 bad input, 2 bad usage.";

const CONVERT_EXAMPLES: &str = "\
Examples:
  rot convert --from euler --to quat 90deg 0 0
  rot convert --from quat --to euler --degrees 0.7071067811865476 0 0 0.7071067811865476
  rot convert --from quat --scalar-last --to ypr -d 0 0 0.3826834323650898 0.9238795325112867
  rot convert --from matrix --to axis-angle,rotvec 0,-1,0 1,0,0 0,0,1
  printf '1 0 0 0\\n0 1 0 0\\n' | rot convert --from quat --to matrix
  printf 'qw,qx,qy,qz\\n1,0,0,0\\n' | rot convert -i csv --from quat --to ypr,rotvec
  printf '{\"quat\": [1, 0, 0, 0]}\\n' | rot convert -i json --from quat --to axis-angle
  rot convert --from tq --to pose34 1 2 3 0.7071067811865476 0 0 0.7071067811865476
  printf '0 1 2 3 0 0 0 1\\n' | rot convert -i tum -o kitti";

/// `rot`: convert and compose 3D rotations.
#[derive(Parser, Debug)]
#[command(
    name = "rot",
    version,
    about = ABOUT,
    long_about = LONG_ABOUT,
    max_term_width = 100,
    args_override_self = true,
    arg_required_else_help = true
)]
pub struct Cli {
    /// Write a man page or a shell completion script to standard output, for packagers: man,
    /// man-SUBCOMMAND (man-convert, ...), complete-bash, complete-zsh, complete-fish,
    /// complete-powershell, complete-elvish
    #[arg(long, value_name = "WHAT", hide = true)]
    pub generate: Option<String>,

    /// What to do.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Convert rotations from one form to others
    ///
    /// The rotation is given as VALUES, or, with none, read from standard input or --file: text (one
    /// rotation per line, values split by white space and/or commas, blank lines and lines starting
    /// with # skipped), CSV with named columns, or JSON Lines. Each rotation gives one output record:
    /// the values of every --to form, in the order given; in CSV and JSON every other column passes
    /// through.
    #[command(after_help = format!("{FORMS_HELP}\n\n{CONVERT_EXAMPLES}"))]
    Convert(ConvertArgs),

    /// Compose rotations or poses: the product L1·L2·…·Ln, Ln acting first on a vector
    ///
    /// Each operand is a rotation literal, FORM:values (see below), or - for each rotation read from
    /// the input stream (in the form of --from): then the product is taken for every record, as to
    /// chain a calibration onto a trajectory.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{COMPOSE_EXAMPLES}"))]
    Compose(ComposeArgs),

    /// Invert rotations (Rᵀ, the conjugate quaternion) or poses ([Rᵀ −Rᵀt; 0 0 0 1])
    #[command(after_help = format!("{FORMS_HELP}\n\n{INVERT_EXAMPLES}"))]
    Invert(InvertArgs),

    /// Turn vectors by a rotation, R v, or move points by a pose, R p + t
    ///
    /// The vectors are given as VALUES (x y z), or read from the input stream: text lines of three
    /// values, CSV columns x,y,z (or --columns), or JSON "vector"; other fields pass through.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{APPLY_EXAMPLES}"))]
    Apply(ApplyArgs),

    /// Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict
    ///
    /// For a matrix: ‖RᵀR − I‖ and det; for a quaternion: its norm; for every form: the axis and
    /// angle, the Euler angles in --seq and their distance to gimbal lock, and whether it is a rotation
    /// within --tolerance. Exit status 0 when every record is, 1 when not. Text output is one line of
    /// key=values per record; -o json and -o csv for scripts.
    #[command(after_help = format!("{FORMS_HELP}\n\n{CHECK_EXAMPLES}"))]
    Check(CheckArgs),

    /// The angle between two rotations, the axis of A⁻¹B, and for poses the distance
    ///
    /// The angle is the geodesic distance 2·atan2(‖v‖, |w|) of A⁻¹B, in [0, π]. A and B are rotation
    /// literals; one of them may be - for each rotation of the input stream. --max makes it a check:
    /// exit status 1 when an angle exceeds it.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{DIFF_EXAMPLES}"))]
    Diff(DiffArgs),

    /// The skew matrix v^ of a vector (v^ u = v × u), row-major
    #[command(after_help = HAT_EXAMPLES)]
    Hat(HatArgs),
}

impl Command {
    /// The rotation options of the command.
    pub fn rotation(&self) -> &RotationArgs {
        match self {
            Command::Convert(a) => &a.rotation,
            Command::Compose(a) => &a.rotation,
            Command::Invert(a) => &a.rotation,
            Command::Apply(a) => &a.rotation,
            Command::Check(a) => &a.rotation,
            Command::Diff(a) => &a.rotation,
            Command::Hat(a) => &a.rotation,
        }
    }
}

const LITERALS_HELP: &str = "\
Rotation literals (angles in radians unless --degrees or a suffix):
  quat:w,x,y,z  matrix:r11,...,r33  axis-angle:x,y,z,θ  rotvec:x,y,z  euler:a1,a2,a3 (in --seq)
  ZYX:yaw,pitch,roll (any Euler sequence)  rx:θ  ry:θ  rz:θ  inv:LITERAL (the inverse)
Pose literals (a rotation literal is a pose with no translation):
  tq:tx,ty,tz,w,x,y,z  t-euler:tx,ty,tz,a1,a2,a3  pose:(16 values)  pose34:(12 values)  t:x,y,z
  -  each rotation or pose of the input stream";

const COMPOSE_EXAMPLES: &str = "\
Examples:
  rot compose rz:90deg rx:90deg --to matrix
  rot compose quat:0.7071067811865476,0,0,0.7071067811865476 inv:rz:45deg --to axis-angle -d
  printf 'qw,qx,qy,qz\\n1,0,0,0\\n' | rot compose rz:90deg - -i csv --from quat --to quat
  rot compose t:1,0,0 rz:90deg --to tq
  printf '0 1 2 3 0 0 0 1\\n' | rot compose tq:0,0,1,1,0,0,0 - rz:90deg --format tum";

const INVERT_EXAMPLES: &str = "\
Examples:
  rot invert --from ypr --to ypr -d 90 0 0
  rot invert --from matrix --to matrix 0,-1,0 1,0,0 0,0,1
  rot invert --from tq 1 2 3 1 0 0 0
  printf '1 0 0 1 0 1 0 2 0 0 1 3\\n' | rot invert -i kitti";

const APPLY_EXAMPLES: &str = "\
Examples:
  rot apply rz:90deg 1 0 0
  rot apply tq:1,2,3,1,0,0,0 1 1 1
  rot apply --vector tq:1,2,3,1,0,0,0 1 1 1
  printf 'x,y,z,id\\n1,0,0,a\\n0,1,0,b\\n' | rot apply ZYX:90deg,0,0 -i csv";

const CHECK_EXAMPLES: &str = "\
Examples:
  rot check --from matrix 0,-1,0 1,0,0 0,0,1
  rot check --from quat -d 0.7071 0 0 0.7071
  rot check --from matrix -o json 1 0.001 0 0 1 0 0 0 1";

const DIFF_EXAMPLES: &str = "\
Examples:
  rot diff rz:10deg rz:-30deg -d
  rot diff quat:1,0,0,0 rotvec:0,0,1e-9 --max 1e-6
  rot diff tq:0,0,0,1,0,0,0 tq:3,4,0,1,0,0,0 --max-distance 10";

const HAT_EXAMPLES: &str = "\
Examples:
  rot hat 1 2 3";

/// `rot compose`.
#[derive(Args, Debug)]
pub struct ComposeArgs {
    /// Rotation literals, left to right, or - for each rotation of the stream
    #[arg(value_name = "LITERAL", required = true)]
    pub operands: Vec<String>,

    /// The form of the rotations read for - [default: quat]
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,

    /// The forms of the output, comma-separated or repeated [default: quat, or the poses of a
    /// trajectory format]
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

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot invert`.
#[derive(Args, Debug)]
pub struct InvertArgs {
    /// The form of the input (implied by a trajectory format: -i tum, kitti, euroc)
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,

    /// The forms of the output, comma-separated or repeated [default: the input's]
    #[arg(long, short = 't', value_name = "FORM", value_delimiter = ',', value_parser = output_names(), hide_possible_values = true)]
    pub to: Vec<OutputName>,

    /// The input values, separate or comma-separated; none: read the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// Write a pose in a rotation form, dropping its translation
    #[arg(long)]
    pub rotation_only: bool,

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot apply`.
#[derive(Args, Debug)]
pub struct ApplyArgs {
    /// The rotation or pose, a literal such as rz:90deg or tq:1,2,3,1,0,0,0
    #[arg(value_name = "LITERAL")]
    pub rotation_literal: String,

    /// The vector x y z; none: read vectors from the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// The vectors are directions, which a pose turns but does not move: R v rather than R p + t
    #[arg(long)]
    pub vector: bool,

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The form of the input
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: FormName,

    /// The input values; none: read the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot diff`.
#[derive(Args, Debug)]
pub struct DiffArgs {
    /// The two rotations A and B, as literals; one may be - for each rotation of the stream
    #[arg(value_name = "LITERAL", num_args = 2, required = true)]
    pub operands: Vec<String>,

    /// Exit with status 1 when an angle exceeds this (radians unless --degrees or a suffix)
    #[arg(long, value_name = "ANGLE", conflicts_with = "max")]
    pub max_angle: Option<String>,

    /// The same as --max-angle
    #[arg(long, value_name = "ANGLE")]
    pub max: Option<String>,

    /// Exit with status 1 when the distance between two poses' translations exceeds this
    #[arg(long, value_name = "DISTANCE")]
    pub max_distance: Option<String>,

    /// The form of the rotations read for - [default: quat]
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot hat`.
#[derive(Args, Debug)]
pub struct HatArgs {
    /// The vector x y z; none: read vectors from the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// Output options.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go.
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot convert`.
#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The form of the input (forms below; implied by a trajectory format: -i tum, kitti, euroc)
    #[arg(long, short = 'f', value_name = "FORM", value_parser = form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,

    /// The forms of the output, comma-separated or repeated; their values share each output line
    /// (implied by a trajectory format: -o tum, kitti, euroc)
    #[arg(
        long,
        short = 't',
        value_name = "FORM",
        value_parser = output_names(),
        hide_possible_values = true,
        value_delimiter = ','
    )]
    pub to: Vec<OutputName>,

    /// The input values, separate or comma-separated; none: read standard input
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// Write a pose in a rotation form, dropping its translation
    #[arg(long)]
    pub rotation_only: bool,

    /// How rotations are read and written.
    #[command(flatten)]
    pub rotation: RotationArgs,

    /// Where records come from and go, and in what format.
    #[command(flatten)]
    pub stream: StreamArgs,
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

/// Streams: formats, files, CSV columns, and what to do with bad records.
#[derive(Args, Debug)]
#[command(next_help_heading = "Streams")]
pub struct StreamArgs {
    /// Input format [default: from the --file extension, else text]
    #[arg(long = "input", short = 'i', value_name = "FORMAT", value_enum)]
    pub input: Option<Format>,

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

    /// CSV columns of the rotation's values, in the form's order [default: qw,qx,qy,qz; r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX) or e1,e2,e3]
    #[arg(long, value_name = "NAMES", value_delimiter = ',')]
    pub columns: Vec<String>,

    /// CSV without a header: the rotation is the first fields, and no header is written
    #[arg(long)]
    pub no_header: bool,

    /// CSV delimiter: one character, or tab [default: tab for .tsv files, else ,]
    #[arg(long, value_name = "CHAR", value_parser = parse_delimiter)]
    pub delimiter: Option<u8>,

    /// Keep the input's rotation columns, and add the output's after them
    #[arg(long)]
    pub keep_input: bool,

    /// What to do with a bad record
    #[arg(long, value_name = "POLICY", value_enum, default_value = "fail")]
    pub on_error: OnError,

    /// Sign of output quaternions
    #[arg(long, value_name = "POLICY", value_enum, default_value = "positive")]
    pub quat_sign: SignPolicy,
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

/// How rotations are read and written, and how strictly; shared by every command.
#[derive(Args, Debug)]
pub struct RotationArgs {
    /// Euler sequence of the form `euler`: uppercase intrinsic, lowercase extrinsic
    #[arg(long, value_name = "SEQ", default_value = "ZYX", value_parser = sequence_names(), hide_possible_values = true,
          long_help = "Euler sequence of the form `euler`: three of X, Y, Z with no two neighbours \
equal; uppercase intrinsic (each turn about the axes already turned), lowercase extrinsic (about the \
fixed axes). ZYX (the default) is yaw, pitch, roll: R = Rz(yaw)·Ry(pitch)·Rx(roll). Sequence names are \
also forms of their own (--from ZYX --to xyz).")]
    pub seq: EulerSequence,

    /// Quaternions are x y z w (ROS, TUM, scipy) rather than w x y z
    #[arg(long)]
    pub scalar_last: bool,

    /// Angles in degrees, for input and output (a value's own suffix still wins)
    #[arg(long, short = 'd')]
    pub degrees: bool,

    /// Round output to N decimals, for people (default: shortest exact round-trip)
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u8).range(0..=40))]
    pub precision: Option<u8>,

    /// Largest ‖RᵀR − I‖ of a matrix, and |‖q‖ − 1| of a quaternion, accepted without a warning
    #[arg(long, value_name = "TOL", default_value = "1e-5", value_parser = parse_tolerance)]
    pub tolerance: f64,

    /// Distance to gimbal lock (radians) within which Euler output gets a warning
    #[arg(long, value_name = "RAD", default_value = "1e-6", value_parser = parse_tolerance)]
    pub gimbal_tolerance: f64,

    /// Turn every warning into an error (exit 1)
    #[arg(long)]
    pub strict: bool,

    /// Do not print warnings
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

/// Every Euler sequence, for completions.
const SEQUENCES: &[&str] = &[
    "XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX", "XYX", "XZX", "YXY", "YZY", "ZXZ", "ZYZ", "xyz",
    "xzy", "yxz", "yzx", "zxy", "zyx", "xyx", "xzx", "yxy", "yzy", "zxz", "zyz",
];

/// The names of forms (aliases included), for completions.
const FORMS: &[&str] = &[
    "matrix",
    "mat",
    "dcm",
    "quat",
    "quaternion",
    "q",
    "axis-angle",
    "axisangle",
    "aa",
    "rotvec",
    "rotation-vector",
    "rv",
    "euler",
    "ypr",
    "rpy",
    "pose",
    "transform",
    "pose34",
    "kitti",
    "tq",
    "t-euler",
];

/// A value parser that parses with `parse` and offers `names` (and the Euler sequences) to shell
/// completions; it accepts more than it offers (any case, `_` for `-`).
#[derive(Clone)]
struct Names<T> {
    names: &'static [&'static [&'static str]],
    parse: fn(&str) -> Result<T, crate::form::FormNameError>,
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

    fn possible_values(
        &self,
    ) -> Option<Box<dyn Iterator<Item = clap::builder::PossibleValue> + '_>> {
        Some(Box::new(
            self.names
                .iter()
                .flat_map(|n| n.iter())
                .map(clap::builder::PossibleValue::new),
        ))
    }
}

fn form_names() -> Names<FormName> {
    Names {
        names: &[FORMS, SEQUENCES],
        parse: |s| s.parse(),
    }
}

fn output_names() -> Names<OutputName> {
    Names {
        names: &[FORMS, SEQUENCES, &["quat-left", "quat-right", "all"]],
        parse: |s| s.parse(),
    }
}

fn sequence_names() -> Names<EulerSequence> {
    Names {
        names: &[SEQUENCES],
        parse: |s| s.parse().map_err(crate::form::FormNameError::from),
    }
}

fn parse_tolerance(s: &str) -> Result<f64, String> {
    match parse_plain(s) {
        Ok(x) if x >= 0.0 => Ok(x),
        Ok(_) => Err("a tolerance cannot be negative".to_string()),
        Err(e) => Err(e.to_string()),
    }
}

/// The arguments with negative values protected from being read as flags: a leading `-` followed by
/// a digit, a point or `inf`/`nan` (`-90deg`, `-1,0,0`, `-.5`) becomes the minus sign U+2212, which
/// values accept. No flag of `rot` looks like that; arguments after `--` are left alone.
pub fn protect_negative_values(args: impl IntoIterator<Item = OsString>) -> Vec<OsString> {
    let mut after_dashes = false;
    args.into_iter()
        .map(|arg| {
            if after_dashes {
                return arg;
            }
            match arg.to_str() {
                Some("--") => {
                    after_dashes = true;
                    arg
                }
                Some(s) if is_negative_value(s) => format!("−{}", &s[1..]).into(),
                _ => arg,
            }
        })
        .collect()
}

fn is_negative_value(s: &str) -> bool {
    let Some(rest) = s.strip_prefix('-') else {
        return false;
    };
    let lower = rest.to_ascii_lowercase();
    rest.starts_with(|c: char| c.is_ascii_digit())
        || (rest.starts_with('.') && rest[1..].starts_with(|c: char| c.is_ascii_digit()))
        || lower.starts_with("inf")
        || lower.starts_with("nan")
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::CommandFactory;

    #[test]
    fn definition_is_consistent() {
        Cli::command().debug_assert();
    }

    #[test]
    fn negative_values() {
        let args = [
            "rot", "-d", "-90deg", "-1,0", "-.5", "-", "--quiet", "--", "-1",
        ];
        let out = protect_negative_values(args.map(OsString::from));
        assert_eq!(
            out,
            ["rot", "-d", "−90deg", "−1,0", "−.5", "-", "--quiet", "--", "-1"].map(OsString::from)
        );
    }
}
