# shellcheck shell=bash
# Sourced by scripts/test.sh and scripts/paper-case.sh: makes the one local Python environment
# both use, .venv, with pinned requirements. The caller may set the array `venv_requirements` to
# the files it needs (paper-case.sh: examples/requirements.txt only, so the main job does not
# install the test-only hosts); the default is both tests/python/requirements.txt and
# examples/requirements.txt.
#
# The stamp .venv/.requirements.sha256 lists the files installed so far with their digests. When
# a wanted file is new or has changed, pip installs it together with every file already
# installed, in one resolution, so the environment stays one consistent set (the versions the
# files share must agree; pip refuses them otherwise). Nothing is installed when all match.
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
if ! "$venv/bin/python" -c 'import sys' >/dev/null 2>&1; then
  rm -rf "$venv"
  "$python" -m venv "$venv"
fi
_stamp=$venv/.requirements.sha256
if declare -p venv_requirements >/dev/null 2>&1; then
  _wanted=("${venv_requirements[@]}")
else
  _wanted=(tests/python/requirements.txt examples/requirements.txt)
fi
_need=0
for _file in "${_wanted[@]}"; do
  grep -qxF "$(sha256sum "$_file")" "$_stamp" 2>/dev/null || _need=1
done
if [ "$_need" = 1 ]; then
  _all=("${_wanted[@]}")
  while read -r _ _file; do
    [ -f "$_file" ] && [[ " ${_all[*]} " != *" $_file "* ]] && _all+=("$_file")
  done < <(cat "$_stamp" 2>/dev/null || true)
  echo "venv.sh: installing ${_all[*]} into .venv"
  "$venv/bin/python" -m pip install --disable-pip-version-check -q $(printf -- '-r %s ' "${_all[@]}")
  sha256sum "${_all[@]}" >"$_stamp"
fi
unset _stamp _wanted _need _file _all _sudo
