# shellcheck shell=bash
# Sourced by scripts/test.sh and scripts/paper-case.sh: makes the one local Python environment
# both use, .venv, with the pinned requirements of the tests (tests/python/requirements.txt) and
# of the examples (examples/requirements.txt) installed together, so the two commands always see
# the same packages. Re-installs only when either file changes (a stamp holds their digest).
#
# Needs Python 3 (python3.11 preferred); installs Debian's python3-venv when the venv module or
# ensurepip is missing. Sets `python` (the interpreter that made the venv) and `venv` (its path).
# Expects the working directory to be the repository root.

python=${python:-$(command -v python3.11 || command -v python3 || true)}
if [ -z "$python" ] || ! "$python" -c 'import venv, ensurepip' 2>/dev/null; then
  echo "venv.sh: installing python3 python3-venv"
  _sudo=""
  [ "$(id -u)" = 0 ] || _sudo=sudo
  $_sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $_sudo apt-get install -y -qq python3 python3-venv
  python=$(command -v python3.11 || command -v python3)
fi

venv=$PWD/.venv
_requirements=(tests/python/requirements.txt examples/requirements.txt)
_stamp=$venv/.requirements.sha256
_wanted=$(cat "${_requirements[@]}" | sha256sum | cut -d' ' -f1)
if ! "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
  rm -rf "$venv"
  "$python" -m venv "$venv"
fi
if [ "$(cat "$_stamp" 2>/dev/null || true)" != "$_wanted" ]; then
  echo "venv.sh: installing ${_requirements[*]} into .venv"
  "$venv/bin/python" -m pip install --disable-pip-version-check -q \
    $(printf -- '-r %s ' "${_requirements[@]}")
  echo "$_wanted" >"$_stamp"
fi
unset _requirements _stamp _wanted _sudo
