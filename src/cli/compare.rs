//! The options of the commands that compare two trajectories: how they are read, paired and
//! aligned, which error is measured, its limits and where the statistics go.

use super::args::{parse_limit, parse_number, parse_tolerance};
use super::ReportArgs;
use crate::io::stamp::StampUnit;
use crate::io::Format;
use clap::Args;

/// How two trajectories are read, paired and aligned: `rot ape`.
#[derive(Args, Clone, Debug)]
#[command(next_help_heading = "Trajectories")]
pub struct CompareArgs {
    /// The formats of GT and EST: one for both, or one each (-i euroc,tum) [default: what each file
    /// says: its header, its first bytes, its extension]
    #[arg(
        long = "input",
        short = 'i',
        value_name = "FORMAT",
        value_enum,
        value_delimiter = ','
    )]
    pub input: Vec<Format>,

    /// The unit of TUM or EuRoC timestamps, where a file does not hold its format's: one for both,
    /// or one each (--stamp-unit s,ns)
    #[arg(long, value_name = "UNIT", value_enum, value_delimiter = ',')]
    pub stamp_unit: Vec<StampUnit>,

    #[command(flatten)]
    pub pair: PairArgs,

    /// Align EST to GT before comparing: se3 (rotation and translation, Umeyama), sim3 (and scale),
    /// posyaw (a turn about z and a translation, for visual-inertial odometry), origin (the first
    /// poses made one), none
    #[arg(long, value_name = "HOW", value_enum, default_value = "none")]
    pub align: Align,

    /// The same as --align se3 (evo's -a); with -s, --align sim3
    #[arg(short = 'a', conflicts_with = "align")]
    pub se3: bool,

    /// With -a: correct the scale too, --align sim3 (evo's -s)
    #[arg(short = 's', requires = "se3")]
    pub correct_scale: bool,

    /// Align with only the first N pairs (posyaw with 1: by the yaw of the first poses)
    #[arg(long, value_name = "N")]
    pub align_first: Option<usize>,
}

/// How two trajectories are paired pose by pose: `rot ape`, and `rot diff`, `rot compose` of two
/// files.
#[derive(Args, Clone, Debug, Default)]
#[command(next_help_heading = "Trajectories")]
pub struct PairArgs {
    /// Pair each pose with the one of the other trajectory nearest in time, within this many
    /// seconds (as evo) [default: 0.01]
    #[arg(long, value_name = "SECONDS", value_parser = parse_tolerance)]
    pub max_dt: Option<f64>,

    /// Seconds added to EST's timestamps before they are paired [default: 0]
    #[arg(long, value_name = "SECONDS", value_parser = parse_number)]
    pub offset: Option<f64>,

    /// Pair the poses by their place in the files rather than by time (as files without timestamps
    /// are: KITTI)
    #[arg(long)]
    pub by_index: bool,

    /// Pair each pose of the shorter trajectory with the longer's interpolated at its time (slerp
    /// and linear, between the two poses around it) rather than with its nearest pose (evo's
    /// interpolation sync)
    #[arg(long, conflicts_with = "by_index")]
    pub interpolate: bool,
}

impl PairArgs {
    /// How the trajectories are paired.
    pub fn pairing(&self) -> crate::traj::paired::Pairing {
        crate::traj::paired::Pairing {
            max_dt: self.max_dt.unwrap_or(0.01),
            offset: self.offset.unwrap_or(0.0),
            by_index: self.by_index,
            interpolate: self.interpolate,
        }
    }

    /// The first option given, where any is: for commands of one stream, which pair nothing.
    pub fn given(&self) -> Option<&'static str> {
        [
            (self.max_dt.is_some(), "--max-dt"),
            (self.offset.is_some(), "--offset"),
            (self.by_index, "--by-index"),
            (self.interpolate, "--interpolate"),
        ]
        .into_iter()
        .find_map(|(given, flag)| given.then_some(flag))
    }
}

impl Default for CompareArgs {
    fn default() -> CompareArgs {
        super::args::defaults()
    }
}

