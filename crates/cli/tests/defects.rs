//! Issue 12 item 5, the CLI's part: nothing given is dropped silently, every command rejects
//! unknown arguments, an empty link says so, and output that cannot be written is an error.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use std::process::{Command, Stdio};

fn run_json(args: &[&str]) -> serde_json::Value {
    let o = smclab(args);
    assert!(o.status.success(), "{args:?}: {}", stderr(&o));
    serde_json::from_str(&stdout(&o)).unwrap()
}

#[test]
fn set_preset_applies_first_and_keeps_the_other_set_keys() {
    // chattering has t_end = 10 and Σ = 60 for SMC; the t_end given before it must survive.
    let args = [
        "run",
        "--set",
        "t_end=2",
        "--set",
        "preset=chattering",
        "--controller",
        "smc",
        "--json",
    ];
    let doc = run_json(&args);
    assert_eq!(doc["scenario"]["preset"], "chattering");
    assert_eq!(doc["scenario"]["t_end"], 2.0);
    assert_eq!(doc["scenario"]["smc"]["sigma"], 60.0);
    // The same scenario as --preset: one meaning, wherever the preset is named.
    let other = run_json(&[
        "run",
        "--preset",
        "chattering",
        "--set",
        "t_end=2",
        "--controller",
        "smc",
        "--json",
    ]);
    assert_eq!(doc["scenario"], other["scenario"]);
    assert_eq!(doc["results"], other["results"]);
    // A file's keys survive a later `--set preset=` too.
    let f = tmp("alpha.json");
    std::fs::write(&f, r#"{"ftsmc": {"alpha": 0.75}}"#).unwrap();
    let doc = run_json(&[
        "run",
        "--scenario",
        f.to_str().unwrap(),
        "--set",
        "preset=chattering",
        "--set",
        "t_end=0.1",
        "--json",
    ]);
    assert_eq!(doc["scenario"]["ftsmc"]["alpha"], 0.75);
    assert_eq!(doc["scenario"]["smc"]["sigma"], 60.0);
}

#[test]
fn two_different_bases_are_refused() {
    expect_bad(
        &["run", "--preset", "paper", "--set", "preset=chattering"],
        &["--preset", "preset=chattering"],
    );
    expect_bad(
        &["run", "--set", "preset=paper", "--set", "preset=chattering"],
        &["preset"],
    );
    expect_bad(
        &[
            "run",
            "--url",
            "#v=1&preset=paper",
            "--set",
            "preset=chattering",
        ],
        &["--url", "preset=chattering"],
    );
    expect_bad(&["run", "--set", "preset=nonesuch"], &["nonesuch"]);
}

#[test]
fn every_command_rejects_unknown_arguments() {
    for args in [
        &["presets", "--bogus"][..],
        &["params", "--bogus"],
        &["link", "--bogus"],
        &["run", "--bogus"],
        &["table2", "--bogus"],
    ] {
        expect_bad(args, &["--bogus"]);
    }
    expect_bad(&["table2", "extra"], &["extra"]);
    expect_bad(&["presets", "extra"], &["extra"]);
    expect_bad(&["params", "extra"], &["extra"]);
}

#[test]
fn a_link_without_a_scenario_is_refused() {
    for link in ["", "#", "http://x/", "http://x/#", "  ", "# &&"] {
        expect_bad(&["run", "--url", link], &["--url", "carries no scenario"]);
        expect_bad(&["link", "--url", link], &["--url", "carries no scenario"]);
    }
    // A long empty link is not echoed whole.
    let long = format!("#{}", "&".repeat(100_000));
    let err = expect_bad(&["run", "--url", &long], &["carries no scenario"]);
    assert!(err.len() < 1000, "{} bytes on stderr", err.len());
    // A link with only the format version is still the paper preset, as the app reads it.
    let doc = run_json(&["run", "--url", "#v=1", "--set", "t_end=0.1", "--json"]);
    assert_eq!(doc["scenario"]["preset"], "paper");
}

#[test]
fn closed_stdout_is_an_error() {
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" run --set t_end=0.1 >&-")
        .arg(bin())
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("standard output"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn dev_null_opened_for_writing_is_not_a_closed_stdout() {
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" run --set t_end=0.1 >/dev/null")
        .arg(bin())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let o = Command::new(bin())
        .args(["run", "--set", "t_end=0.1"])
        .stdout(Stdio::null())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
}

#[test]
fn dev_null_opened_for_reading_and_writing_is_not_a_closed_stdout() {
    // What Python's subprocess.DEVNULL and node's stdio 'ignore' pass: /dev/null opened O_RDWR,
    // the same flags as the /dev/null Rust's runtime puts in place of a closed stdout.
    let devnull = || {
        std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .open("/dev/null")
            .unwrap()
    };
    let o = Command::new(bin())
        .args(["run", "--set", "t_end=0.1"])
        .stdout(devnull())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    assert!(stderr(&o).is_empty(), "{}", stderr(&o));
    // All three standard descriptors on it, and a link command, as a test runner might.
    let o = Command::new(bin())
        .args(["link", "--set", "smc.c=3"])
        .stdin(devnull())
        .stdout(devnull())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    // A closed stdout beside an open stderr is still refused, also with stdin closed.
    let o = Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" link --set smc.c=3 >&- <&-")
        .arg(bin())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("standard output is closed"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn a_full_disk_is_an_error() {
    if !std::path::Path::new("/dev/full").exists() {
        eprintln!("skipped: no /dev/full");
        return;
    }
    let o = Command::new(bin())
        .args(["run", "--set", "t_end=0.1"])
        .stdout(
            std::fs::OpenOptions::new()
                .write(true)
                .open("/dev/full")
                .unwrap(),
        )
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("standard output"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn a_closed_pipe_ends_the_output_quietly() {
    // `smclab … | head -0`: the reader is gone before the 30 s run writes its table.
    let mut child = Command::new(bin())
        .args(["run"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let o = child.wait_with_output().unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(0), "{err}");
    assert!(err.is_empty(), "{err}");
}

#[test]
fn control_characters_of_the_input_are_printed_escaped() {
    // An unknown key with an escape sequence that would clear the screen, and a file name
    // with a bell: both are echoed, neither raw.
    let err = expect_bad(&["run", "--set", "a\u{1b}[2Jb=1"], &["a\\u{1b}[2Jb"]);
    assert!(!err.contains('\u{1b}'), "{err:?}");
    let err = expect_bad(
        &["run", "--scenario", "/nonexistent/x\u{7}y.json"],
        &["x\\u{7}y.json"],
    );
    assert!(!err.contains('\u{7}'), "{err:?}");
    let err = expect_bad(&["run", "--url", "#v=1&k\u{1b}=1"], &["k\\u{1b}"]);
    assert!(!err.contains('\u{1b}'), "{err:?}");
}
