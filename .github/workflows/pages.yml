# Publishes the web tuner on GitHub Pages (https://<owner>.github.io/<repo>/, a sub-path: the
# build's URLs are all relative, see tests/e2e/pwa.test.mjs). Enable it once under Settings →
# Pages → Source: "GitHub Actions". It builds with the project's own scripts, the same commands
# as a local `./scripts/test.sh` runs: scripts/setup.sh pins trunk, wasm-bindgen-cli and
# binaryen (and adds the wasm32 target), scripts/build-web.sh runs `trunk build --release`
# with its post_build hook (manifest and service worker) and checks the size budget.
name: Pages

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    env:
      CARGO_TARGET_DIR: ${{ github.workspace }}/target
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-node@v4
        with:
          node-version: 20
      - name: Rust (the rust-version of Cargo.toml or newer) with the wasm32 target
        run: |
          rustup toolchain install stable --profile minimal
          rustup target add wasm32-unknown-unknown
      # trunk takes ~9 minutes to build from source: keep the installed tools between runs.
      - uses: actions/cache@v4
        with:
          path: |
            ~/.cargo/bin/trunk
            ~/.cargo/bin/wasm-bindgen
            ~/.cargo/bin/wasm-bindgen-test-runner
            ~/.cargo/registry
            target
          key: smclab-${{ runner.os }}-${{ hashFiles('Cargo.lock', 'scripts/setup.sh') }}
          restore-keys: smclab-${{ runner.os }}-
      - name: Pinned tools (scripts/setup.sh, without the test browsers)
        run: bash scripts/setup.sh --build-only
      - name: Release build (scripts/build-web.sh)
        run: bash scripts/build-web.sh
      - uses: actions/configure-pages@v5
      - uses: actions/upload-pages-artifact@v3
        with:
          path: dist

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
