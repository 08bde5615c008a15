//! The copies under tests/reference/ must equal shared/spec/reference/ when it sits beside the
//! repository (native only: the browser has no file system).
#![cfg(not(target_arch = "wasm32"))]
#![allow(clippy::unwrap_used)]
#[test]
fn reference_copies_match_the_spec() {
    let here = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let spec = here.join("../../../shared/spec/reference");
    if !spec.is_dir() {
        eprintln!("skipped: {} not present", spec.display());
        return;
    }
    for name in ["dynamics.json", "paper-preset.json"] {
        let a = std::fs::read(spec.join(name)).unwrap();
        let b = std::fs::read(here.join("tests/reference").join(name)).unwrap();
        assert!(
            a == b,
            "tests/reference/{name} differs from shared/spec/reference/{name}: copy it again"
        );
    }
}
