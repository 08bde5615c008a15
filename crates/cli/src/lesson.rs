//! `smclab lesson list` and `smclab lesson check [NAME|FILE.json]`: the shipped lessons
//! (`assets/lessons/`), or a lesson file being written, checked as the tests check them: every
//! step's scenario is valid (at load) and every claim holds (each step's scenario simulated).
//! A claim that does not hold is exit code 2, naming the lesson, the step and the claim.

use crate::fail::Fail;
use crate::output::outln;
use crate::read::{read_capped, MAX_FILE_BYTES};
use smclab_core::lesson::claim::evaluate;
use smclab_core::lesson::{self, files::FILES, Lesson, LessonError};
use std::path::Path;

pub fn cmd_list() -> String {
    let mut out = String::new();
    for l in lesson::all() {
        match l {
            Ok(l) => outln!(
                out,
                "{:<20} {} ({} steps)\n{:<20} {}\n",
                l.name,
                l.title,
                l.steps.len(),
                "",
                l.summary
            ),
            Err(e) => outln!(out, "{:<20} broken: {}\n", e[0].lesson, e[0]),
        }
    }
    out
}

/// A lesson file's path (anything naming a `.json` file or a directory), not a shipped name.
fn is_path(arg: &str) -> bool {
    arg.ends_with(".json") || arg.contains('/') || arg.contains(std::path::MAIN_SEPARATOR)
}

fn load(arg: &str) -> Result<Lesson, Fail> {
    let decoded = if is_path(arg) {
        let path = Path::new(arg);
        let text = read_capped(path, MAX_FILE_BYTES).map_err(Fail::bad)?;
        let name = path.file_stem().map_or(arg.into(), |s| s.to_string_lossy());
        Lesson::from_json(&name, &text)
    } else {
        lesson::get(arg).ok_or_else(|| {
            let names: Vec<&str> = FILES.iter().map(|(n, _)| *n).collect();
            Fail::bad(format!(
                "unknown lesson '{}' (one of: {}; or a FILE.json)",
                smclab_core::params::clip(arg),
                names.join(", ")
            ))
        })?
    };
    decoded.map_err(|errs| {
        Fail::bad(
            errs.iter()
                .map(LessonError::to_string)
                .collect::<Vec<_>>()
                .join("\n"),
        )
    })
}

pub fn cmd_check(name: Option<&str>) -> Result<String, Fail> {
    let lessons: Vec<Lesson> = match name {
        Some(n) => vec![load(n)?],
        None => FILES
            .iter()
            .map(|(n, _)| load(n))
            .collect::<Result<_, _>>()?,
    };
    let mut out = String::new();
    let mut failed = Vec::new();
    let (mut steps, mut claims) = (0, 0);
    for l in &lessons {
        outln!(out, "{} — {}", l.name, l.title);
        for (i, s) in l.steps.iter().enumerate() {
            steps += 1;
            let mut outcomes: Vec<(&str, _)> = evaluate(&s.checks, &s.scenario)
                .into_iter()
                .map(|o| ("", o))
                .collect();
            if let Some(t) = &s.try_this {
                outcomes.extend(
                    evaluate(&t.checks, &t.scenario)
                        .into_iter()
                        .map(|o| ("after the change: ", o)),
                );
            }
            outln!(
                out,
                "  step {} · {}: scenario valid, {} claims",
                i + 1,
                s.title,
                outcomes.len()
            );
            for (when, o) in outcomes {
                claims += 1;
                let mark = if o.holds { "ok    " } else { "FAILED" };
                outln!(out, "    {mark} {when}{} ({})", o.claim, o.detail);
                if !o.holds {
                    failed.push(format!(
                        "lesson '{}', step {} ({}): {when}claim '{}' does not hold: {}",
                        l.name,
                        i + 1,
                        s.title,
                        o.claim,
                        o.detail
                    ));
                }
            }
        }
    }
    if failed.is_empty() {
        outln!(
            out,
            "{} lessons, {steps} steps, {claims} claims: all hold",
            lessons.len()
        );
        Ok(out)
    } else {
        Err(Fail::bad(failed.join("\n")))
    }
}
