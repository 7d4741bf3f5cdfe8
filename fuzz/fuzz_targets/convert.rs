//! A whole `rot convert` from arbitrary bytes, through the real command line in-process: it never
//! panics, and ends with status 0, 1 or 2.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    // The first line is the argument list, the rest is ignored: standard input is not read here (the
    // stream targets cover the readers); arguments of every shape are.
    let text = String::from_utf8_lossy(data);
    let args: Vec<&str> = text.lines().next().unwrap_or("").split(' ').collect();
    let mut argv = vec!["rot", "convert"];
    argv.extend(args);
    if argv
        .iter()
        .any(|a| *a == "--out" || *a == "--file" || a.starts_with("--generate"))
    {
        return; // no files touched by the fuzzer
    }
    let protected = rot::cli::protect_negative_values(argv.iter().map(std::ffi::OsString::from));
    if let Ok(cli) = <rot::cli::Cli as clap::Parser>::try_parse_from(protected) {
        if let Some(rot::cli::Command::Convert(c)) = &cli.command {
            if c.values.is_empty() {
                return; // would read standard input
            }
        }
        let code = rot::cmd::run(&cli);
        assert!(code <= 2);
    }
});