impl EvalArgs {
    /// GT and EST.
    pub fn files(&self) -> [std::path::PathBuf; 2] {
        [self.gt.clone(), self.est.clone()]
    }
}

impl AlignArgs {
    /// GT and EST.
    pub fn files(&self) -> [std::path::PathBuf; 2] {
        [self.gt.clone(), self.est.clone()]
    }
}

/// How an estimate is aligned to the reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Align {
    /// Not at all
    None,
    /// By the rotation and translation that best map EST's positions onto GT's (Umeyama)
    Se3,
    /// And by a scale (Umeyama)
    Sim3,
    /// By the motion that takes EST's first pose to GT's
    Origin,
    /// By a turn about z and a translation (Umeyama's about one axis, as rpg_trajectory_evaluation's
    /// posyaw; with --align-first 1, by the first poses' yaw)
    Posyaw,
}

impl CompareArgs {
    /// The alignment asked for, -a and -s included.
    pub fn alignment(&self) -> Align {
        match (self.se3, self.correct_scale) {
            (true, true) => Align::Sim3,
            (true, false) => Align::Se3,
            _ => self.align,
        }
    }
}

/// What `rot ape` and `rot rpe` share: the two trajectories, the error and its limits, the output.
#[derive(Args, Debug)]
pub struct EvalArgs {
    /// The reference (ground truth): a file, or - (standard input, for one of GT and EST)
    #[arg(value_name = "GT")]
    pub gt: std::path::PathBuf,

    /// The estimate: a file, or -
    #[arg(value_name = "EST")]
    pub est: std::path::PathBuf,

    /// The error of each pair: trans (metres), angle (radians, or degrees with -d), full or rot
    /// (evo's matrix norms)
    #[arg(
        long,
        short = 'r',
        value_name = "RELATION",
        value_enum,
        default_value = "trans"
    )]
    pub relation: Relation,

    /// Angles in degrees: of --relation angle, and of --max and the other limits
    #[arg(long, short = 'd')]
    pub degrees: bool,
    #[command(flatten)]
    pub compare: CompareArgs,

    /// Exit with status 1 when the rmse exceeds this
    #[arg(long, value_name = "X", help_heading = "Checks", value_parser = parse_limit)]
    pub max_rmse: Option<f64>,

    /// Exit with status 1 when the mean exceeds this
    #[arg(long, value_name = "X", help_heading = "Checks", value_parser = parse_limit)]
    pub max_mean: Option<f64>,

    /// Exit with status 1 when the largest error exceeds this
    #[arg(long, value_name = "X", help_heading = "Checks", value_parser = parse_limit)]
    pub max: Option<f64>,

    #[command(flatten)]
    pub write: WriteArgs,

    /// Write each pair's error to this file too, with GT's timestamp as written (CSV, or JSON for a
    /// .json file), for plotting elsewhere
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub per_pose: Option<std::path::PathBuf>,

    /// Draw the trajectories from above (EST coloured by its error) and the error over time, with
    /// its rmse, mean and median, into this SVG file
    #[arg(long, value_name = "FILE.svg", help_heading = "Output")]
    pub plot: Option<std::path::PathBuf>,
}

/// Where the commands that compare trajectories write: `-o`, `--out`, and how they report.
#[derive(Args, Debug)]
pub struct WriteArgs {
    /// Output format [default: text (key=value) for statistics and transforms; poses in their
    /// trajectory's own format]
    #[arg(
        long = "output",
        short = 'o',
        value_name = "FORMAT",
        value_enum,
        help_heading = "Output"
    )]
    pub output: Option<Format>,

    /// Write to this file rather than standard output
    #[arg(long, value_name = "PATH", help_heading = "Output")]
    pub out: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub report: ReportArgs,
}

/// The error of a pair of poses, as evo's pose relations.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Relation {
    /// The distance between the positions (evo's translation_part)
    Trans,
    /// The angle of the rotation between them (evo's rotation_angle_rad, _deg with -d)
    Angle,
    /// ‖E − I‖_F of the relative pose E (evo's full_transformation)
    Full,
    /// ‖R_E − I‖_F of its rotation (evo's rotation_part)
    Rot,
}

