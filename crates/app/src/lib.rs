//! # smclab-app
//!
//! The SMC Lab tuner: an eframe app (wgpu renderer: WebGPU in the browser, WebGL2 where there
//! is none, Vulkan/Metal/DX12/GL natively) that runs SMC, NFTSMC and FTSMC side by side on the
//! PUMA560 of `smclab-core`, with the arm, the paper's figures, a gain panel and the metrics.
//! All physics lives in the core; this crate only edits scenarios and draws runs.

pub mod action;
pub mod app;
pub mod arm_view;
pub mod colors;
pub mod controllers;
pub mod decimate;
pub mod export;
pub mod figures;
pub mod fonts;
pub mod format;
pub mod history;
pub mod hook;
pub mod lesson_link;
pub mod modified;
pub mod platform;
pub mod playback;
pub mod png;
pub mod polyline;
pub mod present;
pub mod probe;
pub mod qr;
pub mod recording;
pub mod reference;
pub mod runs;
pub mod session;
pub mod share;
pub mod storage;
pub mod sweep_link;
pub mod sweeps;
pub mod ui;
pub mod view_link;
pub mod widgets;

pub use app::TunerApp;

/// Depth-buffer bits requested from eframe (the 3D view draws with depth testing).
pub const DEPTH_BITS: u8 = smclab_arm3d::DEPTH_BUFFER_BITS;
