#!/usr/bin/env bash
# Installs what a fresh machine lacks to build and test the project; fast when all is present.
# Idempotent: every step checks first.
set -euo pipefail
cd "$(dirname "$0")/.."

log() { printf '[setup] %s\n' "$*" >&2; }

# The Rust toolchain comes with the machine (rustup); add the wasm target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding the wasm32-unknown-unknown target"
  rustup target add wasm32-unknown-unknown
fi

# rustfmt and clippy for the lint step of scripts/test.sh.
for component in rustfmt clippy; do
  if ! rustup component list --installed | grep -q "^$component"; then
    log "adding the $component component"
    rustup component add "$component"
  fi
done

# wasm-bindgen-cli must be exactly the wasm-bindgen version in Cargo.lock.
if [ ! -f Cargo.lock ]; then cargo generate-lockfile; fi
WB_VERSION=$(awk '/^name = "wasm-bindgen"$/ {getline; gsub(/version = |"/, ""); print; exit}' Cargo.lock)
if [ "$(wasm-bindgen --version 2>/dev/null | awk '{print $2}')" != "$WB_VERSION" ]; then
  log "installing wasm-bindgen-cli $WB_VERSION (several minutes)"
  cargo install wasm-bindgen-cli --version "$WB_VERSION" --force
fi

WASM_PACK_VERSION=0.15.1
if ! command -v wasm-pack >/dev/null 2>&1; then
  log "installing wasm-pack (a few minutes)"
  cargo install --locked wasm-pack --version "$WASM_PACK_VERSION" || cargo install --locked wasm-pack
fi

if ! command -v node >/dev/null 2>&1; then
  log "installing Node.js"
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q nodejs npm
fi

# npm packages: binaryen (wasm-opt for the demo build), playwright-core (browser tests),
# typescript (the package's types checked).
if [ ! -x node_modules/.bin/wasm-opt ] || [ ! -d node_modules/playwright-core ] || [ ! -x node_modules/.bin/tsc ]; then
  log "installing npm packages"
  npm ci --no-audit --no-fund
fi

if [ "${GOSELO_BROWSER_TESTS:-1}" = 1 ] && ! command -v chromium >/dev/null 2>&1; then
  log "installing Debian's chromium (browser tests)"
  apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium chromium-driver
fi
log "ready"
