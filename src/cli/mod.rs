//! The command line, defined once: it parses the arguments and writes `--help`, the man pages and the
//! completions. Each command flattens the groups of options it uses (`args.rs`).

mod args;
mod compare;

pub use args::{
    FrameArgs, FromArg, OnError, OutputArgs, ReportArgs, RotationArgs, SignPolicy, StreamArgs,
    ThreadArgs, ToArgs,
};
pub use compare::{
    Align, AlignArgs, ApeArgs, CompareArgs, DeltaUnit, EvalArgs, PairArgs, Relation, ResampleArgs,
    RpeArgs, WriteArgs,
};

use crate::form::layout::forms_help;
use crate::form::FormName;
use clap::{Args, Parser, Subcommand};
use std::ffi::OsString;

const ABOUT: &str = "Convert and compose 3D rotations, exactly (and rotations in the plane)";

const LONG_ABOUT: &str = "\
Convert and compose 3D rotations, exactly (and rotations in the plane).

A rotation is read actively: it turns a vector, v = R v′, and its matrix has the body axes as columns. \
Quaternions are w x y z (Hamilton, scalar first) unless --scalar-last; output quaternions have w ≥ 0. \
Euler sequences are spelt as in scipy: uppercase intrinsic (ZYX = yaw pitch roll, the default), \
lowercase extrinsic. Angles are radians unless --degrees or a suffix (90deg, 90°, 1.5rad). The \
plane has its own forms (angle, complex, matrix2, pose2, pose2-matrix): turns about z, which lift to \
every form in space, and back where a rotation in space is about z (or with --project).

