//! The README's examples, run: in every ```console block, each `$ command` line runs in bash with the
//! built `rot` first on the PATH, and its output must be the lines that follow it.

use std::path::Path;
use std::process::Command;

#[test]
fn readme_examples_print_what_they_say() {
    let readme = include_str!("../README.md");
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_rot")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let mut examples = 0;
    let mut in_block = false;
    let mut current: Option<(String, String)> = None;
    let mut all = Vec::new();
    for line in readme.lines() {
        if line.starts_with("```console") {
            in_block = true;
            continue;
        }
        if !in_block {
            continue;
        }
        if line.starts_with("```") || line.starts_with("$ ") {
            all.extend(current.take());
            if line.starts_with("```") {
                in_block = false;
            } else {
                current = Some((line[2..].to_string(), String::new()));
            }
            continue;
        }
        if let Some((_, expected)) = current.as_mut() {
            expected.push_str(line);
            expected.push('\n');
        }
    }
    for (command, expected) in all {
        let out = Command::new("bash")
            .arg("-c")
            .arg(&command)
            .env("PATH", &path)
            .output()
            .unwrap();
        assert_eq!(
            String::from_utf8_lossy(&out.stdout),
            expected,
            "README example `{command}` printed otherwise (stderr: {})",
            String::from_utf8_lossy(&out.stderr)
        );
        examples += 1;
    }
    assert!(examples >= 8, "only {examples} examples found");
}

#[test]
fn readme_makefile_rule_passes_and_fails_as_it_says() {
    if Command::new("make").arg("--version").output().is_err() {
        eprintln!("make is not installed here: not checked");
        return;
    }
    let readme = include_str!("../README.md");
    let rule: String = readme
        .split("```make\n")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("a make block in the README")
        .to_string();
    let dir = std::env::temp_dir().join(format!("rot-make-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("Makefile"), &rule).unwrap();
    std::fs::write(dir.join("reference.txt"), "1 0 0 0\n").unwrap();
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_rot")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let make = |estimate: &str| {
        std::fs::write(dir.join("estimate.txt"), estimate).unwrap();
        Command::new("make")
            .args(["-s", "-B", "check-calibration"])
            .current_dir(&dir)
            .env("PATH", &path)
            .output()
            .unwrap()
    };
    // 0.01° off: within the tenth of a degree.
    let out = make("0.9999999999961922 0.0000872664625997 0 0\n");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // 1° off: the build fails.
    let out = make("0.9999619230641713 0.008726535498373935 0 0\n");
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("exceeds --max 0.1"));
}

#[test]
fn readme_gnu_parallel_recipe_gives_what_one_run_gives() {
    if Command::new("parallel").arg("--version").output().is_err() {
        eprintln!("GNU parallel is not installed here: not checked");
        return;
    }
    let readme = include_str!("../README.md");
    let recipe = readme
        .split("```sh\n")
        .find(|block| block.contains("parallel --pipe"))
        .and_then(|rest| rest.split("```").next())
        .expect("the GNU parallel recipe in the README");
    let dir = std::env::temp_dir().join(format!("rot-parallel-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // Enough rows for several blocks of the recipe's, once its 20M is made small.
    let mut quats = String::from("qw,qx,qy,qz\n");
    for i in 0..20_000 {
        let a = i as f64 * 0.001;
        quats += &format!("{},{},0,{}\n", a.cos(), a.sin() * 0.6, a.sin() * 0.8);
    }
    std::fs::write(dir.join("quats.csv"), &quats).unwrap();
    let recipe = recipe.replace("--block 20M", "--block 64k");
    let bin_dir = Path::new(env!("CARGO_BIN_EXE_rot")).parent().unwrap();
    let path = format!(
        "{}:{}",
        bin_dir.display(),
        std::env::var("PATH").unwrap_or_default()
    );
    let out = Command::new("bash")
        .args(["-c", &recipe])
        .current_dir(&dir)
        .env("PATH", &path)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let one = Command::new(env!("CARGO_BIN_EXE_rot"))
        .args(["convert", "-j1", "--from", "quat", "--to", "euler"])
        .arg("--file")
        .arg(dir.join("quats.csv"))
        .output()
        .unwrap();
    let got = std::fs::read(dir.join("euler.csv")).unwrap();
    assert_eq!(
        String::from_utf8_lossy(&got),
        String::from_utf8_lossy(&one.stdout)
    );
}
