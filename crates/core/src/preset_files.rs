//! The built-in preset files (`assets/presets/*.json`, compiled in so the core stays free of
//! I/O), by name, in display order. Only data: `presets` reads them, and
//! `scenario` checks a `preset` key's name against this list.

/// The preset files, in display order. `paper` must come first.
pub const FILES: &[(&str, &str)] = &[
    ("paper", include_str!("../../../assets/presets/paper.json")),
    (
        "chattering",
        include_str!("../../../assets/presets/chattering.json"),
    ),
    (
        "large-initial-error",
        include_str!("../../../assets/presets/large-initial-error.json"),
    ),
    (
        "inertia-error-30",
        include_str!("../../../assets/presets/inertia-error-30.json"),
    ),
    (
        "fast-trajectory",
        include_str!("../../../assets/presets/fast-trajectory.json"),
    ),
    (
        "alpha-below-half",
        include_str!("../../../assets/presets/alpha-below-half.json"),
    ),
    (
        "alpha-near-one",
        include_str!("../../../assets/presets/alpha-near-one.json"),
    ),
    (
        "eq23-violated",
        include_str!("../../../assets/presets/eq23-violated.json"),
    ),
    (
        "torque-limit-40",
        include_str!("../../../assets/presets/torque-limit-40.json"),
    ),
    (
        "torque-rate-limit-1000",
        include_str!("../../../assets/presets/torque-rate-limit-1000.json"),
    ),
    (
        "digital-10ms",
        include_str!("../../../assets/presets/digital-10ms.json"),
    ),
    (
        "sensor-noise",
        include_str!("../../../assets/presets/sensor-noise.json"),
    ),
    (
        "boundary-layer",
        include_str!("../../../assets/presets/boundary-layer.json"),
    ),
];

/// Is `name` one of the built-in presets?
pub fn exists(name: &str) -> bool {
    FILES.iter().any(|(n, _)| *n == name)
}

/// The names, comma-separated (for messages).
pub fn names_text() -> String {
    FILES.iter().map(|(n, _)| *n).collect::<Vec<_>>().join(", ")
}
