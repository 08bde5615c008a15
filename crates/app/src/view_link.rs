//! The view in a share link, separate from the scenario: which figures and joints the plots
//! show, log |e|, the focused figure, the time window, the playback time (when paused) and
//! whether a reference is pinned, as `view.*` keys after the scenario's
//! (`#v=1&preset=paper&ftsmc.alpha=0.75&view.figures=theta,e&view.t=12.3`). No UI: the app
//! reads its [`ViewState`] from the panels and applies a decoded one through
//! `Action::ApplyView`.
//!
//! The core's `share::decode` hands the `view.*` entries over untouched; [`decode`] here is as
//! strict as the scenario's: every entry that cannot be used is rejected by name (unknown view
//! key, bad figure name, joint not 1–3, a zoom window that is not `lo:hi` with finite lo < hi,
//! …; control characters escaped as the core does) and the rest applies. Only the keys that
//! differ from [`ViewState::default`] are written, so the default view adds nothing to a link.

use crate::figures::FigureId;
use crate::lesson_link::LessonAt;
use smclab_core::params::{clip, fmt_num, parse_number, ParamError};
use smclab_core::share::{self, percent_encode, VIEW_PREFIX};
use smclab_core::Scenario;

/// The view keys, without the prefix, in the order they are written.
pub const KEYS: [&str; 7] = ["figures", "joints", "log_e", "focus", "zoom", "t", "ref"];

/// What a link says about the view.
#[derive(Clone, Debug, PartialEq)]
pub struct ViewState {
    /// The figures shown, in [`FigureId::ALL`] order (by default the paper's,
    /// [`FigureId::PAPER`]).
    pub figures: Vec<FigureId>,
    /// The joints shown (at least one).
    pub joints: [bool; 3],
    /// Fig. 3 as log10 |e|.
    pub log_e: bool,
    /// One figure shown large.
    pub focus: Option<FigureId>,
    /// The visible time window (s); `None`: the whole run.
    pub zoom: Option<[f64; 2]>,
    /// The playback time (s) when paused; `None` while playing.
    pub t: Option<f64>,
    /// Whether a reference run is pinned.
    pub reference: bool,
    /// The lesson open in the lesson bar, and its step (`lesson=…&step=…`, `lesson_link`).
    pub lesson: Option<LessonAt>,
    /// The gain map of the sweep window (`sweep.*`, `sweep_link`).
    pub sweep: Option<smclab_core::sweep::Sweep>,
}

impl Default for ViewState {
    /// The view of a freshly opened tuner (the plots panel's and playback's defaults).
    fn default() -> Self {
        ViewState {
            figures: FigureId::PAPER.to_vec(),
            joints: [true, false, false],
            log_e: false,
            focus: None,
            zoom: None,
            t: None,
            reference: false,
            lesson: None,
            sweep: None,
        }
    }
}

/// A time as written in a link: to the millisecond (shorter links; the playback steps by 10 ms).
fn ms(t: f64) -> f64 {
    (t * 1e3).round() / 1e3
}

fn figure_names() -> String {
    FigureId::ALL.map(|f| f.figure().key()).join(", ")
}

fn parse_figure(name: &str) -> Option<FigureId> {
    FigureId::ALL
        .into_iter()
        .find(|f| f.figure().key().eq_ignore_ascii_case(name.trim()))
}

fn parse_flag(v: &str) -> Result<bool, String> {
    match v.trim() {
        "1" => Ok(true),
        "0" => Ok(false),
        other => Err(format!("expected 0 or 1, got '{}'", clip(other))),
    }
}

