# Publish the web app to GitHub Pages on every push to main: the same build as command 1
# (the pinned Trunk and the wasm-bindgen CLI of Cargo.lock, by scripts/install-deps.sh
# --serve), then dist/ as the Pages site. The bundle works under any sub-path, so no
# --public-url is needed. crates/downhole-app/tests/pages_workflow.rs checks that the build
# steps below are README.md's.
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
  cancel-in-progress: true

jobs:
  build:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/cache@v4
        with:
          path: ~/.cargo/bin
          key: cargo-bin-${{ hashFiles('scripts/lib.sh', 'Cargo.lock') }}
      - name: Install Trunk and wasm-bindgen
        run: bash scripts/install-deps.sh --serve
      - name: Build the web bundle
        run: trunk build --release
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
