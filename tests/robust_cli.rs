//! Invariant: every CLI flag that takes a number, fed an adversarial value
//! (`nan`, `+-inf`, `-1`, `0`, `-0`, `1e300`, `1e-300`, `1e400`, a number
//! past `usize`, empty, text), makes `flexhub` either succeed with output
//! free of NaN and infinities (exit 0) or exit with code 2 and a short
//! message on stderr -- never a panic (exit 101), never a hang (each run
//! is killed after 120 s, which fails the test). Exhaustive over flags x
//! values, one flag bad at a time, around valid base commands.

use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const VALUES: [&str; 13] =
    ["nan", "inf", "-inf", "-1", "0", "-0", "1e300", "1e-300", "1e400", "18446744073709551616", "", "x", "3"];

/// Runs `flexhub args`; `None` if it had to be killed.
fn run(args: &[String]) -> Option<(i32, String, String)> {
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("spawns");
    let start = Instant::now();
    loop {
        if child.try_wait().expect("waits").is_some() {
            let out = child.wait_with_output().expect("output");
            return Some((
                out.status.code().unwrap_or(-1),
                String::from_utf8_lossy(&out.stdout).into_owned(),
                String::from_utf8_lossy(&out.stderr).into_owned(),
            ));
        }
        if start.elapsed() > Duration::from_secs(120) {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

/// Every value of `VALUES` in place of each `(flag, valid)` of `base`.
fn sweep(base: &[&str], flags: &[&str]) {
    for flag in flags {
        for value in VALUES {
            // `--flag=value`, so that clap takes `-inf` as a value.
            let mut args: Vec<String> = base.iter().map(|s| s.to_string()).collect();
            if let Some(i) = args.iter().position(|a| a == flag) {
                args.drain(i..i + 2);
            }
            args.push(format!("{flag}={value}"));
            let Some((code, out, err)) = run(&args) else {
                panic!("{args:?} did not finish within 120 s");
            };
            assert!(code == 0 || code == 2, "{args:?}: exit {code}\n{err}");
            assert!(!err.contains("panicked"), "{args:?}: {err}");
            if code == 0 {
                let lower = out.to_lowercase();
                assert!(!lower.contains("nan") && !lower.contains("inf"), "{args:?} printed\n{out}");
            } else {
                assert!(out.is_empty(), "{args:?} printed {out}");
                // Our errors are one line; clap's usage errors add a usage hint.
                assert!(!err.trim().is_empty() && err.lines().count() <= 6, "{args:?}: {err}");
            }
        }
    }
}

#[test]
fn exact_and_shape_flags() {
    sweep(
        &["exact", "--plane", "in", "--eta", "3", "--alpha", "0.5", "--mu", "0.5", "--modes", "2"],
        &["--eta", "--alpha", "--mu", "--modes"],
    );
    sweep(&["exact", "--plane", "out", "--eta-range", "0:10:3"], &["--eta-range"]);
    sweep(
        &["shape", "--plane", "out", "--eta", "3", "--mode", "2", "--points", "11"],
        &["--eta", "--mode", "--points", "--alpha", "--mu"],
    );
}

#[test]
fn modal_flags() {
    sweep(
        &["modal", "--model", "stiffened", "--n", "4", "--plane", "in", "--eta", "3", "--basis", "rotating"],
        &["--n", "--eta", "--alpha", "--mu", "--modes", "--design-eta"],
    );
}

#[test]
fn reference_flags() {
    sweep(
        &[
            "modal",
            "--model",
            "reference",
            "--plane",
            "in",
            "--eta",
            "3",
            "--elements",
            "4",
            "--ea-ratio",
            "1e6",
        ],
        &["--eta", "--alpha", "--mu", "--modes", "--elements", "--ea-ratio"],
    );
    sweep(
        &["spinup", "--model", "reference", "--elements", "2", "--ea-ratio", "1e6", "--t-end", "0.02"],
        &["--elements", "--ea-ratio", "--dt", "--t-end", "--omega-s"],
    );
}

#[test]
fn spinup_flags() {
    sweep(
        &["spinup", "--model", "stiffened", "--t-end", "0.2", "--dt", "0.005", "--modes", "2"],
        &["--t-end", "--dt", "--modes", "--omega-s"],
    );
    sweep(
        &["spinup", "--model", "linear", "--t-end", "0.2", "--dt", "0.005", "--modes", "2"],
        &["--omega-s"],
    );
    sweep(
        &["spinup", "--model", "second-order", "--t-end", "0.2", "--dt", "0.005", "--modes", "2"],
        &["--t-end", "--dt", "--modes", "--omega-s"],
    );
    for model in ["rapier-chain", "mujoco"] {
        sweep(
            &["spinup", "--model", model, "--links", "4", "--t-end", "0.05", "--dt", "0.005"],
            &["--t-end", "--dt", "--links", "--omega-s"],
        );
    }
}

#[test]
fn chain_and_advise_flags() {
    sweep(
        &["chain", "--engine", "mujoco", "--links", "4", "--plane", "in", "--eta", "2", "--modes", "2"],
        &["--links", "--eta", "--modes", "--alpha", "--mu"],
    );
    sweep(&["advise", "models/kane.toml", "--tolerance", "0.01"], &["--tolerance"]);
}

#[test]
fn word_options_refuse_unknown_words_with_the_possible_values() {
    let cases: [&[&str]; 7] = [
        &["exact", "--plane", "x", "--eta", "1"],
        &["modal", "--model", "x", "--n", "2", "--plane", "in", "--eta", "1"],
        &["modal", "--model", "linear", "--basis", "x", "--n", "2", "--plane", "in", "--eta", "1"],
        &["chain", "--engine", "x", "--links", "4", "--plane", "in", "--eta", "1"],
        &["chain", "--engine", "mujoco", "--method", "x", "--links", "4", "--plane", "in", "--eta", "1"],
        &["spinup", "--model", "x"],
        &["advise", "models/kane.toml", "--quantity", "x"],
    ];
    for args in cases {
        let args: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        let (code, out, err) = run(&args).expect("finishes");
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert!(err.contains("invalid value 'x'") && err.contains("possible values"), "{args:?}: {err}");
    }
}
