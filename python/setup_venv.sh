#!/usr/bin/env bash
# Creates the virtual environment .venv (Debian's python3 with --system-site-packages, so numpy,
# pytest and matplotlib come from Debian) and installs the thmc Python package into it with
#   pip install --no-build-isolation --no-deps --no-index .
# (offline: the build uses Debian's setuptools and pybind11). Idempotent: when no input of the
# build changed since the last successful install, it returns at once. A build error fails loudly.
# Knobs: THMC_PYTHON (interpreter, default /usr/bin/python3), THMC_BUILD_JOBS (parallel compile jobs).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root"
python="${THMC_PYTHON:-/usr/bin/python3}"
venv="$root/.venv"

if [ ! -x "$venv/bin/python" ]; then
  echo "creating $venv"
  "$python" -m venv --system-site-packages "$venv"
fi
if ! grep -q '^include-system-site-packages *= *true' "$venv/pyvenv.cfg" ||
   ! "$venv/bin/python" -c 'import numpy, pybind11, setuptools' 2>/dev/null; then
  echo "error: $venv does not see Debian's numpy, pybind11 and setuptools; it must be a venv of" >&2
  echo "  $python made with --system-site-packages: remove it (rm -rf .venv) and rerun" >&2
  echo "  (packages: python3-numpy python3-pybind11 python3-setuptools python3-wheel python3-venv)" >&2
  exit 1
fi

# Fingerprint of everything the installed package is built from.
fingerprint="$(
  {
    find include python/src -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.py' -o -name '*.pyi' \
      -o -name 'py.typed' \) -print0 | sort -z | xargs -0 sha256sum &&
      sha256sum pyproject.toml setup.py python/README.md &&
      "$venv/bin/python" -c 'import sys, numpy; print(sys.version, numpy.__version__)'
  } | sha256sum | cut -d' ' -f1
)"
stamp="$venv/.thmc-build-fingerprint"
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$fingerprint" ] && "$venv/bin/python" -c 'import thmc' 2>/dev/null; then
  echo "thmc Python package is up to date in .venv"
  exit 0
fi

rm -f "$stamp"
echo "building and installing the thmc Python package into .venv (compiles the bindings, about 2 minutes)"
THMC_WERROR=1 "$venv/bin/python" -m pip install --no-build-isolation --no-deps --no-index \
  --disable-pip-version-check --quiet "$root"
(cd /tmp && "$venv/bin/python" -c 'import thmc; print("installed thmc", thmc.__version__, "from", thmc.__file__)')
echo "$fingerprint" > "$stamp"
