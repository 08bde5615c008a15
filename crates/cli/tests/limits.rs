//! Issue 12 item 4: `--scenario` files are read with a size cap, without reading them whole;
//! devices and FIFOs are refused before they are opened; stderr stays bounded.

#![allow(clippy::unwrap_used)]
mod common;
use common::*;
use std::io::Write;
use std::time::Duration;

/// Enough address space for the CLI to refuse a file (no simulation runs), far too little to
/// hold a 50 MB file parsed as JSON.
const MEM_KIB: u64 = 256 * 1024;
const QUICK: Duration = Duration::from_secs(10);

fn assert_refused(file: &str, needles: &[&str]) -> Bounded {
    let b = smclab_bounded(&["run", "--scenario", file], MEM_KIB, QUICK);
    assert!(
        !b.timed_out,
        "--scenario {file}: still running after {QUICK:?}\n{}",
        b.stderr
    );
    assert_eq!(b.code, Some(2), "--scenario {file}: {}", b.stderr);
    for n in needles {
        assert!(
            b.stderr.contains(n),
            "--scenario {file}: no '{n}' in:\n{}",
            b.stderr
        );
    }
    assert!(!b.stderr.contains("panicked"), "{}", b.stderr);
    assert!(b.stdout.is_empty(), "{}", b.stdout);
    b
}

#[test]
fn dev_zero_is_refused_without_reading_it() {
    assert_refused("/dev/zero", &["/dev/zero", "not a regular file"]);
}

#[test]
fn a_fifo_is_refused_without_opening_it() {
    let fifo = tmp("scenario.fifo");
    let _ = std::fs::remove_file(&fifo);
    let st = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .expect("mkfifo runs");
    assert!(st.success());
    // Nobody ever writes to it: opening it for reading would block forever.
    assert_refused(fifo.to_str().unwrap(), &["scenario.fifo", "FIFO"]);
}

#[test]
fn a_directory_is_refused() {
    let dir = tmp("a-directory");
    std::fs::create_dir_all(&dir).unwrap();
    assert_refused(
        dir.to_str().unwrap(),
        &["a-directory", "not a regular file"],
    );
}

#[test]
fn a_50_mb_file_is_refused_quickly_in_bounded_memory() {
    // A valid JSON object of 50 MB (unknown keys): reading and parsing it whole takes well
    // over the 256 MiB address space the child is given.
    let path = tmp("big.json");
    let mut f = std::io::BufWriter::new(std::fs::File::create(&path).unwrap());
    write!(f, "{{").unwrap();
    let mut n = 0usize;
    let mut i = 0u64;
    while n < 50_000_000 {
        let entry = format!("\"unknown_key_{i:012}\": 0.5, ");
        n += entry.len();
        f.write_all(entry.as_bytes()).unwrap();
        i += 1;
    }
    write!(f, "\"t_end\": 1}}").unwrap();
    drop(f);
    let b = assert_refused(path.to_str().unwrap(), &["big.json", "2097152-byte limit"]);
    std::fs::remove_file(&path).unwrap();
    assert!(b.elapsed < Duration::from_secs(5), "took {:?}", b.elapsed);
    // A sparse file of the same size (zeros, never written): refused by its size alone.
    let sparse = tmp("sparse.json");
    std::fs::File::create(&sparse)
        .unwrap()
        .set_len(50 << 20)
        .unwrap();
    assert_refused(
        sparse.to_str().unwrap(),
        &["sparse.json", "2097152-byte limit"],
    );
    std::fs::remove_file(&sparse).unwrap();
}

#[test]
fn the_cap_is_exact_and_a_file_under_it_is_read() {
    const CAP: usize = 2 * 1024 * 1024;
    // Exactly at the cap: accepted (padding is JSON whitespace).
    let head = br#"{"t_end": 0.05, "controllers": ["smc"]}"#;
    let mut at = head.to_vec();
    at.resize(CAP, b' ');
    let path = tmp("at-cap.json");
    std::fs::write(&path, &at).unwrap();
    let o = smclab(&["run", "--scenario", path.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let doc: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(doc["scenario"]["t_end"], 0.05);
    // One byte more: refused, naming the limit.
    at.push(b' ');
    let path = tmp("over-cap.json");
    std::fs::write(&path, &at).unwrap();
    assert_refused(
        path.to_str().unwrap(),
        &["over-cap.json", "2097152-byte limit"],
    );
    std::fs::remove_file(&path).unwrap();
}

#[test]
fn fifty_thousand_unknown_keys_print_a_bounded_number_of_lines() {
    let path = tmp("many-unknown.json");
    let body: Vec<String> = (0..50_000).map(|i| format!("\"nokey{i}\": 1")).collect();
    std::fs::write(&path, format!("{{{}}}", body.join(", "))).unwrap();
    let b = smclab_bounded(
        &["run", "--scenario", path.to_str().unwrap()],
        MEM_KIB,
        Duration::from_secs(30),
    );
    assert!(!b.timed_out, "still running after 30 s");
    assert_eq!(b.code, Some(2), "{}", &b.stderr[..b.stderr.len().min(2000)]);
    let lines = b.stderr.lines().count();
    assert!(lines <= 30, "{lines} lines on stderr");
    // The first problems by name, then how many more there are.
    assert!(b.stderr.contains("nokey0"), "{}", b.stderr);
    assert!(b.stderr.contains("and 49980 more"), "{}", b.stderr);
    assert!(b.stdout.is_empty());
}
