#!/usr/bin/env bash
# Every test of the project: the module graph (scripts/module-graph.mjs), formatting, clippy (warnings denied), native tests (core, CLI, app),
# the core's tests in headless Chromium (wasm-bindgen-test), then the web app's release build
# and its browser end-to-end tests in WebGPU and WebGL2 modes.
# Runs scripts/setup.sh first (idempotent). Build outputs go to $CARGO_TARGET_DIR, by default a
# cache outside the clone.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup.sh
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/smclab/target}"
export PATH="$PWD/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

step() { printf '\n\033[1;34m[test]\033[0m %s\n' "$*" >&2; }

step "module graph: no module cycle in any crate, no app file over 450 lines"
node scripts/module-graph.mjs --self-test
node scripts/module-graph.mjs

step "rustfmt"
cargo fmt --all --check

step "clippy (warnings denied)"
cargo clippy --workspace --all-targets --locked -- -D warnings

step "native tests"
cargo test --workspace --locked

step "core tests in headless Chromium (wasm32, wasm-bindgen-test)"
CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
CHROMEDRIVER=/usr/bin/chromedriver \
  cargo test --locked --target wasm32-unknown-unknown -p smclab-core

step "web app: trunk build --release, browser end-to-end tests (WebGPU and WebGL2)"
./scripts/test-web.sh

step "all tests passed"