Streams say what they are where they can: JSON starts with { or [, a CSV header names its columns, \
a TUM or EuRoC file has its header; the form read is then found from the column names, the JSON keys or \
the trajectory format, and --from and -i are needed only where the input does not say.

Frames: --world, --body and --axes re-express rotations and poses between axis conventions (FLU, \
NED, or a preset: ros, opencv, opengl, unity, unreal, enu, ned, ...); --passive reads matrices as frame \
transformations C = Rᵀ; --angle-order gives Euler values by axis, as engines show them; rot identify \
finds which convention numbers are in.

Warnings (gimbal lock, a non-orthogonal matrix, a non-unit quaternion) and errors go to stderr. \
Exit status: 0 success (warnings allowed), 1 bad input, 2 bad usage.";

const CONVERT_EXAMPLES: &str = "\
Examples:
  rot convert --from euler --to quat 90deg 0 0
  rot convert --from quat --to euler --degrees 0.7071067811865476 0 0 0.7071067811865476
  rot convert --from xyzw --to ypr -d 0 0 0.3826834323650898 0.9238795325112867
  rot convert --from matrix --to axis-angle,rotvec 0,-1,0 1,0,0 0,0,1
  printf '1 0 0 0\\n0 1 0 0\\n' | rot convert --from quat --to matrix
  printf 'qw,qx,qy,qz\\n1,0,0,0\\n' | rot convert --to ypr,rotvec
  printf '{\"quat\": [1, 0, 0, 0]}\\n' | rot convert --to axis-angle
  rot convert --from tq --to pose34 1 2 3 0.7071067811865476 0 0 0.7071067811865476
  printf '0 1 2 3 0 0 0 1\\n' | rot convert -i tum -o kitti";

const LITERALS_HELP: &str = "\
Rotation literals (angles in radians unless --degrees or a suffix):
  quat:w,x,y,z  wxyz:w,x,y,z  xyzw:x,y,z,w  matrix:r11,...,r33  axis-angle:x,y,z,θ  rotvec:x,y,z
  euler:a1,a2,a3 (in --seq)  ZYX:yaw,pitch,roll (any Euler sequence)  rx:θ  ry:θ  rz:θ
  from-to:ux,uy,uz,vx,vy,vz (the smallest rotation taking the direction u to v)
  look-at:fx,fy,fz,ux,uy,uz (the frame looking along f with u up, in --body's axes, FLU)
  inv:LITERAL (the inverse)
Pose literals (a rotation literal is a pose with no translation):
  tq:tx,ty,tz,w,x,y,z  t-euler:tx,ty,tz,a1,a2,a3  pose:(16 values)  pose34:(12 values)  t:x,y,z
In the plane (turns about z; written in the plane where every operand is):
  angle:θ  complex:c,s  matrix2:m11,m12,m21,m22  pose2:x,y,θ  pose2-matrix:(9 values)
  -  each rotation or pose of the input stream";

const COMPOSE_EXAMPLES: &str = "\
Examples:
  rot compose rz:90deg rx:90deg --to matrix
  rot compose quat:0.7071067811865476,0,0,0.7071067811865476 inv:rz:45deg --to axis-angle -d
  printf 'qw,qx,qy,qz\\n1,0,0,0\\n' | rot compose rz:90deg - --to quat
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
  printf 'x,y,z,id\\n1,0,0,a\\n0,1,0,b\\n' | rot apply ZYX:90deg,0,0";

const CHECK_EXAMPLES: &str = "\
Examples:
  rot check --from matrix 0,-1,0 1,0,0 0,0,1
  rot check --from quat -d 0.7071 0 0 0.7071
  rot check --from matrix -o json 1 0.001 0 0 1 0 0 0 1
  printf '0 0 0 0 0 0 0 1\\n' | rot check -i tum";

const DIFF_EXAMPLES: &str = "\
Examples:
  rot diff rz:10deg rz:-30deg -d
  rot diff quat:1,0,0,0 rotvec:0,0,1e-9 --max 1e-6
  rot diff tq:0,0,0,1,0,0,0 tq:3,4,0,1,0,0,0 --max-distance 10";

const HAT_EXAMPLES: &str = "\
Examples:
  rot hat 1 2 3";

const SLERP_EXAMPLES: &str = "\
Examples:
  rot slerp rz:0 rz:90deg 0.5 --to ypr -d
  rot slerp quat:1,0,0,0 rx:180deg --steps 5 --to axis-angle -d
  rot slerp tq:0,0,0,1,0,0,0 tq:2,0,0,0,0,0,1 0.25 0.75 --to tq
  rot slerp rz:10deg rz:350deg --steps 3 -o csv --to ypr -d";

const MEAN_EXAMPLES: &str = "\
Examples:
  rot mean rz:10deg rz:20deg rz:60deg --to ypr -d
  printf 'qw,qx,qy,qz\\n1,0,0,0\\n-0.8,0,0,-0.6\\n' | rot mean --to ypr -d
  printf 'qw,qx,qy,qz,w\\n1,0,0,0,3\\n0.8,0,0,0.6,1\\n' | rot mean --weights w --to ypr -d
  rot mean --spread -d -o json rx:1deg rx:-1deg ry:2deg";

const RANDOM_EXAMPLES: &str = "\
Examples:
  rot random --seed 1
  rot random -n 1000 --seed 42 --to matrix -o csv > rotations.csv
  rot random -n 3 --seed 7 --max-angle 1deg --to rotvec -d";

const ALIGN_VECTORS_EXAMPLES: &str = "\
Examples:
  rot align-vectors 0 1 0 1 0 0 --to axis-angle -d
  printf 'ax,ay,az,bx,by,bz\\n0,1,0,1,0,0\\n0,0,1,0,0,1\\n' | rot align-vectors --to ypr -d
  printf 'ax,ay,az,bx,by,bz,w\\n0,1,0,1,0,0,2\\n-1,0,0,0,1,0,1\\n' | rot align-vectors --weights w
  rot align-vectors --points --file points.csv --to pose34";

const APE_EXAMPLES: &str = "\
Examples:
  rot ape groundtruth.txt estimate.txt -a
  rot ape gt.csv est.tum -i euroc,tum --align sim3 -o json
  rot ape gt.txt est.txt --relation angle -d --max-rmse 2
  rot ape KITTI_00_gt.txt KITTI_00_ORB.txt -i kitti --align sim3";

const ALIGN_EXAMPLES: &str = "\
Examples:
  rot align groundtruth.txt estimate.txt
  rot align gt.txt est.txt --align sim3 --to pose34
  rot align gt.txt est.txt -as --apply --out est_aligned.txt";

const RESAMPLE_EXAMPLES: &str = "\
Examples:
  rot resample groundtruth.txt --at estimate.txt
  rot resample imu.csv --rate 100 -o tum
  rot resample V102_groundtruth.csv --at times.txt";

const RPE_EXAMPLES: &str = "\
Examples:
  rot rpe groundtruth.txt estimate.txt
  rot rpe gt.txt est.txt --delta 1 --delta-unit m --relation angle -d
  rot rpe gt.txt est.txt --delta 10 --all-pairs -o json";

const IDENTIFY_EXAMPLES: &str = "\
Examples:
  rot identify 30 20 10 --as quat:0.9515,0.2393,0.1893,0.0381
  rot identify 0 0 0.3826834 0.9238795 --as rz:45deg
  rot identify 1 0 0 0 0 -1 0 1 0 --as rx:-90deg
  printf 'a,b,c,qw,qx,qy,qz\\n30,20,10,0.9515,0.2393,0.1893,0.0381\\n' | rot identify";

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

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Convert rotations from one form to others
    ///
    /// The rotation is given as VALUES, or, with none, read from standard input or --file: text (one
    /// rotation per line, values split by white space and/or commas, blank lines and lines starting
    /// with # skipped), CSV with named columns, JSON objects, or a trajectory file. Each rotation gives
    /// one output record: the values of every --to form, in the order given; in CSV and JSON every
    /// other column passes through.
    #[command(after_help = format!("{}\n\n{CONVERT_EXAMPLES}", forms_help()))]
    Convert(ConvertArgs),

    /// Compose rotations or poses: the product L1·L2·…·Ln, Ln acting first on a vector
    ///
    /// Each operand is a rotation literal, FORM:values (see below), or - for each rotation read from
    /// the input stream: then the product is taken for every record, as to chain a calibration onto a
    /// trajectory. Two trajectory files A B are composed pose by pose, Aᵢ·Bⱼ, paired by time as by
    /// rot ape (by index without timestamps), in A's format with A's timestamps.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{COMPOSE_EXAMPLES}"))]
    Compose(ComposeArgs),

    /// Invert rotations (Rᵀ, the conjugate quaternion) or poses ([Rᵀ −Rᵀt; 0 0 0 1])
    #[command(after_help = format!("{}\n\n{INVERT_EXAMPLES}", forms_help()))]
    Invert(InvertArgs),

    /// Turn vectors by a rotation, R v, or move points by a pose, R p + t
    ///
    /// The vectors are given as VALUES (x y z), or read from the input stream: text lines of three
    /// values, CSV columns x,y,z (or --columns), or JSON "vector" (or --key); other fields pass through.
    /// A planar literal (angle:, complex:, matrix2:, pose2:, pose2-matrix:) moves points of the
    /// plane, x y.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{APPLY_EXAMPLES}"))]
    Apply(ApplyArgs),

    /// Report what the input is: orthogonality and det, norm, axis, angle, Euler angles, and a verdict
    ///
    /// For a matrix (or a pose's rotation block): ‖RᵀR − I‖ and det; for a quaternion: its norm; for
    /// every rotation: the axis and angle, the Euler angles in --seq and their distance to gimbal
    /// lock; and whether it is a rotation within --tolerance. Values that are no rotation at all (a
    /// reflection, a singular matrix, a zero quaternion) are reported too, with what is wrong. Exit
    /// status 0 when every record is a rotation, 1 when not. Text output is one line of key=values
    /// per record; -o json and -o csv for scripts.
    #[command(after_help = format!("{}\n\n{CHECK_EXAMPLES}", forms_help()))]
    Check(CheckArgs),

    /// The angle between two rotations, the axis of A⁻¹B, and for poses the distance
    ///
    /// The angle is the geodesic distance 2·atan2(‖v‖, |w|) of A⁻¹B, in [0, π]. A and B are rotation
    /// literals; one of them may be - for each rotation of the stream. --max makes it a check:
    /// exit status 1 when an angle exceeds it. Where A and B are both in the plane (planar forms),
    /// the turn of A⁻¹B is the signed angle theta in (−π, π] instead of the angle and axis.
    #[command(after_help = format!("{LITERALS_HELP}\n\n{DIFF_EXAMPLES}"))]
    Diff(DiffArgs),

    /// The skew matrix v^ of a vector (v^ u = v × u), row-major
    #[command(after_help = HAT_EXAMPLES)]
    Hat(HatArgs),

    /// The rotations (or poses) a fraction T of the way from A to B: slerp along the shorter arc
    ///
    /// A and B are rotation literals; each T, from 0 to 1, gives one record: A·exp(T·log(A⁻¹B)),
    /// exactly A at 0 and B at 1 (as scipy's Slerp). For poses the translation goes linearly. --steps
    /// N gives N evenly spaced, A and B included. CSV and JSON records hold T too (t).
    #[command(after_help = format!("{LITERALS_HELP}\n\n{SLERP_EXAMPLES}"))]
    Slerp(SlerpArgs),

    /// The average of rotations (or poses): the chordal L2 mean, one record out
    ///
    /// The rotation R̄ minimising Σ wᵢ ‖R̄ − Rᵢ‖² (Frobenius), whose quaternion is the principal
    /// eigenvector of Σ wᵢ qᵢ qᵢᵀ (Markley et al. 2007; scipy's Rotation.mean). q and −q count alike:
    /// the signs of the quaternions do not matter. For poses, the translations' weighted mean goes with
    /// it. The rotations are LITERALs, or, with none, the records of standard input or --file; one
    /// rotation is its own mean. The output is in the form read unless --to says otherwise. Of turns
    /// in the plane this is the circular mean, atan2(Σ wᵢ sin θᵢ, Σ wᵢ cos θᵢ).
    #[command(after_help = format!("{LITERALS_HELP}\n\n{MEAN_EXAMPLES}"))]
    Mean(MeanArgs),

    /// Rotations drawn uniformly at random (uniform on SO(3)), the same for the same --seed
    ///
    /// Uniform in the Haar measure (Shoemake 1992): a unit quaternion uniform on the sphere S³, drawn
    /// by Marsaglia's method from a ChaCha8 generator seeded by --seed, with nothing but + − × ÷ √ —
    /// the same rotations on every platform. Without --seed, a seed from the clock. --max-angle A
    /// draws uniformly among the rotations within A of the identity (perturbations for tests).
    /// Written in a planar form (--to angle, complex, ...), the rotations are turns about z, uniform
    /// in angle.
    #[command(after_help = RANDOM_EXAMPLES)]
    Random(RandomArgs),

    /// The rotation that best turns vectors b onto vectors a (Kabsch, Wahba), or the pose of points
    ///
    /// R minimising Σ wᵢ ‖aᵢ − R bᵢ‖² (scipy's align_vectors(a, b)), as Horn's quaternion, from pairs:
    /// CSV columns ax,ay,az,bx,by,bz, JSON members "a" and "b", six values a line of text, or one
    /// pair as VALUES. One pair: the smallest rotation taking b to a. --points solves for the
    /// translation too (a ≈ R b + t, a pose), --scale also for a scale (a ≈ c R b + t, Umeyama). The
    /// rms residual √(Σ w ‖a − (c R b + t)‖² / Σ w) is a column (rms) of CSV and a member of JSON,
    /// and goes to stderr with text.
    #[command(name = "align-vectors", after_help = ALIGN_VECTORS_EXAMPLES)]
    AlignVectors(AlignVectorsArgs),

    /// Which convention are these numbers in? The readings that give the rotation they are known to be
    ///
    /// Every reading rot knows for that many values is tried: the forms of that count; the 24 Euler
    /// sequences in radians and degrees, in the sequence's order and by axis (--angle-order xyz);
    /// quaternions w-first and w-last; matrices active and passive (transposed, or column-major);
    /// and each also as the inverse. The readings that reproduce the known rotation (--as, or the
    /// known columns of each record of a CSV or JSON stream) within what the digits given allow are
    /// printed best first, with their residual angle in radians, as the command that reads the
    /// values so; readings that are one and the same follow after =. Several pairs keep only the
    /// readings that fit every pair. Exit status 1 when nothing fits.
    #[command(after_help = IDENTIFY_EXAMPLES)]
    Identify(IdentifyArgs),

    /// The absolute pose error of an estimated trajectory against a reference, as evo_ape
    ///
    /// GT and EST are trajectory files (TUM, KITTI, EuRoC, or CSV or JSON of poses; - for standard
    /// input), paired by nearest timestamp within --max-dt (by index without timestamps, or with
    /// --by-index), EST aligned to GT as --align says. The error of each pair is --relation: the
    /// distance between the positions (trans), the angle of GT⁻¹·EST (angle), ‖E − I‖ of E =
    /// EST⁻¹·GT (full) or of its rotation (rot). Written: the statistics pairs, rmse, mean, median,
    /// std, min, max, sse, as key=value text, -o json or -o csv; --max-rmse, --max-mean and --max
    /// make it a check (exit 1).
    #[command(after_help = APE_EXAMPLES)]
    Ape(ApeArgs),

    /// The relative pose error of an estimated trajectory against a reference, as evo_rpe
    ///
    /// GT and EST are read, paired and aligned as by rot ape. For each step of --delta (1 pose by
    /// default; or metres of path, or the angle turned, along EST) the relative motions Q = GTᵢ⁻¹·GTⱼ
    /// and P = ESTᵢ⁻¹·ESTⱼ are compared: the error is --relation of E = Q⁻¹·P. Written: the
    /// statistics, as by rot ape, with the same limits.
    #[command(after_help = RPE_EXAMPLES)]
    Rpe(RpeArgs),

    /// The transform that aligns an estimated trajectory to a reference (Umeyama), or EST aligned
    ///
    /// GT and EST are read and paired as by rot ape; S, with S·EST ≈ GT, is found as --align says
    /// (se3 unless given) and written as one record in the --to form (tq unless given): with sim3, its
    /// scale first (a scale member in JSON, a scale column in CSV). With --apply, EST is written
    /// aligned instead, every pose of it, in its own format and form.
    #[command(after_help = ALIGN_EXAMPLES)]
    Align(AlignArgs),

    /// A trajectory's poses at other times: slerp of the rotation, linear translation
    ///
    /// Each pose at a new time (--at: another trajectory's times, or a file of timestamps; --rate:
    /// evenly spaced) is found between the two poses around it: the rotation by slerp along the
    /// shorter arc, the translation linearly, by the fraction of the time between them (as evo
    /// interpolates). A time outside the trajectory's is never extrapolated: it is left out, and
    /// rot warns. Written in FILE's format and form, with the new times.
    #[command(after_help = RESAMPLE_EXAMPLES)]
    Resample(ResampleArgs),
}

impl Command {
    /// How the command reports.
    pub fn report(&self) -> &ReportArgs {
        match self {
            Command::Convert(a) => &a.report,
            Command::Compose(a) => &a.report,
            Command::Invert(a) => &a.report,
            Command::Apply(a) => &a.report,
            Command::Check(a) => &a.report,
            Command::Diff(a) => &a.report,
            Command::Hat(a) => &a.report,
            Command::Slerp(a) => &a.report,
            Command::Mean(a) => &a.report,
            Command::Random(a) => &a.report,
            Command::AlignVectors(a) => &a.report,
            Command::Identify(a) => &a.report,
            Command::Ape(a) => &a.eval.write.report,
            Command::Rpe(a) => &a.eval.write.report,
            Command::Align(a) => &a.write.report,
            Command::Resample(a) => &a.write.report,
        }
    }
}

/// `rot convert`.
#[derive(Args, Debug)]
pub struct ConvertArgs {
    /// The input values, separate or comma-separated; none: read standard input
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
    #[command(flatten)]
    pub threads: ThreadArgs,
}

/// `rot compose`.
#[derive(Args, Debug)]
pub struct ComposeArgs {
    /// Rotation literals, left to right, or - for each rotation of the stream; or two trajectory
    /// files A B, composed pose by pose
    #[arg(value_name = "LITERAL", required = true)]
    pub operands: Vec<String>,
    #[command(flatten)]
    pub pair: PairArgs,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
    #[command(flatten)]
    pub threads: ThreadArgs,
}

/// `rot invert`.
#[derive(Args, Debug)]
pub struct InvertArgs {
    /// The input values, separate or comma-separated; none: read the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
    #[command(flatten)]
    pub threads: ThreadArgs,
}

/// `rot apply`.
#[derive(Args, Debug)]
pub struct ApplyArgs {
    /// The rotation or pose, a literal such as rz:90deg or tq:1,2,3,1,0,0,0
    #[arg(value_name = "LITERAL")]
    pub literal: String,

    /// The vector x y z; none: read vectors from the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// The vectors are directions, which a pose turns but does not move: R v rather than R p + t
    #[arg(long)]
    pub vector: bool,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot check`.
#[derive(Args, Debug)]
pub struct CheckArgs {
    /// The input values; none: read the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// Check the stream as a trajectory, in one record: its poses, duration, path length and rate,
    /// its largest gap in time, and timestamps repeated or going back (exit 1 where there are any)
    #[arg(long, help_heading = "Trajectories")]
    pub trajectory: bool,

    /// With --trajectory: also exit 1 where two poses are further apart in time than this (seconds)
    #[arg(
        long,
        value_name = "SECONDS",
        requires = "trajectory",
        help_heading = "Trajectories"
    )]
    pub max_gap: Option<f64>,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot diff`.
#[derive(Args, Debug)]
pub struct DiffArgs {
    /// The two rotations A and B, as literals; one may be - for each rotation of the stream; or two
    /// trajectory files GT EST, compared pose by pose
    #[arg(value_name = "LITERAL", num_args = 2, required = true)]
    pub operands: Vec<String>,
    #[command(flatten)]
    pub pair: PairArgs,

    /// Exit with status 1 when an angle exceeds this (radians unless --degrees or a suffix)
    #[arg(
        long,
        value_name = "ANGLE",
        conflicts_with = "max",
        help_heading = "Checks"
    )]
    pub max_angle: Option<String>,

    /// The same as --max-angle
    #[arg(long, value_name = "ANGLE", help_heading = "Checks")]
    pub max: Option<String>,

    /// Exit with status 1 when the distance between two poses' translations exceeds this
    #[arg(long, value_name = "DISTANCE", help_heading = "Checks")]
    pub max_distance: Option<String>,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot slerp`.
#[derive(Args, Debug)]
pub struct SlerpArgs {
    /// The rotations A and B, as literals, then the fractions T of the way from A to B (0 to 1)
    #[arg(value_names = ["A", "B", "T"], num_args = 2.., required = true, allow_negative_numbers = true)]
    pub operands: Vec<String>,

    /// N rotations evenly spaced from A to B, both included, rather than fractions T
    #[arg(long, value_name = "N")]
    pub steps: Option<usize>,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot mean`.
#[derive(Args, Debug)]
pub struct MeanArgs {
    /// The rotations to average, as literals; none: the records of the stream
    #[arg(value_name = "LITERAL")]
    pub literals: Vec<String>,

    /// Weigh each record by this CSV column or JSON member (a number ≥ 0; 0 leaves the record out)
    #[arg(long, value_name = "NAME")]
    pub weights: Option<String>,

    /// Also write how far the rotations are from the mean: the largest angle and the rms angle
    /// (weighted), and how many were averaged
    #[arg(long)]
    pub spread: bool,
    #[command(flatten)]
    pub from: FromArg,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot random`.
#[derive(Args, Debug)]
pub struct RandomArgs {
    /// How many rotations
    #[arg(long, short = 'n', value_name = "N", default_value_t = 1)]
    pub count: u64,

    /// The seed: the same seed gives the same rotations, on every platform
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,

    /// Only rotations within this angle of the identity, uniformly among them (radians unless
    /// --degrees or a suffix)
    #[arg(long, value_name = "ANGLE", allow_negative_numbers = true)]
    pub max_angle: Option<String>,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot align-vectors`.
#[derive(Args, Debug)]
pub struct AlignVectorsArgs {
    /// One pair a b, six values ax ay az bx by bz; none: read pairs from the stream
    #[arg(value_name = "VALUES", allow_negative_numbers = true)]
    pub values: Vec<String>,

    /// The vectors are points: solve for the translation too (a ≈ R b + t), giving a pose
    #[arg(long)]
    pub points: bool,

    /// With --points: solve for a scale too (a ≈ c R b + t, Umeyama), written before the pose
    #[arg(long, requires = "points")]
    pub scale: bool,

    /// Weigh each pair by this CSV column or JSON member (a number ≥ 0; 0 leaves the pair out)
    #[arg(long, value_name = "NAME")]
    pub weights: Option<String>,
    #[command(flatten)]
    pub to: ToArgs,
    #[command(flatten)]
    pub rotations: RotationArgs,
    #[command(flatten)]
    pub output: OutputArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot hat`.
#[derive(Args, Debug)]
pub struct HatArgs {
    /// The vector x y z; none: read vectors from the stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// `rot identify`.
#[derive(Args, Debug)]
pub struct IdentifyArgs {
    /// The values whose convention is unknown; none: read pairs from a CSV or JSON stream
    #[arg(value_name = "VALUES")]
    pub values: Vec<String>,

    /// The rotation or pose the values are known to be, a literal (quat:w,x,y,z, ZYX:30deg,20deg,10deg)
    #[arg(long = "as", value_name = "LITERAL")]
    pub known: Option<String>,

    /// The largest residual angle of a reading that fits (radians unless a suffix) [default: two
    /// quanta of the least precise number given: 2e-4 for four decimals]
    #[arg(long, value_name = "ANGLE")]
    pub tolerance: Option<String>,

    /// The form of the known rotation in a stream [default: the one its CSV columns or JSON keys
    /// name]
    #[arg(long, short = 'f', value_name = "FORM", value_parser = args::form_names(), hide_possible_values = true)]
    pub from: Option<FormName>,

    /// The known rotation's angles (--as, and a stream's) are in degrees where they carry no unit
    #[arg(long, short = 'd')]
    pub degrees: bool,
    #[command(flatten)]
    pub frames: FrameArgs,
    #[command(flatten)]
    pub report: ReportArgs,
    #[command(flatten)]
    pub stream: StreamArgs,
}

/// Reports a command line that does not parse as every error of `rot` is reported (`rot: error: ...`
/// on stderr; help and version as they are, on stdout), and returns its exit status.
pub fn report_usage_error(e: &clap::Error) -> u8 {
    if e.use_stderr() {
        // A value quoted as it was typed: `-1`, which protect_negative_values gave a U+2212.
        let text = e.render().to_string().replace("'−", "'-");
        let text = text.strip_prefix("error: ").unwrap_or(&text);
        crate::diag::message(&format!("error: {}", text.trim_end()));
    } else {
        let _ = e.print();
    }
    e.exit_code() as u8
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
