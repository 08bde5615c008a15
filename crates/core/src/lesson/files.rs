//! The shipped lesson files (`assets/lessons/*.json`, compiled in so the core stays free of
//! I/O), by name, in display order. Only data: the parent module decodes them.

/// The lesson files: (name, JSON text).
pub const FILES: &[(&str, &str)] = &[
    (
        "paper-in-six-steps",
        include_str!("../../../../assets/lessons/paper-in-six-steps.json"),
    ),
    (
        "tuning-sigma",
        include_str!("../../../../assets/lessons/tuning-sigma.json"),
    ),
    (
        "alpha",
        include_str!("../../../../assets/lessons/alpha.json"),
    ),
    (
        "beyond-the-paper",
        include_str!("../../../../assets/lessons/beyond-the-paper.json"),
    ),
];
