//! `rot --generate WHAT`: the man pages and shell completions, from the one clap definition.

use crate::cli::Cli;
use crate::diag::Error;
use clap::CommandFactory;
use clap_complete::Shell;

/// What `--generate` can write, each to its file of the project (`man/...`, `completions/...`).
pub const GENERATED: &[(&str, &str)] = &[
    ("man", "man/rot.1"),
    ("man-convert", "man/rot-convert.1"),
    ("man-compose", "man/rot-compose.1"),
    ("man-invert", "man/rot-invert.1"),
    ("man-apply", "man/rot-apply.1"),
    ("man-check", "man/rot-check.1"),
    ("man-diff", "man/rot-diff.1"),
    ("man-hat", "man/rot-hat.1"),
    ("man-slerp", "man/rot-slerp.1"),
    ("man-mean", "man/rot-mean.1"),
    ("man-random", "man/rot-random.1"),
    ("man-align-vectors", "man/rot-align-vectors.1"),
    ("man-identify", "man/rot-identify.1"),
    ("man-ape", "man/rot-ape.1"),
    ("man-rpe", "man/rot-rpe.1"),
    ("man-align", "man/rot-align.1"),
    ("man-resample", "man/rot-resample.1"),
    ("complete-bash", "completions/rot.bash"),
    ("complete-zsh", "completions/_rot"),
    ("complete-fish", "completions/rot.fish"),
    ("complete-powershell", "completions/_rot.ps1"),
    ("complete-elvish", "completions/rot.elv"),
];

/// The text of `what`.
pub fn generate(what: &str) -> Result<Vec<u8>, Error> {
    let mut cmd = Cli::command();
    cmd.build();
    let mut out = Vec::new();
    if let Some(shell) = what.strip_prefix("complete-") {
        let shell: Shell = shell.parse().map_err(|_| {
            Error::Usage(format!(
                "--generate: no completions for the shell '{shell}'"
            ))
        })?;
        clap_complete::generate(shell, &mut cmd, "rot", &mut out);
        return Ok(out);
    }
    let page = match what {
        "man" => cmd.clone(),
        _ => {
            let name = what
                .strip_prefix("man-")
                .and_then(|sub| cmd.find_subcommand(sub))
                .ok_or_else(|| {
                    Error::Usage(format!(
                        "--generate: unknown '{what}'; expected one of {}",
                        names()
                    ))
                })?;
            let full = format!("rot-{}", name.get_name());
            name.clone().name(full).version(env!("CARGO_PKG_VERSION"))
        }
    };
    clap_mangen::Man::new(page)
        .render(&mut out)
        .map_err(Error::Write)?;
    if what == "man" {
        out.extend_from_slice(MAN_SECTIONS.as_bytes());
    }
    Ok(out)
}

