//! Helpers shared by the CLI's end-to-end tests.
#![allow(dead_code, clippy::unwrap_used)]

use std::io::Read;
use std::path::PathBuf;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// The paper preset's reference values: the core's copy of `shared/spec/reference/`
/// (`crates/core/tests/reference_files.rs` fails when the copy drifts from the spec).
pub const REFERENCE: &str = include_str!("../../../core/tests/reference/paper-preset.json");

pub fn reference() -> serde_json::Value {
    serde_json::from_str(REFERENCE).unwrap()
}

/// `shared/spec/` beside the repository (as the core's reference test finds it), if present.
pub fn spec_dir() -> Option<PathBuf> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/spec");
    dir.is_dir().then_some(dir)
}

pub fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_smclab")
}

pub fn smclab(args: &[&str]) -> Output {
    Command::new(bin())
        .args(args)
        .output()
        .expect("smclab runs")
}

pub fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A fresh file path in this test process's temporary directory.
pub fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("smclab-cli-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// The result of a bounded run: `None` for the status if it had to be killed at the deadline.
pub struct Bounded {
    pub code: Option<i32>,
    pub timed_out: bool,
    pub elapsed: Duration,
    pub stdout: String,
    pub stderr: String,
}

/// Runs smclab under an address-space limit (`ulimit -v`, KiB) and a wall-clock deadline, so
/// that a test of unbounded reading fails instead of eating the machine or hanging.
pub fn smclab_bounded(args: &[&str], mem_kib: u64, deadline: Duration) -> Bounded {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!("ulimit -v {mem_kib} && exec \"$0\" \"$@\""))
        .arg(bin())
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh runs");
    let (mut out, mut err) = (child.stdout.take().unwrap(), child.stderr.take().unwrap());
    // Drain both pipes on threads so that a chatty child cannot block on a full pipe.
    let out_t = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = out.read_to_end(&mut s);
        s
    });
    let err_t = std::thread::spawn(move || {
        let mut s = Vec::new();
        let _ = err.read_to_end(&mut s);
        s
    });
    let t0 = Instant::now();
    let (code, timed_out) = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break (st.code(), false);
        }
        if t0.elapsed() > deadline {
            let _ = child.kill();
            let _ = child.wait();
            break (None, true);
        }
        std::thread::sleep(Duration::from_millis(10));
    };
    let elapsed = t0.elapsed();
    Bounded {
        code,
        timed_out,
        elapsed,
        stdout: String::from_utf8_lossy(&out_t.join().unwrap()).into_owned(),
        stderr: String::from_utf8_lossy(&err_t.join().unwrap()).into_owned(),
    }
}

/// Asserts exit code 2, a message containing every needle, nothing on stdout, no panic.
pub fn expect_bad(args: &[&str], needles: &[&str]) -> String {
    let o = smclab(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for needle in needles {
        assert!(
            err.contains(needle),
            "{args:?}: stderr does not name '{needle}':\n{err}"
        );
    }
    assert!(!err.contains("panicked"), "{err}");
    assert!(stdout(&o).is_empty(), "{args:?}: {}", stdout(&o));
    err
}
