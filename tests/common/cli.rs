//! Running the real `rot` binary (assert_cmd).

use assert_cmd::assert::Assert;
use assert_cmd::Command;

/// `rot ARGS` with an empty standard input.
pub fn rot(args: &[&str]) -> Command {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.args(args).write_stdin("");
    cmd
}

/// `rot ARGS` started with its standard input, output and error piped, for a test that writes and
/// reads while the run goes on.
pub fn spawn(args: &[&str]) -> std::process::Child {
    use std::process::Stdio;
    std::process::Command::new(env!("CARGO_BIN_EXE_rot"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("rot starts")
}

/// Runs `rot ARGS`.
pub fn run(args: &[&str]) -> Assert {
    rot(args).assert()
}

/// Runs `rot ARGS` with `input` on standard input.
pub fn piped(args: &[&str], input: &str) -> Assert {
    let mut cmd = rot(args);
    cmd.write_stdin(input.as_bytes().to_vec());
    cmd.assert()
}

/// The output of a successful run with no warnings.
pub fn ok(args: &[&str]) -> String {
    let out = run(args).success().stderr("").get_output().stdout.clone();
    String::from_utf8(out).unwrap()
}

/// The standard output of a run, whatever its status.
pub fn stdout(a: &Assert) -> String {
    String::from_utf8(a.get_output().stdout.clone()).unwrap()
}

/// The standard error of a run.
pub fn stderr(a: &Assert) -> String {
    String::from_utf8(a.get_output().stderr.clone()).unwrap()
}

/// `rot convert --from FROM --to TO REST...`, which must succeed without warnings.
pub fn convert(from: &str, to: &str, rest: &[&str]) -> String {
    let mut args = vec!["convert", "--from", from, "--to", to];
    args.extend_from_slice(rest);
    ok(&args)
}

/// The numbers of a line of text.
pub fn numbers(s: &str) -> Vec<f64> {
    s.split_whitespace().map(|t| t.parse().unwrap()).collect()
}

/// Whether two lists of numbers agree to `tol`.
pub fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// A new empty directory for the files of one test.
pub fn tempdir() -> std::path::PathBuf {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static N: AtomicUsize = AtomicUsize::new(0);
    let dir = std::env::temp_dir().join(format!(
        "rot-test-{}-{}",
        std::process::id(),
        N.fetch_add(1, Ordering::SeqCst)
    ));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