/// A rate: a number above 0.
fn parse_rate(s: &str) -> Result<f64, String> {
    match parse_number(s)? {
        x if x > 0.0 && x.is_finite() => Ok(x),
        _ => Err("a rate is a number of poses a second, above 0".to_string()),
    }
}

/// A step of RPE: a number that is not negative.
fn parse_step(s: &str) -> Result<f64, String> {
    match parse_number(s)? {
        x if x >= 0.0 => Ok(x),
        _ => Err("a step cannot be negative".to_string()),
    }
}

/// `rot ape`.
#[derive(Args, Debug)]
pub struct ApeArgs {
    #[command(flatten)]
    pub eval: EvalArgs,
}

/// `rot align`.
#[derive(Args, Debug)]
pub struct AlignArgs {
    /// The reference (ground truth): a file, or - (standard input, for one of GT and EST)
    #[arg(value_name = "GT")]
    pub gt: std::path::PathBuf,

    /// The estimate: a file, or -
    #[arg(value_name = "EST")]
    pub est: std::path::PathBuf,
    #[command(flatten)]
    pub compare: CompareArgs,

    /// The form the transform is written in (a pose form: tq, pose, pose34, t-euler, ...; with
    /// sim3, its scale first) [default: tq]
    #[arg(long, short = 't', value_name = "FORM", value_parser = super::args::form_names(), hide_possible_values = true)]
    pub to: Option<crate::form::FormName>,

    /// Write EST aligned, S·EST, in its own format and form, rather than S
    #[arg(long)]
    pub apply: bool,

    /// Angles in degrees: of the transform's Euler angles (--to t-euler), and with --apply of EST's
    #[arg(long, short = 'd')]
    pub degrees: bool,

    #[command(flatten)]
    pub write: WriteArgs,
}

/// `rot resample`.
#[derive(Args, Debug)]
pub struct ResampleArgs {
    /// The trajectory, a file or - (standard input)
    #[arg(value_name = "FILE")]
    pub file: std::path::PathBuf,

    /// The times to resample at: those of another trajectory, or of a file of timestamps (the first
    /// number of each line; lines starting with # skipped)
    #[arg(
        long,
        value_name = "FILE",
        required_unless_present = "rate",
        conflicts_with = "rate"
    )]
    pub at: Option<std::path::PathBuf>,

    /// Evenly spaced times, this many a second, from the first pose's time to the last's
    #[arg(long, value_name = "HZ", value_parser = parse_rate)]
    pub rate: Option<f64>,

    /// The format of FILE [default: what it says]
    #[arg(long = "input", short = 'i', value_name = "FORMAT", value_enum)]
    pub input: Option<Format>,

    /// The unit of TUM or EuRoC timestamps, where the file does not hold its format's
    #[arg(long, value_name = "UNIT", value_enum)]
    pub stamp_unit: Option<StampUnit>,

    #[command(flatten)]
    pub write: WriteArgs,
}

/// `rot rpe`.
#[derive(Args, Debug)]
pub struct RpeArgs {
    #[command(flatten)]
    pub eval: EvalArgs,

    /// The step between the poses of a relative motion, in --delta-unit
    #[arg(long, value_name = "DELTA", default_value = "1", value_parser = parse_step, help_heading = "Relative poses")]
    pub delta: f64,

    /// The unit of --delta: frames (poses), m (path length), rad or deg (accumulated rotation)
    #[arg(
        long,
        value_name = "UNIT",
        value_enum,
        default_value = "frames",
        help_heading = "Relative poses"
    )]
    pub delta_unit: DeltaUnit,

    /// Every pair of poses --delta apart, not only consecutive steps
    #[arg(long, help_heading = "Relative poses")]
    pub all_pairs: bool,
}

/// The unit of RPE's step, as evo's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum DeltaUnit {
    /// A number of poses
    Frames,
    /// Metres of path
    M,
    /// Radians of rotation along the path
    Rad,
    /// Degrees of rotation along the path
    Deg,
}
