#!/usr/bin/env bash
# WheelRail's test command (the README's, and what .ci/run runs): builds the FMU and runs every
# test, Rust (cargo test) and Python (fmpy through pytest).
#
# Needs Rust and Python 3.11 on a Debian machine; installs what else it needs: the Debian
# packages below (only when missing) and a local virtual environment .venv with the pinned
# tests/python/requirements.txt (re-installed only when that file changes). Extra arguments go
# to pytest, e.g. `scripts/test.sh -k slave`.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root=$PWD

# --- system packages, only if missing ------------------------------------------------------
python=$(command -v python3.11 || command -v python3 || true)
missing=()
command -v cc >/dev/null || missing+=(gcc)                      # the linker cargo uses
command -v nm >/dev/null || missing+=(binutils)                 # nm -D on the FMU's library
command -v ldd >/dev/null || missing+=(libc-bin)                # the library's dependencies
[ -n "$python" ] || missing+=(python3)
if [ -n "$python" ] && ! "$python" -c 'import venv, ensurepip' 2>/dev/null; then
  missing+=(python3-venv)
fi
if ((${#missing[@]})); then
  echo "test.sh: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
  python=$(command -v python3.11 || command -v python3)
fi

# --- Python environment --------------------------------------------------------------------
venv=$root/.venv
requirements=tests/python/requirements.txt
stamp=$venv/.requirements.sha256
wanted=$(sha256sum "$requirements" | cut -d' ' -f1)
if ! "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
  rm -rf "$venv"
  "$python" -m venv "$venv"
fi
if [ "$(cat "$stamp" 2>/dev/null || true)" != "$wanted" ]; then
  "$venv/bin/python" -m pip install --disable-pip-version-check -q -r "$requirements"
  echo "$wanted" >"$stamp"
fi

# --- build and test ------------------------------------------------------------------------
cargo run --release -p fmu-build
cargo test --release --workspace
cargo build --release --bin wheelrail   # the CLI the fmpy tests compare against (built by cargo test too)
"$venv/bin/python" -m pytest tests/python -q "$@"
