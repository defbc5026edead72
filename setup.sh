#!/usr/bin/env bash
# Set up a Debian 12 machine for vtkRayMarch: install (only what is missing) the packages that
# the build, the tests and the default data need, then convert the default CT.
#
# Usage: ./setup.sh [data-outdir]
#   data-outdir  where the default CT is converted to (default: <repo>/build/Data/cranium)
#
# Idempotent: installed packages are not touched, `apt-get update` only runs when something
# is missing, and a complete earlier conversion is kept. Uses sudo only when not root.
set -euo pipefail

readonly PACKAGES=(
  cmake g++ make pkg-config   # build
  libvtk9-dev                 # VTK 9.1 (C++)
  xvfb xauth libgl1-mesa-dri  # off-screen OpenGL (Xvfb + Mesa llvmpipe)
  libgtest-dev libbenchmark-dev libimgui-dev
  python3-vtk9 python3-pytest python3-dev # the Python module and its tests
  invesalius-examples         # the default CT (Cranium.inv3, GPL-2)
  clang-format
)

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"

die()
{
  echo "setup: error: $*" >&2
  exit 1
}

case "${1:-}" in
  -h | --help)
    sed -n '5,6p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
    exit 0
    ;;
  -*)
    echo "setup: error: unknown option '$1' (usage: ./setup.sh [data-outdir])" >&2
    exit 2
    ;;
esac
[[ $# -le 1 ]] || {
  echo "setup: error: too many arguments (usage: ./setup.sh [data-outdir])" >&2
  exit 2
}

command -v dpkg-query >/dev/null 2>&1 || die "dpkg-query not found: this script is for Debian 12"
command -v apt-get >/dev/null 2>&1 || die "apt-get not found: this script is for Debian 12"

# True when the package is installed (for one architecture at least).
is_installed()
{
  local status
  status="$(dpkg-query -W -f='${db:Status-Status}\n' "$1" 2>/dev/null || true)"
  grep -qx installed <<<"${status}"
}

# 1. Which packages are missing?
missing=()
for pkg in "${PACKAGES[@]}"; do
  is_installed "${pkg}" || missing+=("${pkg}")
done

# 2. Install them.
if [[ ${#missing[@]} -eq 0 ]]; then
  echo "setup: all ${#PACKAGES[@]} packages are installed"
else
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [[ "$(id -u)" -ne 0 ]]; then
    command -v sudo >/dev/null 2>&1 \
      || die "not root and sudo is not installed: as root, run apt-get install ${missing[*]}"
    sudo_cmd=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update \
    || die "apt-get update failed (network? sources.list?)"
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed for: ${missing[*]}"
  for pkg in "${missing[@]}"; do
    is_installed "${pkg}" || die "package ${pkg} is still not installed"
  done
fi

# 3. The default CT.
"${script_dir}/Data/convert-invesalius.sh" "$@" || die "converting the default CT failed"

echo "setup: done"
