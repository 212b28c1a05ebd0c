//! The `flexhub exact` and `flexhub shape` commands print what the exact
//! solver computes, in the documented CSV formats, and turn every kind of
//! bad input into one line on stderr with exit code 2 (never a panic).

mod cli_support;

use cli_support::flexhub;

#[test]
fn exact_out_of_plane_eta_10_prints_the_reference_digits() {
    let (code, out, _) = flexhub(&["exact", "--plane", "out", "--eta", "10"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "mode,omega");
    // The reference digits (Wright et al. / 60-digit series).
    assert!(lines[1].starts_with("1,11.2023277622"), "{}", lines[1]);
    assert!(lines[2].starts_with("2,33.64036585"), "{}", lines[2]);
    assert!(lines[3].starts_with("3,74.64929459"), "{}", lines[3]);
    // At least 13 significant digits on every row.
    for l in &lines[1..] {
        let digits = l.split(',').nth(1).unwrap().chars().filter(char::is_ascii_digit).count();
        assert!(digits >= 13, "{l}");
    }
}

#[test]
fn eta_range_sweeps_in_order() {
    let (code, out, _) = flexhub(&["exact", "--plane", "in", "--eta-range", "0:10:3", "--modes", "2"]);
    assert_eq!(code, 0);
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "eta,mode,omega");
    assert_eq!(lines.len(), 1 + 3 * 2);
    assert!(lines[1].starts_with("0,1,3.516015268"), "{}", lines[1]);
}

#[test]
fn shape_prints_a_normalised_mode() {
    let (code, out, _) = flexhub(&["shape", "--plane", "in", "--eta", "5", "--mode", "2", "--points", "11"]);
    assert_eq!(code, 0);
    let rows: Vec<(f64, f64)> = out
        .lines()
        .skip(1)
        .map(|l| {
            let mut it = l.split(',').map(|v| v.parse::<f64>().unwrap());
            (it.next().unwrap(), it.next().unwrap())
        })
        .collect();
    assert_eq!(rows.len(), 11);
    assert_eq!(rows[0], (0.0, 0.0));
    assert!(rows[10].1 > 0.0);
    assert!(rows.iter().all(|r| r.1.abs() <= 1.0 + 1e-12));
}

#[test]
fn bad_input_is_one_line_and_exit_code_2() {
    let cases: &[&[&str]] = &[
        &["exact", "--plane", "out", "--eta", "nan"],
        &["exact", "--plane", "out", "--eta", "-1"],
        &["exact", "--plane", "out", "--eta", "inf"],
        &["exact", "--plane", "out", "--eta", "1001"],
        &["exact", "--plane", "out", "--eta", "1", "--alpha", "11"],
        &["exact", "--plane", "out", "--eta", "1", "--mu", "-0.1"],
        &["exact", "--plane", "out", "--eta", "1", "--modes", "0"],
        &["exact", "--plane", "out", "--eta", "1", "--modes", "11"],
        &["exact", "--plane", "out", "--eta-range", "0:1"],
        &["exact", "--plane", "out", "--eta-range", "0:1:0"],
        &["exact", "--plane", "out", "--eta-range", "0:x:3"],
        &["exact", "--plane", "sideways", "--eta", "1"],
        &["shape", "--plane", "in", "--eta", "1", "--mode", "0"],
        &["shape", "--plane", "in", "--eta", "1", "--mode", "1", "--points", "1"],
    ];
    for args in cases {
        let (code, out, err) = flexhub(args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(out.is_empty(), "{args:?} printed {out}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        // Our own errors are one line; clap's usage errors add a hint line,
        // and for a word-valued option (`--plane`) the list of possible values.
        assert!(err.lines().count() <= 4, "{args:?}: {err}");
    }
}
