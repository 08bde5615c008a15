#!/usr/bin/env bash
# One-time set-up for a fresh Debian machine with rustup, cargo, Node/npm and apt.
# Idempotent: every step checks first and skips what is already there.
# Pinned tool versions live here and nowhere else.
# `--build-only`: only what the web build needs (no browsers): the GitHub Pages workflow.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_ONLY=0
[ "${1:-}" = "--build-only" ] && BUILD_ONLY=1
# What `cargo install` put in cargo's bin folder counts as installed even when the caller's
# PATH lacks that folder (a shell opened before rustup's install): otherwise each run would
# build trunk and wasm-bindgen-cli again.
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

TRUNK_VERSION=0.21.14
# Must equal the wasm-bindgen version in Cargo.lock (checked below).
WASM_BINDGEN_VERSION=0.2.130

log() { printf '\033[1;34m[setup]\033[0m %s\n' "$*" >&2; }

# apt-get install (as root, or through sudo), after one `apt-get update` per set-up run.
APT_UPDATED=0
apt_install() {
  local sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
  if [ "$APT_UPDATED" = 0 ]; then $sudo apt-get update -q; APT_UPDATED=1; fi
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q "$@"
}

# 1. Rust target for the browser build and the core's wasm tests.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding rustup target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

# 2. Chromium + ChromeDriver from Debian (never a downloaded browser), and Mesa's software
#    Vulkan driver (lavapipe) for the 3D view's offscreen GPU test.
if [ "$BUILD_ONLY" = 0 ] && { ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null \
   || ! dpkg -s mesa-vulkan-drivers >/dev/null 2>&1; }; then
  log "installing chromium, chromium-driver and mesa-vulkan-drivers from apt"
  apt_install chromium chromium-driver mesa-vulkan-drivers
fi

# 2b. Firefox ESR, WebKitGTK's WebDriver (with its MiniBrowser) and Xvfb for the smoke suite
#     in the other engines (tests/e2e/engines.smoke.mjs): about 140 MB, half a minute.
if [ "$BUILD_ONLY" = 0 ] && { ! command -v firefox-esr >/dev/null || ! command -v WebKitWebDriver >/dev/null || ! command -v Xvfb >/dev/null; }; then
  log "installing firefox-esr, webkit2gtk-driver and xvfb from apt"
  apt_install --no-install-recommends firefox-esr webkit2gtk-driver xvfb
fi

# 3. wasm-bindgen-cli (wasm-bindgen, wasm-bindgen-test-runner) at the Cargo.lock version.
lock_ver=$(awk '/^name = "wasm-bindgen"$/{getline; gsub(/version = |"/,""); print; exit}' Cargo.lock 2>/dev/null || true)
if [ -n "$lock_ver" ] && [ "$lock_ver" != "$WASM_BINDGEN_VERSION" ]; then
  echo "scripts/setup.sh pins wasm-bindgen-cli $WASM_BINDGEN_VERSION but Cargo.lock has $lock_ver" >&2
  exit 1
fi
if ! wasm-bindgen --version 2>/dev/null | grep -q " $WASM_BINDGEN_VERSION\$"; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION"
  # --locked fails here when a crate of its lock file is missing from the registry mirror.
  cargo install wasm-bindgen-cli --version "$WASM_BINDGEN_VERSION" --force
fi

# 4. trunk (builds offline with the pinned tools on PATH).
if ! trunk --version 2>/dev/null | grep -q " $TRUNK_VERSION\$"; then
  log "installing trunk $TRUNK_VERSION (about 9 minutes on 2 cores)"
  cargo install trunk --version "$TRUNK_VERSION" --locked --force
fi

# 5. npm packages: playwright-core (drives Debian's chromium) and binaryen 132 (wasm-opt).
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] \
   || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  log "installing npm packages (playwright-core, binaryen)"
  npm ci --no-audit --no-fund --loglevel=error
fi
log "set-up complete"
