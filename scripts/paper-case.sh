#!/usr/bin/env bash
# WheelRail's main job (the README's Quick start, first command): the paper's Fig. 4 through the
# FMU. Builds target/fmu/WheelRail.fmu, makes or reuses the local .venv (scripts/venv.sh with the
# pinned examples/requirements.txt: fmpy, numpy, matplotlib, dask), then runs
# examples/paper_case.py, which simulates the paper case with fmpy on the discrete FE and the
# continuous analytical track, writes results/paper-case.csv and results/paper-case.png and
# prints the peak and minimum contact force of each model.
#
# It also builds WheelRail4.fmu and Vehicle.fmu and installs what examples/cosim.py needs
# (libcosimpy, ecospy and Debian's libtbb12 for ecos), so that every example runs after it.
#
# Needs Rust and Python 3 on a Debian machine; installs the Debian packages gcc (the linker cargo
# uses), libtbb12 and python3-venv only when they are missing. Extra arguments go to paper_case.py, e.g.
# `scripts/paper-case.sh --supports 200` (a longer FE track than the FMU's default 16 supports,
# which the absorbing end layers already make follow a long one; see the script's doc).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

missing=()
command -v cc >/dev/null || missing+=(gcc)
dpkg-query -W -f='${Status}' libtbb12 2>/dev/null | grep -q 'ok installed' || missing+=(libtbb12)  # ecospy (examples/cosim.py --host ecos)
if ((${#missing[@]})); then
  echo "paper-case.sh: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" = 0 ] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi

# The examples' pinned packages only (scripts/test.sh adds the tests' to the same .venv).
venv_requirements=(examples/requirements.txt)
# shellcheck source=scripts/venv.sh
source scripts/venv.sh

cargo run --release -q -p fmu-build
"$venv/bin/python" examples/paper_case.py "$@"