impl ViewState {
    /// The `view.*` entries that differ from the default, `&`-separated (empty for the
    /// default view).
    pub fn encode(&self) -> String {
        let d = ViewState::default();
        let mut out: Vec<(&str, String)> = Vec::new();
        if self.figures != d.figures {
            let names: Vec<&str> = self.figures.iter().map(|f| f.figure().key()).collect();
            let text = if names.is_empty() {
                "none".to_string()
            } else {
                names.join(",")
            };
            out.push(("figures", text));
        }
        if self.joints != d.joints {
            let js: Vec<String> = (0..3)
                .filter(|&j| self.joints[j])
                .map(|j| (j + 1).to_string())
                .collect();
            out.push(("joints", js.join(",")));
        }
        if self.log_e {
            out.push(("log_e", "1".into()));
        }
        if let Some(f) = self.focus {
            out.push(("focus", f.figure().key().into()));
        }
        if let Some([lo, hi]) = self.zoom {
            let (lo, hi) = (ms(lo), ms(hi));
            if lo.is_finite() && hi.is_finite() && lo < hi {
                out.push(("zoom", format!("{}:{}", fmt_num(lo), fmt_num(hi))));
            }
        }
        if let Some(t) = self.t.filter(|t| t.is_finite()) {
            out.push(("t", fmt_num(ms(t) + 0.0)));
        }
        if self.reference {
            out.push(("ref", "1".into()));
        }
        let mut entries: Vec<String> = out
            .iter()
            .map(|(k, v)| format!("{VIEW_PREFIX}{k}={}", percent_encode(v)))
            .collect();
        entries.extend(self.lesson.as_ref().map(LessonAt::encode));
        entries.extend(self.sweep.as_ref().map(crate::sweep_link::encode));
        entries.join("&")
    }
}

/// The fragment for a scenario and a view: the core's encoding, then the view's entries.
pub fn fragment(scn: &Scenario, view: &str) -> String {
    let mut out = share::encode(scn);
    if !view.is_empty() {
        out.push('&');
        out.push_str(view);
    }
    out
}

/// A full link: the page address (any fragment dropped), `#`, [`fragment`].
pub fn link(page_url: &str, scn: &Scenario, view: &str) -> String {
    let page = page_url.split('#').next().unwrap_or("");
    format!("{page}#{}", fragment(scn, view))
}

/// Decodes the `view.*` entries of a link (as `share::decode` returns them) for a run of
/// `t_end` seconds: the view and what was rejected, each naming its key. A rejected entry
/// leaves its part of the view at the default; a playback time outside [0, t_end] is clamped
/// and says so.
pub fn decode(entries: &[(String, String)], t_end: f64) -> (ViewState, Vec<ParamError>) {
    let mut v = ViewState::default();
    let mut errs = Vec::new();
    let (mut lesson, mut step) = (None, None);
    let (map, entries): (Vec<_>, Vec<_>) = entries
        .iter()
        .cloned()
        .partition(|(k, _)| crate::sweep_link::is_sweep_key(k));
    v.sweep = crate::sweep_link::decode(&map, &mut errs);
    for (key, value) in &entries {
        match key.as_str() {
            "lesson" => lesson = Some(value.as_str()),
            "step" => step = Some(value.as_str()),
            _ => {}
        }
        if share::LESSON_KEYS.contains(&key.as_str()) {
            continue;
        }
        let name = key.strip_prefix(VIEW_PREFIX).unwrap_or(key);
        let mut fail = |m: String| errs.push(ParamError::new(clip(key), m));
        match name {
            "figures" => {
                let mut figs = Vec::new();
                let mut bad = None;
                for part in value.split(',').map(str::trim).filter(|p| !p.is_empty()) {
                    if part.eq_ignore_ascii_case("none") {
                        continue;
                    }
                    match parse_figure(part) {
                        Some(f) if !figs.contains(&f) => figs.push(f),
                        Some(_) => {}
                        None => {
                            bad = Some(part);
                            break;
                        }
                    }
                }
                match bad {
                    Some(b) => fail(format!(
                        "unknown figure '{}' (one of: {}, or none)",
                        clip(b),
                        figure_names()
                    )),
                    None => {
                        figs.sort();
                        v.figures = figs;
                    }
                }
            }
            "joints" => {
                let mut js = [false; 3];
                let mut bad = None;
                for part in value.split(',').map(str::trim).filter(|p| !p.is_empty()) {
                    match part.parse::<usize>() {
                        Ok(j @ 1..=3) => js[j - 1] = true,
                        _ => {
                            bad = Some(part);
                            break;
                        }
                    }
                }
                match bad {
                    Some(b) => fail(format!("joint '{}' is not 1, 2 or 3", clip(b))),
                    None if !js.contains(&true) => {
                        fail("name at least one joint (1, 2 or 3)".into())
                    }
                    None => v.joints = js,
                }
            }
            "log_e" => match parse_flag(value) {
                Ok(b) => v.log_e = b,
                Err(e) => fail(e),
            },
            "ref" => match parse_flag(value) {
                Ok(b) => v.reference = b,
                Err(e) => fail(e),
            },
            "focus" => match parse_figure(value) {
                Some(f) => v.focus = Some(f),
                None => fail(format!(
                    "unknown figure '{}' (one of: {})",
                    clip(value),
                    figure_names()
                )),
            },
            "zoom" => {
                let window = value
                    .split_once(':')
                    .and_then(|(a, b)| Some((parse_number(a).ok()?, parse_number(b).ok()?)));
                match window {
                    Some((lo, hi)) if lo < hi => v.zoom = Some([lo, hi]),
                    Some((lo, hi)) => fail(format!(
                        "the window {}:{} is empty: expected lo:hi with lo < hi (s)",
                        fmt_num(lo),
                        fmt_num(hi)
                    )),
                    None => fail(format!(
                        "'{}' is not a window lo:hi of two finite times (s)",
                        clip(value)
                    )),
                }
            }
            "t" => match parse_number(value) {
                Ok(t) if (0.0..=t_end).contains(&t) => v.t = Some(t),
                Ok(t) => {
                    let c = t.clamp(0.0, t_end.max(0.0));
                    fail(format!(
                        "t = {} s is outside the run [0, {}] s: clamped to {} s",
                        fmt_num(t),
                        fmt_num(t_end),
                        fmt_num(c)
                    ));
                    v.t = Some(c);
                }
                Err(e) => fail(e),
            },
            _ => fail(format!(
                "unknown view key (one of: {})",
                KEYS.map(|k| format!("{VIEW_PREFIX}{k}")).join(", ")
            )),
        }
    }
    v.lesson = crate::lesson_link::decode(lesson, step, &mut errs);
    (v, errs)
}

