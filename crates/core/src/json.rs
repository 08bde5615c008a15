//! JSON text as the core reads it (scenario files, preset files, the CLI's and the app's
//! imports): one function, so every reader treats odd input the same way.
//!
//! * A UTF-8 byte-order mark at the start is skipped (editors on Windows write one).
//! * A key given twice in one object is an error naming the key (dotted, as in PARAMETERS.md),
//!   as a repeated key of a share link is reported: serde_json keeps the last value silently.
//!
//! The duplicate check is a small hand-written serde visitor that builds the same
//! `serde_json::Value` serde_json would (serde_json has no option for it). Work is linear in the
//! text: one map insertion per key.

use crate::value::ParamError;
use serde::de::{DeserializeSeed, Deserializer, Error as _, MapAccess, SeqAccess, Visitor};
use serde_json::{Map, Number, Value};
use std::cell::RefCell;
use std::fmt;

/// Parses a JSON text. A duplicate key is an error keyed by that key; anything else that is
/// not JSON is keyed `json`.
pub fn parse(text: &str) -> Result<Value, ParamError> {
    let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
    let duplicate = RefCell::new(None);
    let mut de = serde_json::Deserializer::from_str(text);
    let seed = Node {
        path: "",
        duplicate: &duplicate,
    };
    let parsed = seed.deserialize(&mut de).and_then(|v| de.end().map(|()| v));
    parsed.map_err(|e| match duplicate.into_inner() {
        Some(key) => ParamError::new(
            key,
            format!(
                "given more than once in the JSON text (line {}, column {}); each key may appear once",
                e.line(),
                e.column()
            ),
        ),
        None => ParamError::new("json", format!("malformed JSON: {e}")),
    })
}

/// One JSON value at a dotted path; records the first duplicate key it meets.
#[derive(Clone, Copy)]
struct Node<'a> {
    path: &'a str,
    duplicate: &'a RefCell<Option<String>>,
}

/// `Node` with an owned path (the seed of an object's member).
struct Member<'a> {
    path: String,
    duplicate: &'a RefCell<Option<String>>,
}

impl<'de> DeserializeSeed<'de> for Member<'_> {
    type Value = Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        Node {
            path: &self.path,
            duplicate: self.duplicate,
        }
        .deserialize(d)
    }
}

impl<'de> DeserializeSeed<'de> for Node<'_> {
    type Value = Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Value, D::Error> {
        d.deserialize_any(self)
    }
}

impl<'de> Visitor<'de> for Node<'_> {
    type Value = Value;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("any JSON value")
    }

    fn visit_bool<E>(self, v: bool) -> Result<Value, E> {
        Ok(Value::Bool(v))
    }
    fn visit_i64<E>(self, v: i64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }
    fn visit_u64<E>(self, v: u64) -> Result<Value, E> {
        Ok(Value::Number(v.into()))
    }
    fn visit_f64<E>(self, v: f64) -> Result<Value, E> {
        Ok(Number::from_f64(v).map_or(Value::Null, Value::Number))
    }
    fn visit_str<E>(self, v: &str) -> Result<Value, E> {
        Ok(Value::String(v.to_owned()))
    }
    fn visit_string<E>(self, v: String) -> Result<Value, E> {
        Ok(Value::String(v))
    }
    fn visit_unit<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }
    fn visit_none<E>(self) -> Result<Value, E> {
        Ok(Value::Null)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Value, A::Error> {
        let mut out = Vec::new();
        // Items of an array keep the array's path (a key inside is named through it).
        while let Some(v) = seq.next_element_seed(self)? {
            out.push(v);
        }
        Ok(Value::Array(out))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Value, A::Error> {
        let mut out = Map::new();
        while let Some(key) = map.next_key::<String>()? {
            let path = if self.path.is_empty() {
                key.clone()
            } else {
                format!("{}.{key}", self.path)
            };
            if out.contains_key(&key) {
                *self.duplicate.borrow_mut() = Some(path);
                return Err(A::Error::custom("duplicate key"));
            }
            let v = map.next_value_seed(Member {
                path,
                duplicate: self.duplicate,
            })?;
            out.insert(key, v);
        }
        Ok(Value::Object(out))
    }
}
