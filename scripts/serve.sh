#!/usr/bin/env bash
# Builds the web tuner and serves it on http://127.0.0.1:8080 (offline; Ctrl-C stops).
# PORT=… overrides the port.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export PATH="$PWD/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
# The same build cache as scripts/test.sh (outside the clone).
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/smclab/target}"
PORT="${PORT:-8080}"
echo "SMC Lab: building, then serving at http://127.0.0.1:${PORT}/ (first build takes several minutes)"
exec trunk serve --release --offline --address 127.0.0.1 --port "$PORT" --open false
