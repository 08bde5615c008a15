//! JSON text as the core reads it (scenario files, preset files, the CLI's and the app's
//! imports): one parser, so every reader treats odd input the same way.
//!
//! * A UTF-8 byte-order mark at the start is skipped (editors on Windows write one).
//! * A key given twice in one object is an error naming the key (dotted, as in PARAMETERS.md),
//!   as a repeated key of a share link is reported: serde_json keeps the last value silently.
//! * The parse can be spread over calls ([`Parsing::step`], a byte budget each): the app parses
//!   a 2 MB import over several frames so that none of them freezes the tab.
//!
//! Hand-written because no crate does all three: serde_json has neither a duplicate-key option
//! nor a resumable parse; actson (event-based, resumable) reads numbers and strings by its own
//! rules (integers as i64 only, its own escapes), not serde_json's. So this is only the
//! structure (objects, arrays, literals, an explicit stack instead of recursion), and every
//! string and number token is handed to serde_json: the result accepts what serde_json accepts
//! and gives the same `serde_json::Value` (tests/json.rs compares the two). Work is linear in
//! the text: one map look-up per key; a key's dotted path is written out only for the error.

use crate::value::ParamError;
use serde_json::{Map, Number, Value};

/// Containers that may be open at once, as serde_json's recursion limit allows (deeper input is
/// an error, not a stack overflow when the value is dropped or walked).
pub const MAX_DEPTH: usize = 127;

/// Parses a JSON text. A duplicate key is an error keyed by that key; anything else that is
/// not JSON is keyed `json`.
pub fn parse(text: &str) -> Result<Value, ParamError> {
    let mut p = Parsing::new(text);
    loop {
        if let Some(r) = p.step(usize::MAX) {
            return r;
        }
    }
}

/// A parse in progress over its own copy of the text.
pub struct Parsing {
    text: String,
    pos: usize,
    stack: Vec<Open>,
    expect: Expect,
    result: Option<Value>,
}

/// A container being read.
enum Open {
    /// An object and the key whose value is being read.
    Object(Map<String, Value>, Option<String>),
    Array(Vec<Value>),
}

/// What may come next.
#[derive(Clone, Copy, PartialEq)]
enum Expect {
    /// A value (the text's, or after `:` or an array's `,`).
    Value,
    /// A value or `]`, after `[`.
    ValueOrClose,
    /// A key or `}`, after `{`.
    KeyOrClose,
    /// A key, after an object's `,`.
    Key,
    /// `:` after a key.
    Colon,
    /// `,` or the container's end, after a value in it.
    CommaOrClose,
    /// Nothing but white space, after the text's value.
    End,
}

/// An error at a byte position, before it is told as a line and column.
struct At(usize, Fault);

enum Fault {
    /// Not JSON: what was expected.
    Syntax(String),
    /// A key given twice: its dotted path.
    Duplicate(String),
}

impl From<&str> for Fault {
    fn from(msg: &str) -> Fault {
        Fault::Syntax(msg.to_owned())
    }
}

impl Parsing {
    pub fn new(text: &str) -> Parsing {
        let text = text.strip_prefix('\u{FEFF}').unwrap_or(text);
        Parsing {
            text: text.to_owned(),
            pos: 0,
            stack: Vec::new(),
            expect: Expect::Value,
            result: None,
        }
    }

    /// Bytes read so far, and of the whole text.
    pub fn progress(&self) -> (usize, usize) {
        (self.pos, self.text.len())
    }

    /// Reads tokens until about `budget` bytes more are read (a string or number token is read
    /// whole); the value, or the error, once the text is read.
    pub fn step(&mut self, budget: usize) -> Option<Result<Value, ParamError>> {
        let stop = self.pos.saturating_add(budget.max(1));
        loop {
            match self.token() {
                Err(At(pos, fault)) => return Some(Err(self.error(pos, fault))),
                Ok(true) => return Some(Ok(self.result.take().unwrap_or(Value::Null))),
                Ok(false) if self.pos >= stop => return None,
                Ok(false) => {}
            }
        }
    }

