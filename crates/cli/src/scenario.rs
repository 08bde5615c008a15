//! The scenario the options describe: a base (`--preset`, `--url` or `--set preset=NAME`, at
//! most one; the paper preset when none), then every `--scenario` file in order, then the other
//! `--set` keys in order, then `--controller`; the result is validated.

use crate::args::ScenarioArgs;
use crate::fail::Fail;
use crate::read::{read_capped, MAX_FILE_BYTES};
use smclab_core::params::ParamError;
use smclab_core::{presets, Scenario};
use std::path::Path;

pub fn scenario(a: &ScenarioArgs) -> Result<Scenario, Fail> {
    let mut scn = base(a)?;
    for f in &a.files {
        apply_file(&mut scn, f)?;
    }
    let mut errs = Vec::new();
    for (k, v) in a.sets.iter().filter(|(k, _)| k != "preset") {
        if let Err(e) = scn.set(k, v) {
            errs.push(e);
        }
    }
    if !errs.is_empty() {
        return Err(Fail::params("", errs));
    }
    if !a.controllers.is_empty() {
        scn.set("controllers", &a.controllers.join(","))
            .map_err(|e| Fail::bad(format!("--controller: {}", e.message)))?;
    }
    scn.validate().map_err(|e| Fail::params("", e))?;
    Ok(scn)
}

/// The one base the options name, or the paper preset.
fn base(a: &ScenarioArgs) -> Result<Scenario, Fail> {
    let mut named: Vec<String> = Vec::new();
    if a.preset.is_some() {
        named.push("--preset".into());
    }
    if a.url.is_some() {
        named.push("--url".into());
    }
    for (_, v) in a.sets.iter().filter(|(k, _)| k == "preset") {
        named.push(format!("--set preset={}", v.trim()));
    }
    if named.len() > 1 {
        return Err(Fail::bad(format!(
            "{} both choose the base: give one",
            named.join(" and ")
        )));
    }
    if let Some(link) = &a.url {
        return from_link(link);
    }
    let name = a.preset.as_deref().map(|n| ("--preset", n)).or_else(|| {
        a.sets
            .iter()
            .find(|(k, _)| k == "preset")
            .map(|(_, v)| ("preset", v.trim()))
    });
    match name {
        None => Ok(Scenario::paper()),
        Some((flag, name)) => presets::get(name).map(|p| p.scenario()).ok_or_else(|| {
            Fail::bad(format!(
                "{flag}: unknown preset '{name}' (one of: {})",
                presets::names().join(", ")
            ))
        }),
    }
}

/// The fragment of a link, by the rule `smclab_core::share::decode` reads it: after the first
/// `#`; an address without one has none; text without `://` is a bare fragment.
fn fragment(link: &str) -> &str {
    match link.find('#') {
        Some(i) => &link[i + 1..],
        None if link.contains("://") => "",
        None => link,
    }
}

fn from_link(link: &str) -> Result<Scenario, Fail> {
    if fragment(link).split('&').all(|e| e.trim().is_empty()) {
        let shown: String = link.chars().take(80).collect();
        let more = if shown.len() < link.len() { "…" } else { "" };
        return Err(Fail::bad(format!(
            "--url '{shown}{more}': the link carries no scenario (nothing after '#'); \
a link looks like http://127.0.0.1:8080/#v=1&preset=paper (leave --url out to run the paper preset)"
        )));
    }
    let d = smclab_core::share::decode(link);
    if !d.rejected.is_empty() {
        return Err(Fail::params(
            "--url: the link was not used as given:",
            d.rejected,
        ));
    }
    if let Some(note) = view_note(&d.view) {
        eprintln!("{note}");
    }
    Ok(d.scenario)
}

/// The one note for the tuner's view keys of a link (figures, joints, zoom, playback time, …):
/// they do not change a run, so they are named and ignored; `None` when there are none.
fn view_note(view: &[(String, String)]) -> Option<String> {
    const SHOWN: usize = 8;
    if view.is_empty() {
        return None;
    }
    let mut names: Vec<String> = view
        .iter()
        .take(SHOWN)
        .map(|(k, _)| smclab_core::params::escape_controls(smclab_core::params::clip(k)))
        .collect();
    if view.len() > SHOWN {
        names.push(format!("{} more", view.len() - SHOWN));
    }
    Some(format!(
        "smclab: note: --url: the tuner's view keys do not change the runs and are ignored: {}",
        names.join(", ")
    ))
}

/// Applies one `--scenario` file: read with the size cap, a JSON object, every key valid.
fn apply_file(scn: &mut Scenario, f: &str) -> Result<(), Fail> {
    let text = read_capped(Path::new(f), MAX_FILE_BYTES)
        .map_err(|e| Fail::bad(format!("--scenario {f}: {e}")))?;
    // The core's reader: a UTF-8 BOM is skipped, a key given twice is an error naming it.
    let value =
        smclab_core::json::parse(&text).map_err(|e| Fail::bad(format!("--scenario {f}: {e}")))?;
    if !value.is_object() {
        return Err(Fail::bad(format!(
            "--scenario {f}: expected a JSON object of keys and values"
        )));
    }
    let mut errs: Vec<ParamError> = Vec::new();
    scn.apply_json_value(&value, &mut errs);
    if !errs.is_empty() {
        return Err(Fail::params(format!("--scenario {f}:"), errs));
    }
    Ok(())
}
