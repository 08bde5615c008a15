#!/usr/bin/env bash
# Builds the web tuner (`trunk build --release` into dist/) and runs the browser end-to-end
# tests of tests/e2e/: the Chromium suite in WebGPU and WebGL2 modes (Debian's Chromium driven
# by playwright-core), then the smoke suite in Firefox ESR and WebKitGTK under Xvfb
# (tests/e2e/engines.smoke.mjs). SMCLAB_MODES=webgpu or webgl2 runs one Chromium mode;
# SMCLAB_ENGINES=firefox or webkit one engine; SKIP_ENGINES=1 skips the Firefox/WebKit stage,
# SKIP_CHROMIUM=1 the Chromium one (for local runs: CI runs both); SKIP_BUILD=1 reuses dist/;
# SMCLAB_E2E="tests/e2e/limits.test.mjs" runs only the Chromium files named.
# The Chromium stage runs every tests/e2e/*.test.mjs: app, share, limits, and pwa (served under
# /smclab/, offline, updated; in the first mode of SMCLAB_MODES only, ≈ 20 s).
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/smclab/target}"
export PATH="$PWD/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
if [ ! -x node_modules/.bin/wasm-opt ] || ! command -v trunk >/dev/null \
   || { [ "${SKIP_ENGINES:-0}" != "1" ] && ! { command -v firefox-esr && command -v WebKitWebDriver && command -v Xvfb; } >/dev/null; }; then
  bash scripts/setup.sh
fi
# The release build (what the Pages workflow publishes) and the .wasm size budget.
bash scripts/build-web.sh
# tests/e2e/share.test.mjs compares the app with the CLI (found under $CARGO_TARGET_DIR).
cargo build --release --locked -p smclab-cli
if [ "${SKIP_CHROMIUM:-0}" != "1" ]; then
  t0=$SECONDS
  # shellcheck disable=SC2086 # SMCLAB_E2E: a list of test files (scripts/bench.sh runs one).
  node --test --test-concurrency=1 ${SMCLAB_E2E:-tests/e2e/*.test.mjs}
  echo "Chromium stage: $((SECONDS - t0)) s"
fi
if [ "${SKIP_ENGINES:-0}" != "1" ]; then
  t0=$SECONDS
  node --test --test-concurrency=1 tests/e2e/engines.smoke.mjs
  echo "Firefox/WebKit stage: $((SECONDS - t0)) s"
fi
