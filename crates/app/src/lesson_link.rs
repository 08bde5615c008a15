//! The lesson bar's part of a link: `lesson=<name>&step=<k>` (k from 1), after the view's
//! `view.*` keys (`#v=1&preset=paper&…&lesson=paper-in-six-steps&step=3`). No UI: decoded
//! strictly, each bad entry named (an unknown lesson lists the shipped ones; a step outside the
//! lesson says how many it has; a step without a lesson is refused). The scenario of a link with
//! lesson keys is the link's own: the keys only say where the bar stands.

use smclab_core::lesson::{self, Lesson};
use smclab_core::params::{clip, ParamError};

/// A shipped lesson open at one of its steps.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonAt {
    /// The lesson's name (its file under `assets/lessons/`, without `.json`).
    pub name: String,
    /// The step shown, from 0.
    pub step: usize,
}

impl LessonAt {
    /// `lesson=<name>&step=<k>`.
    pub fn encode(&self) -> String {
        format!("lesson={}&step={}", self.name, self.step + 1)
    }

    /// The lesson itself (shipped, so it loads; `None` only for a name no longer shipped).
    pub fn lesson(&self) -> Option<Lesson> {
        lesson::get(&self.name).and_then(Result::ok)
    }
}

/// The names of the shipped lessons that load.
pub fn names() -> Vec<String> {
    lesson::all()
        .into_iter()
        .filter_map(Result::ok)
        .map(|l| l.name)
        .collect()
}

/// Decodes a link's `lesson` and `step` values (the last of each, as `share::decode` keeps
/// them); rejections go to `errs`. No `step`: the first step.
pub fn decode(
    lesson_value: Option<&str>,
    step_value: Option<&str>,
    errs: &mut Vec<ParamError>,
) -> Option<LessonAt> {
    let Some(name) = lesson_value else {
        if step_value.is_some() {
            errs.push(ParamError::new(
                "step",
                "a step without a lesson (add lesson=<name>); ignored",
            ));
        }
        return None;
    };
    let Some(Ok(l)) = lesson::get(name) else {
        errs.push(ParamError::new(
            "lesson",
            format!(
                "unknown lesson '{}' (one of: {})",
                clip(name),
                names().join(", ")
            ),
        ));
        return None;
    };
    let n = l.steps.len();
    let step = match step_value {
        None => 0,
        Some(v) => match v.trim().parse::<usize>() {
            Ok(k @ 1..) if k <= n => k - 1,
            _ => {
                errs.push(ParamError::new(
                    "step",
                    format!(
                        "'{}' is not a step of '{}' (1 to {n}): step 1 is shown",
                        clip(v),
                        l.name
                    ),
                ));
                0
            }
        },
    };
    Some(LessonAt { name: l.name, step })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lesson_and_its_step_round_trip_and_bad_ones_are_named() {
        let mut errs = Vec::new();
        let at = decode(Some("paper-in-six-steps"), Some("3"), &mut errs).expect("decoded");
        assert!(errs.is_empty(), "{errs:?}");
        assert_eq!(at.step, 2);
        assert_eq!(at.encode(), "lesson=paper-in-six-steps&step=3");
        assert_eq!(at.lesson().map(|l| l.steps.len()), Some(6));
        // No step: the first.
        assert_eq!(
            decode(Some("alpha"), None, &mut errs).map(|a| a.step),
            Some(0)
        );
        assert!(errs.is_empty());
        // An unknown lesson lists the shipped ones; a step outside the lesson says its range.
        assert_eq!(decode(Some("nope"), Some("1"), &mut errs), None);
        assert_eq!(errs[0].key, "lesson");
        assert!(
            errs[0].message.contains("paper-in-six-steps"),
            "{}",
            errs[0].message
        );
        let at = decode(Some("paper-in-six-steps"), Some("7"), &mut errs).expect("kept");
        assert_eq!(at.step, 0);
        assert!(errs[1].message.contains("1 to 6"), "{}", errs[1].message);
        for bad in ["0", "-1", "x", "2.5", ""] {
            let mut e = Vec::new();
            decode(Some("alpha"), Some(bad), &mut e);
            assert_eq!(e.len(), 1, "step '{bad}' refused");
        }
        let mut e = Vec::new();
        assert_eq!(decode(None, Some("2"), &mut e), None);
        assert_eq!(e[0].key, "step");
    }
}
