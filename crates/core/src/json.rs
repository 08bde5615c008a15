//! JSON text as the core reads it (scenario files, preset files, the CLI's and the app's
//! imports): one function, so every reader treats odd input the same way.

use crate::params::ParamError;

/// Parses a JSON text. Errors are keyed `json`.
pub fn parse(text: &str) -> Result<serde_json::Value, ParamError> {
    serde_json::from_str(text).map_err(|e| ParamError::new("json", format!("malformed JSON: {e}")))
}
