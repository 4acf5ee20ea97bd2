#!/usr/bin/env bash
# WheelRail's test command (the README's, and what .ci/run runs): builds the FMU and runs every
# test, Rust (cargo test) and Python (fmpy through pytest).
#
# Needs Rust and Python 3.11 on a Debian machine; installs what else it needs: the Debian
# packages below (only when missing) and a local virtual environment .venv with the pinned
# tests/python/requirements.txt and examples/requirements.txt (scripts/venv.sh; re-installed
# only when those files change). Extra arguments go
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
deb_installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q 'ok installed'; }
deb_installed libtbb12 || missing+=(libtbb12)                   # ecospy's libecosc.so (test_importers.py)
deb_installed libclang-dev || missing+=(libclang-dev)           # bindgen in the fmi crate (tests/fmi_importer.rs)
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

# --- Python environment (.venv, shared with scripts/paper-case.sh) ---------------------------
# shellcheck source=scripts/venv.sh
source scripts/venv.sh

# --- build and test ------------------------------------------------------------------------
# Both suites run even when the first fails, so one run shows every failure; the script
# fails if either does (pytest's exit 5, "no tests collected", is a failure too).
cargo run --release -p fmu-build
cargo build --release --bin wheelrail   # the CLI the fmpy tests compare against
cargo_status=0
cargo test --release --workspace --no-fail-fast || cargo_status=$?
pytest_status=0
"$venv/bin/python" -m pytest tests/python -q "$@" || pytest_status=$?
if [ "$cargo_status" != 0 ] || [ "$pytest_status" != 0 ]; then
  echo "test.sh: FAILED (cargo test exit $cargo_status, pytest exit $pytest_status)" >&2
  exit 1
fi
echo "test.sh: all tests passed"
