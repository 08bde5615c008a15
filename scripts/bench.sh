#!/usr/bin/env bash
# Benchmarks (not tests: the machine is shared and noisy, so nothing here asserts a time).
#  1. cargo bench -p smclab-core: one 30 s paper run per controller and one model evaluation;
#  2. the whole `smclab run --preset paper --json` process, with hyperfine, on one thread per
#     controller (the default) and on a single thread.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$HOME/.cache/smclab/target}"
command -v hyperfine >/dev/null || { SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo; $SUDO apt-get install -y -q hyperfine; }
cargo bench -p smclab-core --bench simulate
cargo build --release -p smclab-cli
bin="$CARGO_TARGET_DIR/release/smclab"
hyperfine -N --warmup 5 --runs 50 \
  "$bin run --preset paper --json" \
  "$bin run --preset paper --json --jobs 1"