/// A link decoded whole: the core's scenario and rejections, then the view's (the scenario's
/// horizon bounds the playback time).
pub fn decode_link(input: &str) -> (Scenario, Vec<ParamError>, ViewState) {
    let d = share::decode(input);
    let (view, errs) = decode(&d.view, d.scenario.t_end);
    let mut rejected = d.rejected;
    rejected.extend(errs);
    (d.scenario, rejected, view)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn entries(frag: &str) -> Vec<(String, String)> {
        share::decode(frag).view
    }

    fn keys(errs: &[ParamError]) -> Vec<&str> {
        errs.iter().map(|e| e.key.as_str()).collect()
    }

    #[test]
    fn the_default_view_writes_nothing() {
        assert_eq!(ViewState::default().encode(), "");
        let (v, errs) = decode(&[], 30.0);
        assert_eq!(v, ViewState::default());
        assert!(errs.is_empty());
    }

    #[test]
    fn every_field_round_trips() {
        let v = ViewState {
            figures: vec![FigureId::Theta, FigureId::E, FigureId::Tau],
            joints: [true, false, true],
            log_e: true,
            focus: Some(FigureId::Tau),
            zoom: Some([2.5, 7.5]),
            t: Some(12.3),
            reference: true,
            lesson: Some(LessonAt {
                name: "alpha".into(),
                step: 1,
            }),
            sweep: None,
        };
        let text = v.encode();
        assert_eq!(
            text,
            "view.figures=theta,e,tau&view.joints=1,3&view.log_e=1&view.focus=tau&view.zoom=2.5:7.5&view.t=12.3&view.ref=1&lesson=alpha&step=2"
        );
        let frag = fragment(&Scenario::paper(), &text);
        let (scn, errs, back) = decode_link(&frag);
        assert!(errs.is_empty(), "{errs:?}");
        assert_eq!(back, v);
        assert_eq!(scn, Scenario::paper());
        // No figure at all is a view too.
        let none = ViewState {
            figures: vec![],
            ..ViewState::default()
        };
        assert_eq!(none.encode(), "view.figures=none");
        assert_eq!(decode(&entries(&none.encode()), 30.0).0, none);
        // Times are written to the millisecond.
        let t = ViewState {
            t: Some(1.23456789),
            ..ViewState::default()
        };
        assert_eq!(t.encode(), "view.t=1.235");
    }

    #[test]
    fn each_bad_entry_is_rejected_by_name_and_the_rest_applies() {
        let (v, errs) = decode(
            &entries(
                "view.figures=theta,bode&view.joints=1,4&view.log_e=yes&view.focus=x\
                 &view.zoom=7:2&view.ref=2&view.colour=red&view.t=1",
            ),
            30.0,
        );
        assert_eq!(
            keys(&errs),
            [
                "view.figures",
                "view.joints",
                "view.log_e",
                "view.focus",
                "view.zoom",
                "view.ref",
                "view.colour"
            ],
            "{errs:?}"
        );
        let text: Vec<String> = errs.iter().map(|e| e.to_string()).collect();
        assert!(text[0].contains("unknown figure 'bode'"), "{}", text[0]);
        assert!(
            text[0].contains("phase, sv"),
            "the message lists every figure: {}",
            text[0]
        );
        assert!(
            text[1].contains("joint '4' is not 1, 2 or 3"),
            "{}",
            text[1]
        );
        assert!(text[2].contains("0 or 1"), "{}", text[2]);
        assert!(text[3].contains("unknown figure 'x'"), "{}", text[3]);
        assert!(text[4].contains("lo < hi"), "{}", text[4]);
        assert!(text[6].contains("unknown view key"), "{}", text[6]);
        // What was rejected stays at the default; the good entry applies.
        assert_eq!(
            v,
            ViewState {
                t: Some(1.0),
                ..ViewState::default()
            }
        );
        let (_, errs) = decode(&entries("view.joints=0,2"), 30.0);
        assert!(errs[0].message.contains("joint '0'"), "{errs:?}");
        let (v, errs) = decode(&entries("view.joints="), 30.0);
        assert!(errs[0].message.contains("at least one joint"), "{errs:?}");
        assert_eq!(v.joints, ViewState::default().joints);
        for bad in ["1:inf", "a:b", "5", "nan:3", "1:1"] {
            let (v, errs) = decode(&[("view.zoom".into(), bad.into())], 30.0);
            assert_eq!(keys(&errs), ["view.zoom"], "{bad}");
            assert_eq!(v.zoom, None, "{bad}");
        }
    }

    #[test]
    fn the_new_figures_decode_and_the_default_stays_the_papers() {
        assert_eq!(ViewState::default().figures, FigureId::PAPER);
        let (v, errs) = decode(&entries("view.figures=phase,sv&view.focus=phase"), 30.0);
        assert!(errs.is_empty(), "{errs:?}");
        assert_eq!(v.figures, [FigureId::Phase, FigureId::Sv]);
        assert_eq!(v.focus, Some(FigureId::Phase));
        assert_eq!(v.encode(), "view.figures=phase,sv&view.focus=phase");
        // Every figure: the paper's and the new ones, in their order whatever the link's.
        let (all, errs) = decode(&entries("view.figures=sv,theta,e,de,tau,s,phase"), 30.0);
        assert!(errs.is_empty(), "{errs:?}");
        assert_eq!(all.figures, FigureId::ALL);
        assert_eq!(all.encode(), "view.figures=theta,e,de,tau,s,phase,sv");
        let (paper, _) = decode(&entries("view.figures=theta,e,de,tau,s"), 30.0);
        assert_eq!(paper.encode(), "", "the paper's five are the default");
    }

    #[test]
    fn a_playback_time_outside_the_run_is_clamped_with_a_message() {
        let (v, errs) = decode(&[("view.t".into(), "45".into())], 30.0);
        assert_eq!(v.t, Some(30.0));
        assert!(errs[0].message.contains("clamped to 30"), "{errs:?}");
        let (v, errs) = decode(&[("view.t".into(), "-1".into())], 30.0);
        assert_eq!(v.t, Some(0.0));
        assert_eq!(keys(&errs), ["view.t"]);
        let (v, errs) = decode(&[("view.t".into(), "1e400".into())], 30.0);
        assert_eq!((v.t, keys(&errs)), (None, vec!["view.t"]));
    }

    #[test]
    fn control_characters_are_escaped_in_the_messages() {
        let (_, errs) = decode(&entries("view.x%1B%5B2J=1&view.figures=%07"), 30.0);
        let all: String = errs.iter().map(|e| e.to_string()).collect();
        assert!(!all.chars().any(char::is_control), "{all:?}");
        assert!(all.contains("\\u{1b}") && all.contains("\\u{7}"), "{all}");
    }
}
