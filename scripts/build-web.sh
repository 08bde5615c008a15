#!/usr/bin/env bash
# The web build: `trunk build --release --offline` into dist/ with the tools scripts/setup.sh
# pins (trunk, wasm-bindgen, binaryen 132's wasm-opt from npm), including trunk's post_build
# hook (scripts/pwa.mjs: manifest and service worker), then the size budget of the app's .wasm
# (and the size of the Web Worker's, crates/worker).
# Run by scripts/test-web.sh and by the GitHub Pages workflow (.github/workflows/pages.yml), so
# the published build is made exactly as the tested one. SKIP_BUILD=1 only checks dist/.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/smclab/target}"
export PATH="$PWD/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
if [ "${SKIP_BUILD:-0}" != "1" ]; then
  wasm-opt --version | grep -q "version 132" || { echo "wasm-opt on PATH is not binaryen 132: $(wasm-opt --version)" >&2; exit 1; }
  # trunk builds offline (Trunk.toml): the crates come first, from the registry (a no-op when
  # they are already there, e.g. after `cargo test`; needed on a fresh CI runner).
  cargo fetch --locked --target wasm32-unknown-unknown
  trunk build --release --offline
fi
for f in index.html sw.js manifest.webmanifest smclab-worker_loader.js smclab-worker.js smclab-worker_bg.wasm; do
  [ -f "dist/$f" ] || { echo "dist/$f missing: not a complete build" >&2; exit 1; }
done
# The app's .wasm (trunk names it smclab-app-<hash>_bg.wasm), not whichever sorts first: the
# worker's smclab-worker_bg.wasm is beside it.
shopt -s nullglob
apps=(dist/smclab-app-*_bg.wasm)
shopt -u nullglob
[ "${#apps[@]}" = 1 ] || { echo "expected one dist/smclab-app-*_bg.wasm, found ${#apps[@]}" >&2; exit 1; }
wasm=${apps[0]}
raw=$(stat -c %s "$wasm")
gz=$(gzip -9 -c "$wasm" | wc -c)
echo "web build: $wasm is $((raw / 1024)) KiB, $((gz / 1024)) KiB gzipped (budget 3072 KiB gzipped)"
wraw=$(stat -c %s dist/smclab-worker_bg.wasm)
wgz=$(gzip -9 -c dist/smclab-worker_bg.wasm | wc -c)
echo "web build: the worker's dist/smclab-worker_bg.wasm is $((wraw / 1024)) KiB, $((wgz / 1024)) KiB gzipped"
if [ "$gz" -gt $((3 * 1024 * 1024)) ]; then
  echo "the gzipped .wasm exceeds 3 MB" >&2
  exit 1
fi
