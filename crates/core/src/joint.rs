//! Per-joint values: the type, and its serde form — one number (all joints) or an array of
//! three. Used as `#[serde(with = "crate::joint")]` by every per-joint field.

use crate::NJ;
use serde::{de::Error, Deserialize, Deserializer, Serialize, Serializer};

/// A per-joint value.
pub type J3 = [f64; NJ];

#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrThree {
    One(f64),
    Three([f64; 3]),
}

pub fn serialize<S: Serializer>(v: &J3, s: S) -> Result<S::Ok, S::Error> {
    if v[0].to_bits() == v[1].to_bits() && v[1].to_bits() == v[2].to_bits() {
        v[0].serialize(s)
    } else {
        v.serialize(s)
    }
}

pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<J3, D::Error> {
    match OneOrThree::deserialize(d)
        .map_err(|_| D::Error::custom("expected a number or an array of three numbers"))?
    {
        OneOrThree::One(x) => Ok([x; 3]),
        OneOrThree::Three(v) => Ok(v),
    }
}