fn names() -> String {
    GENERATED
        .iter()
        .map(|(n, _)| *n)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The sections of rot.1 beyond the options: the conventions, exit status, environment, examples.
const MAN_SECTIONS: &str = r#".SH CONVENTIONS
A rotation is read actively: it turns a vector, v = R v', and the columns of its matrix are the body axes in reference coordinates. Composition is the matrix product: \fBrot compose A B\fR is A\(md B, B acting on a vector first.
.SS Forms and the order of their values
.TP
\fBmatrix\fR (mat, dcm)
r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major. A matrix that is not orthogonal is replaced by its nearest rotation (with a warning past \fB\-\-tolerance\fR); det \(<= 0 is an error.
.TP
\fBquat\fR (quaternion, q)
w x y z, scalar first, Hamilton product; x y z w with \fB\-\-scalar\-last\fR. Output quaternions have w \(>= 0.
.TP
\fBwxyz\fR, \fBxyzw\fR
the quaternion scalar first, or scalar last, whatever \fB\-\-scalar\-last\fR says.
.TP
\fBaxis\-angle\fR (aa)
x y z angle; the axis is normalized on input. Output angles are in [0, \(*p], the identity is axis 1 0 0, angle 0.
.TP
\fBrotvec\fR (rv)
the rotation vector angle\(mu axis; output norm \(<= \(*p.
.TP
\fBeuler\fR, \fBypr\fR, \fBrpy\fR, \fBZYX\fR, \fBxyz\fR, ...
three angles in the order of the sequence (\fB\-\-seq\fR for \fBeuler\fR, default ZYX: yaw pitch roll; \fBypr\fR is ZYX, \fBrpy\fR is xyz).
.TP
\fBpose\fR (transform), \fBpose34\fR (kitti), \fBtq\fR, \fBt\-euler\fR
poses, T = [R t; 0 0 0 1], mapping a point p to R p + t: the 4\(mu4 row\-major (the last row must be 0 0 0 1), its first three rows, tx ty tz and a quaternion, tx ty tz and Euler angles in \fB\-\-seq\fR. A rotation is a pose with t = 0; a pose is written in a rotation form only with \fB\-\-rotation\-only\fR. \fBrot compose\fR multiplies poses, \fBrot invert\fR gives [R\(aa \-R\(aat], \fBrot apply\fR moves points (\fB\-\-vector\fR: turns directions), \fBrot diff\fR adds the distance between the origins.
.SS Euler sequences
Three of X, Y, Z with no two neighbours equal, spelt as in scipy: uppercase intrinsic (intrinsic ABC with angles a, b, c is R = R_A(a) R_B(b) R_C(c)), lowercase extrinsic (abc is R = R_C(c) R_B(b) R_A(a)). Output: first and third angles in [\-\(*p, \(*p], the middle in [\-\(*p/2, \(*p/2] (Tait\-Bryan) or [0, \(*p] (proper Euler). At gimbal lock the third angle is set to 0, with a warning.
.SS Angles and numbers
Angles are radians unless \fB\-\-degrees\fR; a value may carry its own unit: 90deg, 90\(de, 1.5rad. Values may be separate arguments or comma\-separated; a leading minus is a number, not a flag. Output numbers are the shortest decimal that reads back to the same double, never \-0; \fB\-\-precision\fR rounds for people.
.SS Streams
With no values, records are read from standard input or \fB\-\-file\fR. The input says what it is: JSON where it starts with { (or [{), CSV where its first line is a header of names, TUM or EuRoC where it has their header, else text; \fB\-i\fR forces a format. The form read is what the CSV columns or the first JSON object's key name, or the trajectory format's; \fB\-\-from\fR names it where the input does not (text). CSV columns: qw,qx,qy,qz (qx,qy,qz,qw); r11,...,r33; ax,ay,az,angle; rx,ry,rz; yaw,pitch,roll (ZYX), roll,pitch,yaw (xyz), euler_SEQ_1,... (another sequence). JSON keys name the quaternion order and the Euler sequence: matrix, quat, quat_xyzw, axis_angle, rotvec, ypr, rpy, euler_SEQ, pose, pose34, tq, tq_xyzw, t_ypr, t_rpy, t_euler_SEQ; JSON may be pretty\-printed, and a quaternion an object of x, y, z, w. Every other column or key passes through. Trajectory files: \fB\-i\fR/\fB\-o\fR/\fB\-\-format\fR \fBtum\fR (timestamp tx ty tz qx qy qz qw), \fBkitti\fR (12 values of the 3\(mu4 pose), \fBeuroc\fR (CSV, timestamp in ns, p, q w x y z); timestamps pass through and convert between seconds and nanoseconds exactly, in any decimal notation, and a warning says where they are dropped, made up, rounded past the nanosecond, out of time order, or look like another unit (\fB\-\-stamp\-unit\fR). Each kind of warning is shown once, and summarised at the end with its count and worst case.
.SH EXIT STATUS
.TP
0
success; warnings may have been printed
.TP
1
bad input or data (and \fBrot check\fR when the input is not a rotation, \fBrot diff \-\-max\fR when an angle exceeds it)
.TP
2
bad usage
.PP
A closed standard output (\fBrot ... | head\fR) ends rot quietly with status 0.
.SH ENVIRONMENT
.TP
NO_COLOR
when set, help is printed without color (as it is whenever standard output is not a terminal, or TERM=dumb).
.SH EXAMPLES
.nf
rot convert \-\-from euler \-\-to quat 90deg 0 0
rot convert \-\-from quat \-\-scalar\-last \-\-to ypr \-d 0 0 0.7071067811865476 0.7071067811865476
rot convert \-\-to ypr \-d \-\-file poses.csv \-\-out ypr.csv
rot compose rz:90deg \- \-i csv \-\-to quat < poses.csv
rot diff quat:1,0,0,0 rotvec:0,0,1e\-9 \-\-max 1e\-6
.fi
.SH SEE ALSO
\fBrot\-convert\fR(1), \fBrot\-compose\fR(1), \fBrot\-invert\fR(1), \fBrot\-apply\fR(1), \fBrot\-check\fR(1), \fBrot\-diff\fR(1), \fBrot\-hat\fR(1), \fBrot\-slerp\fR(1), \fBrot\-mean\fR(1), \fBrot\-random\fR(1), \fBrot\-align\-vectors\fR(1), \fBrot\-identify\fR(1), \fBrot\-ape\fR(1), \fBrot\-rpe\fR(1), \fBrot\-align\fR(1), \fBrot\-resample\fR(1)
"#;