    /// Reads one token; `true` at the end of the text.
    fn token(&mut self) -> Result<bool, At> {
        let bytes = self.text.as_bytes();
        while self.pos < bytes.len() && matches!(bytes[self.pos], b' ' | b'\n' | b'\t' | b'\r') {
            self.pos += 1;
        }
        let at = self.pos;
        let Some(&b) = bytes.get(at) else {
            return match (self.expect, self.stack.last()) {
                (Expect::End, _) => Ok(true),
                (_, None) => Err(At(at, "EOF while parsing a value".into())),
                (_, Some(Open::Object(..))) => Err(At(at, "EOF while parsing an object".into())),
                (_, Some(Open::Array(_))) => Err(At(at, "EOF while parsing a list".into())),
            };
        };
        match self.expect {
            Expect::End => Err(At(at, "trailing characters".into())),
            Expect::Colon if b == b':' => {
                self.pos += 1;
                self.expect = Expect::Value;
                Ok(false)
            }
            Expect::Colon => Err(At(at, "expected `:`".into())),
            Expect::KeyOrClose | Expect::Key if b == b'"' => {
                let key = self.string()?;
                let Some(Open::Object(map, pending)) = self.stack.last_mut() else {
                    unreachable!("a key is expected only in an object")
                };
                if map.contains_key(&key) {
                    return Err(At(at, Fault::Duplicate(self.dotted(&key))));
                }
                *pending = Some(key);
                self.expect = Expect::Colon;
                Ok(false)
            }
            Expect::KeyOrClose if b == b'}' => self.close(),
            Expect::Key if b == b'}' => Err(At(at, "trailing comma".into())),
            Expect::KeyOrClose | Expect::Key => Err(At(at, "key must be a string".into())),
            Expect::CommaOrClose => match (b, self.stack.last()) {
                (b',', Some(Open::Object(..))) => {
                    self.pos += 1;
                    self.expect = Expect::Key;
                    Ok(false)
                }
                (b',', _) => {
                    self.pos += 1;
                    self.expect = Expect::Value;
                    if self.peek() == Some(b']') {
                        return Err(At(self.pos, "trailing comma".into()));
                    }
                    Ok(false)
                }
                (b'}', Some(Open::Object(..))) | (b']', Some(Open::Array(_))) => self.close(),
                (_, Some(Open::Object(..))) => Err(At(at, "expected `,` or `}`".into())),
                _ => Err(At(at, "expected `,` or `]`".into())),
            },
            Expect::ValueOrClose if b == b']' => self.close(),
            Expect::Value | Expect::ValueOrClose => self.value(b),
        }
    }

    /// The next non-blank byte, not consumed.
    fn peek(&self) -> Option<u8> {
        self.text.as_bytes()[self.pos..]
            .iter()
            .copied()
            .find(|b| !matches!(b, b' ' | b'\n' | b'\t' | b'\r'))
    }

    /// A value starting with `b`: a container is opened, a leaf read whole.
    fn value(&mut self, b: u8) -> Result<bool, At> {
        let at = self.pos;
        let open = match b {
            b'{' => Some(Open::Object(Map::new(), None)),
            b'[' => Some(Open::Array(Vec::new())),
            _ => None,
        };
        if let Some(open) = open {
            if self.stack.len() >= MAX_DEPTH {
                return Err(At(at, "recursion limit exceeded".into()));
            }
            self.pos += 1;
            self.expect = match open {
                Open::Object(..) => Expect::KeyOrClose,
                Open::Array(_) => Expect::ValueOrClose,
            };
            self.stack.push(open);
            return Ok(false);
        }
        let v = match b {
            b'"' => Value::String(self.string()?),
            b'-' | b'0'..=b'9' => Value::Number(self.number()?),
            b't' => self.literal("true", Value::Bool(true))?,
            b'f' => self.literal("false", Value::Bool(false))?,
            b'n' => self.literal("null", Value::Null)?,
            _ => return Err(At(at, "expected value".into())),
        };
        self.put(v)
    }

