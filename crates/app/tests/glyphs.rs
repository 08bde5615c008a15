//! Every non-ASCII character the UI may show must be in the app's fonts (`fonts.rs`: egui's
//! Ubuntu-Light, then a DejaVu subset). In the browser a missing glyph is drawn as an empty box;
//! kittest panics on it, but only in the views a test draws. So every line of the app's, the
//! core's, the presets' and the lessons' sources is read instead.

mod common;
use smclab_app::format::drawable;

/// The files under `dir` named `*.ext`, recursively, sorted.
fn files_of(dir: &std::path::Path, ext: &str, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .expect("a source folder")
        .map(|e| e.expect("an entry").path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            files_of(&p, ext, out);
        } else if p.extension().is_some_and(|e| e == ext) {
            out.push(p);
        }
    }
}

#[test]
fn every_line_of_the_app_draws_in_its_fonts() {
    // Every source file of the app, not a list: a new view's text is checked without being
    // named here (comments and assertions aside). A character the proportional family lacks would be an empty box in the
    // browser; text with combining marks goes through `drawable` or the math family.
    let app = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    files_of(&app.join("src"), "rs", &mut files);
    assert!(files.len() > 80, "{} source files", files.len());
    // The core's text the app shows (parameter docs, messages, the theory's reasons), and the
    // presets' and lessons' titles and texts.
    files_of(&app.join("../core/src"), "rs", &mut files);
    files_of(&app.join("../../assets/presets"), "json", &mut files);
    files_of(&app.join("../../assets/lessons"), "json", &mut files);
    let mut found = Vec::new();
    for f in &files {
        let text = std::fs::read_to_string(f).expect("a source file");
        let lines: Vec<(usize, String)> = text
            .lines()
            .enumerate()
            .filter(|(_, l)| {
                !l.trim_start().starts_with("//")
                    && !l.contains(".replace(")
                    && !l.contains("assert")
            })
            .map(|(i, l)| (i + 1, drawable(l)))
            .collect();
        // One check per file; the lines of what it finds, for the message.
        let all: String = lines.iter().map(|(_, l)| l.as_str()).collect();
        for c in common::missing_app_glyphs(&all) {
            for (n, l) in lines.iter().filter(|(_, l)| l.contains(c)) {
                found.push(format!("{}:{n}: {c:?} in {l:?}", f.display()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "characters no font of the app has:\n{}",
        found.join("\n")
    );
}
