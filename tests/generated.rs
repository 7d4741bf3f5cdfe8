//! The man pages and completions in man/ and completions/ are generated from the clap definition
//! (`rot --generate WHAT`); these tests fail when a committed file is stale, and check that each one
//! loads where its program is installed. `ROT_REGENERATE=1 cargo test --test generated` rewrites them.

use rot::cmd::generate::{generate, GENERATED};
use std::path::Path;
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn committed_files_are_up_to_date() {
    let regenerate = std::env::var_os("ROT_REGENERATE").is_some();
    let mut stale = Vec::new();
    for (what, path) in GENERATED {
        let fresh = generate(what).unwrap();
        let file = root().join(path);
        if regenerate {
            std::fs::write(&file, &fresh).unwrap();
            continue;
        }
        // The binary writes the same as the library.
        let out = Command::new(env!("CARGO_BIN_EXE_rot"))
            .args(["--generate", what])
            .output()
            .unwrap();
        assert!(
            out.status.success() && out.stdout == fresh,
            "rot --generate {what}"
        );
        if std::fs::read(&file).ok().as_ref() != Some(&fresh) {
            stale.push(format!("  rot --generate {what} > {path}"));
        }
    }
    assert!(
        stale.is_empty(),
        "generated files are stale; run `ROT_REGENERATE=1 cargo test --test generated`, or:\n{}",
        stale.join("\n")
    );
}

#[test]
fn every_command_has_its_man_page() {
    use clap::CommandFactory;
    for sub in rot::cli::Cli::command().get_subcommands() {
        let what = format!("man-{}", sub.get_name());
        assert!(
            GENERATED.iter().any(|(w, _)| *w == what),
            "no man page for rot {}",
            sub.get_name()
        );
    }
}

fn exists(program: &str) -> bool {
    Command::new("sh")
        .arg("-c")
        .arg(format!("command -v {program}"))
        .output()
        .is_ok_and(|o| o.status.success())
}

#[test]
fn man_pages_render_without_warnings() {
    if !exists("man") {
        eprintln!("man is not installed here: not checked");
        return;
    }
    for (what, path) in GENERATED.iter().filter(|(w, _)| w.starts_with("man")) {
        let out = Command::new("man")
            .args(["--warnings", "-l"])
            .arg(root().join(path))
            .env("MANWIDTH", "80")
            .env("MAN_KEEP_FORMATTING", "")
            .output()
            .unwrap();
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && stderr.is_empty(),
            "{what}: {stderr}"
        );
        assert!(
            String::from_utf8_lossy(&out.stdout).contains("rot"),
            "{what}"
        );
    }
    let page = std::fs::read_to_string(root().join("man/rot.1")).unwrap();
    for section in [
        ".SH CONVENTIONS",
        ".SH EXIT STATUS",
        ".SH ENVIRONMENT",
        ".SH EXAMPLES",
    ] {
        assert!(page.contains(section), "{section}");
    }
}

#[test]
fn bash_completion_loads_and_completes_values() {
    let script = root().join("completions/rot.bash");
    let out = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "source '{}' && complete -p rot && COMP_WORDS=(rot convert --from q); COMP_CWORD=3; _rot rot q --from; printf '%s\\n' \"${{COMPREPLY[@]}}\"",
            script.display()
        ))
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(stdout.contains("-F _rot rot"), "{stdout}");
    assert!(
        stdout.lines().any(|l| l == "quat") && stdout.lines().any(|l| l == "quaternion"),
        "{stdout}"
    );
}

#[test]
fn other_shells_load_their_completions_where_installed() {
    for (shell, file, command) in [
        (
            "fish",
            "completions/rot.fish",
            "source {}; and complete -C 'rot convert --on-error '",
        ),
        (
            "zsh",
            "completions/_rot",
            "autoload -U compinit; compinit -u; source {}",
        ),
        ("pwsh", "completions/_rot.ps1", ". {}"),
        ("elvish", "completions/rot.elv", "eval (slurp < {})"),
    ] {
        if !exists(shell) {
            eprintln!("{shell} is not installed here: not checked");
            continue;
        }
        let path = root().join(file);
        let out = Command::new(shell)
            .arg("-c")
            .arg(command.replace("{}", &format!("'{}'", path.display())))
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{shell}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        if shell == "fish" {
            let stdout = String::from_utf8_lossy(&out.stdout);
            assert!(
                stdout.contains("skip") && stdout.contains("pass"),
                "{stdout}"
            );
        }
    }
}

#[test]
fn help_has_no_color_off_a_terminal_or_with_no_color() {
    for env in [("NO_COLOR", "1"), ("TERM", "dumb"), ("ROT_NONE", "")] {
        let out = Command::new(env!("CARGO_BIN_EXE_rot"))
            .args(["convert", "--help"])
            .env(env.0, env.1)
            .output()
            .unwrap();
        assert!(!out.stdout.contains(&0x1b), "escape codes with {env:?}");
    }
}
