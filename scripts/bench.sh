#!/usr/bin/env bash
# Benchmarks (not tests: the machine is shared and noisy, so nothing here asserts a time).
#  1. cargo bench -p smclab-core: one 30 s paper run per controller, logging every column and
#     only what the metrics read (sim::Logging::Metrics), and one model evaluation;
#  2. the whole `smclab run --preset paper --json` process, with hyperfine, on one thread per
#     controller (the default) and on a single thread;
#  3. issue 9's sweep (64 × 64 FTSMC cells of 10 s: 4096 runs, on all cores) and auto-tune
#     (100 evaluations of 3 FTSMC gains over 10 s), with hyperfine, printing the load (uptime)
#     before each, since a shared machine's wall time says little without it;
#  4. issue 12's frame target in the browser (below);
#  5. issue 9's browser timings (the sweep's timing tests: tests/e2e/out/sweep-timings.json) and
#     where the browser's CPU goes meanwhile (scripts/browser-cpu.mjs: …/browser-cpu.json).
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
uptime
hyperfine -N --warmup 0 --runs 3 \
  "$bin sweep --x ftsmc.sigma1=10:100:64 --y ftsmc.sigma2=10:100:64 --set t_end=10 --set controllers=ftsmc --json"
uptime
hyperfine -N --warmup 1 --runs 5 \
  "$bin tune --free ftsmc.sigma1=5:200 --free ftsmc.sigma2=5:200 --free ftsmc.gamma1=0.2:5 --set t_end=10 --cost e=1,tv=0.1 --seed 1 --budget 100"
uptime
# 4. issue 12's frame target in the browser: the big-input tests with the ~100 ms bound on
#    every frame (the test suite itself only guards against a freeze, since a loaded machine
#    stretches any frame); the measured frames are printed as test diagnostics (`# webgpu: …`).
SMCLAB_FRAME_MS=100 SMCLAB_EDGE_FRAME_MS=100 SKIP_ENGINES=1 SMCLAB_E2E="tests/e2e/limits.test.mjs" \
  bash scripts/test-web.sh || echo "the 100 ms frame target was missed (see the diagnostics above)"
uptime
# 5. issue 9 in the browser (step 4 built dist/): the 32 × 32 map and the auto-tune, timed by the
#    app's hook, then the CPU of each kind of thread meanwhile.
export PATH="$PWD/node_modules/.bin:$PATH"
SMCLAB_BENCH=1 node --test --test-concurrency=1 --test-name-pattern=timing tests/e2e/sweep.test.mjs
node scripts/browser-cpu.mjs
uptime