    /// Ends the innermost container and puts it where it belongs.
    fn close(&mut self) -> Result<bool, At> {
        self.pos += 1;
        let v = match self.stack.pop() {
            Some(Open::Object(map, _)) => Value::Object(map),
            Some(Open::Array(items)) => Value::Array(items),
            None => unreachable!("a close is expected only in a container"),
        };
        self.put(v)
    }

    /// A value read: into its container, or the text's value.
    fn put(&mut self, v: Value) -> Result<bool, At> {
        match self.stack.last_mut() {
            None => {
                self.result = Some(v);
                self.expect = Expect::End;
            }
            Some(Open::Array(items)) => {
                items.push(v);
                self.expect = Expect::CommaOrClose;
            }
            Some(Open::Object(map, pending)) => {
                map.insert(pending.take().unwrap_or_default(), v);
                self.expect = Expect::CommaOrClose;
            }
        }
        Ok(false)
    }

    /// A string token, unescaped by serde_json (plain ones, the most, sliced directly).
    fn string(&mut self) -> Result<String, At> {
        let bytes = self.text.as_bytes();
        let start = self.pos;
        let mut plain = true;
        let mut i = start + 1;
        loop {
            match bytes.get(i) {
                None => return Err(At(i, "EOF while parsing a string".into())),
                Some(b'"') => break,
                Some(b'\\') => {
                    plain = false;
                    i += 2;
                }
                Some(&c) => {
                    plain &= c >= 0x20;
                    i += 1;
                }
            }
        }
        self.pos = i + 1;
        let token = &self.text[start..=i];
        if plain {
            return Ok(token[1..token.len() - 1].to_owned());
        }
        serde_json::from_str::<String>(token).map_err(|e| leaf_error(start, &e))
    }

    /// A number token, read by serde_json (which also rejects a malformed one).
    fn number(&mut self) -> Result<Number, At> {
        let bytes = self.text.as_bytes();
        let start = self.pos;
        let mut i = start;
        while i < bytes.len() && matches!(bytes[i], b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')
        {
            i += 1;
        }
        self.pos = i;
        self.text[start..i]
            .parse::<Number>()
            .map_err(|e| leaf_error(start, &e))
    }

    fn literal(&mut self, word: &str, v: Value) -> Result<Value, At> {
        let rest = &self.text.as_bytes()[self.pos..];
        let n = rest
            .iter()
            .zip(word.as_bytes())
            .take_while(|(a, b)| a == b)
            .count();
        if n == word.len() {
            self.pos += n;
            return Ok(v);
        }
        let msg = if n == rest.len() {
            "EOF while parsing a value"
        } else {
            "expected ident"
        };
        Err(At(self.pos + n, msg.into()))
    }

    /// The dotted path of `last` in the innermost object (items of an array are at the
    /// array's path; the text's own object adds nothing).
    fn dotted(&self, last: &str) -> String {
        let n = self.stack.len();
        let mut keys: Vec<&str> = self.stack[..n - 1]
            .iter()
            .filter_map(|o| match o {
                Open::Object(_, Some(k)) => Some(k.as_str()),
                _ => None,
            })
            .collect();
        keys.push(last);
        keys.join(".")
    }

    /// The error at a position; a duplicate key keyed by itself.
    fn error(&self, pos: usize, fault: Fault) -> ParamError {
        let before = &self.text.as_bytes()[..pos.min(self.text.len())];
        let line = 1 + before.iter().filter(|&&b| b == b'\n').count();
        let column = 1 + before.iter().rev().take_while(|&&b| b != b'\n').count();
        match fault {
            Fault::Duplicate(key) => ParamError::new(
                key,
                format!(
                    "given more than once in the JSON text (line {line}, column {column}); each key may appear once"
                ),
            ),
            Fault::Syntax(msg) => ParamError::new(
                "json",
                format!("malformed JSON: {msg} at line {line} column {column}"),
            ),
        }
    }
}

/// serde_json's error of a token starting at `start`, its message without its position.
fn leaf_error(start: usize, e: &serde_json::Error) -> At {
    let text = e.to_string();
    let msg = text.split(" at line ").next().unwrap_or(&text);
    At(start + e.column().saturating_sub(1), msg.into())
}
