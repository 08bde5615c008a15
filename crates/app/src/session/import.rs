//! Importing a file: a scenario (returned, to be loaded) or a presets / saved-work document
//! (its presets added to the user's, names made unique). Anything unusable goes to the banner.

use super::banner::Source;
use super::Session;
use crate::format::human_bytes;
use crate::platform::MAX_IMPORT_BYTES;
use crate::storage;
use smclab_core::params::ParamError;
use smclab_core::Scenario;

impl Session {
    /// A file's text: a scenario (returned, to be loaded) or a presets/saved-work document
    /// (presets added, all or none).
    pub fn import_text(&mut self, name: &str, text: &str, now: f64) -> Option<Scenario> {
        let refuse = |w: &mut Session, why: String| {
            w.notify(Source::Import, vec![ParamError::new(name, why.clone())]);
            w.set_status(format!("import of {name} failed: {why}"), true, now);
            None
        };
        if text.len() > MAX_IMPORT_BYTES {
            let why = format!(
                "{} is larger than the {} limit; not read",
                human_bytes(text.len()),
                human_bytes(MAX_IMPORT_BYTES)
            );
            return refuse(self, why);
        }
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let value: serde_json::Value = match serde_json::from_str(text) {
            Ok(v @ serde_json::Value::Object(_)) => v,
            Ok(_) => {
                return refuse(
                    self,
                    "not a JSON object of scenario keys or presets; nothing applied".into(),
                )
            }
            Err(e) => return refuse(self, format!("not valid JSON ({e}); nothing applied")),
        };
        if storage::is_document(&value) {
            match storage::parse_document(text) {
                Ok((saved, notes)) => {
                    let n = saved.presets.len();
                    match self.store.add_presets(saved.presets) {
                        Ok(_) => {
                            self.notify(Source::Import, notes);
                            self.set_status(
                                format!("imported {n} preset(s) from {name}"),
                                false,
                                now,
                            );
                        }
                        Err(e) => {
                            refuse(self, format!("{n} preset(s) not imported: {e}"));
                        }
                    }
                }
                Err(why) => {
                    refuse(self, format!("{why}; nothing imported"));
                }
            }
            None
        } else {
            let (scn, errs) = Scenario::from_json_lenient(text);
            self.notify(Source::Import, errs);
            self.set_status(format!("loaded {name}"), false, now);
            Some(scn)
        }
    }
}
