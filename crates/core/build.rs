//! The build id (`smclab_core::job::BUILD`): a hash of everything a run of the core depends on
//! (its sources, the preset and lesson files compiled in, its manifest and the workspace's lock
//! file, so a changed dependency counts too). The app and its Web Worker embed the same core,
//! so within one build they agree, and a worker cached from another build is told apart
//! (`platform::pool::hello_verdict` in the app). Only this script reads files; the core itself
//! does no I/O.

use std::path::{Path, PathBuf};

/// 64-bit FNV-1a: stable across Rust versions and platforms (std's hasher promises neither).
fn fnv(h: &mut u64, bytes: &[u8]) {
    for b in bytes {
        *h ^= u64::from(*b);
        *h = h.wrapping_mul(0x0100_0000_01b3);
    }
}

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            files(&p, out);
        } else {
            out.push(p);
        }
    }
}

fn main() {
    let root = PathBuf::from(std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets it"));
    let inputs = [
        root.join("src"),
        root.join("Cargo.toml"),
        root.join("../../assets/presets"),
        root.join("../../assets/lessons"),
        root.join("../../Cargo.lock"),
    ];
    let mut list = Vec::new();
    for p in &inputs {
        println!("cargo:rerun-if-changed={}", p.display());
        if p.is_dir() {
            files(p, &mut list);
        } else if p.is_file() {
            list.push(p.clone());
        }
    }
    // Sorted by the path relative to the crate: the same id wherever the checkout lies.
    let mut rel: Vec<(String, PathBuf)> = list
        .into_iter()
        .map(|p| {
            let r = p
                .strip_prefix(&root)
                .unwrap_or(&p)
                .to_string_lossy()
                .replace('\\', "/");
            (r, p)
        })
        .collect();
    rel.sort();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for (name, path) in &rel {
        fnv(&mut h, name.as_bytes());
        fnv(&mut h, &[0]);
        fnv(&mut h, &std::fs::read(path).unwrap_or_default());
        fnv(&mut h, &[0]);
    }
    println!("cargo:rustc-env=SMCLAB_BUILD_ID={h:016x}");
}
