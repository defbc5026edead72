#!/usr/bin/env bash
# Set up a Debian 12 machine for vtkRayMarch: install (only what is missing) the packages that
# the build, the tests and the default data need, then convert the default CT.
#
# Usage: ./setup.sh [data-outdir]
#   data-outdir  where the default CT is converted to (default: <repo>/build/Data/cranium)
#
# Idempotent: installed packages are not touched, `apt-get update` only runs when something
# is missing, and a complete earlier conversion is kept. Uses sudo only when not root.
# When another process holds apt's lock (Debian's apt-daily does on fresh machines), it waits
# for it, at most SETUP_APT_LOCK_TIMEOUT seconds (default 600), saying what it waits for.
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

readonly apt_lock_timeout="${SETUP_APT_LOCK_TIMEOUT:-600}"
[[ "${apt_lock_timeout}" =~ ^[0-9]+$ ]] \
  || die "SETUP_APT_LOCK_TIMEOUT='${apt_lock_timeout}' is not a whole number of seconds"
readonly apt_lock_poll=5 # seconds between tries while a lock is held
apt_lock_deadline=0      # SECONDS when waiting ends; set before the first apt command

# Run an apt-get command line (the arguments), waiting while another process holds one of
# apt's locks: /var/lib/apt/lists/lock (update), /var/lib/dpkg/lock-frontend, /var/lib/dpkg/lock,
# /var/cache/apt/archives/lock (install); apt takes them (fcntl locks) before doing anything.
# apt-get's own DPkg::Lock::Timeout covers only dpkg's locks, not the lists lock of
# `apt-get update`, and prints a line a second: every lock error is retried here instead,
# with one message, until apt_lock_deadline. Returns apt-get's status.
run_apt()
{
  local err status held="" waited_since=${SECONDS} last_note=${SECONDS}
  err="$(mktemp)"
  while true; do
    status=0
    "$@" 2>"${err}" || status=$?
    if [[ ${status} -eq 0 ]] || ! grep -q "Could not get lock" "${err}"; then
      cat "${err}" >&2
      rm -f "${err}"
      return "${status}"
    fi
    local holder
    holder="$(grep -m1 "Could not get lock" "${err}" | sed 's/^E: //; s/\.$//')"
    if ((SECONDS >= apt_lock_deadline)); then
      rm -f "${err}"
      die "apt's lock is still held after $((SECONDS - waited_since)) s (${holder}): let" \
        "that process finish (or stop it), then run ./setup.sh again"
    fi
    if [[ "${holder}" != "${held}" ]]; then
      held="${holder}"
      echo "setup: waiting for apt's lock, which another process holds (${holder}); at most" \
        "$((apt_lock_deadline - SECONDS)) s more (SETUP_APT_LOCK_TIMEOUT)" >&2
    elif ((SECONDS - last_note >= 60)); then
      last_note=${SECONDS}
      echo "setup: still waiting for apt's lock ($((SECONDS - waited_since)) s so far)" >&2
    fi
    local left=$((apt_lock_deadline - SECONDS))
    sleep $((left < apt_lock_poll ? left : apt_lock_poll))
  done
}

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
  apt_lock_deadline=$((SECONDS + apt_lock_timeout))
  run_apt "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update \
    || die "apt-get update failed (network? sources.list?)"
  run_apt "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed for: ${missing[*]}"
  for pkg in "${missing[@]}"; do
    is_installed "${pkg}" || die "package ${pkg} is still not installed"
  done
fi

# 3. The default CT.
"${script_dir}/Data/convert-invesalius.sh" "$@" || die "converting the default CT failed"

echo "setup: done"
