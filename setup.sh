#!/usr/bin/env bash
# Set up a Debian 12 machine for vtkRayMarch: install (only what is missing) the packages that
# the build, the tests and the default data need, then convert the default CT.
#
# Usage: ./setup.sh [data-outdir]
#   data-outdir  where the default CT is converted to (default: <repo>/build/Data/cranium)
#
# python3-paraview (pvpython) is unpacked, not installed, into SETUP_PARAVIEW_PYTHON_DIR
# (default: <repo>/build/ParaView/python3-paraview): installed, it would remove VTK 9.1.
# setup.sh never lets apt remove a package: it simulates the install first and stops if it would.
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
  paraview paraview-dev mpi-default-bin # the ParaView plugin (ParaView 5.11, pvbatch, mpiexec)
  iproute2                    # ip: loopback up in the pvserver test's network namespace
)

# python3-paraview conflicts with python3-vtk9, on which libvtk9-dev depends: installed with
# apt it would remove the project's VTK. It is unpacked (apt-get download, dpkg -x) into
# PARAVIEW_PYTHON_DIR instead, where the plugin's build and tests find pvpython and the
# paraview package. SETUP_SKIP_PARAVIEW_PYTHON=1 skips that step.
readonly PARAVIEW_PYTHON_PACKAGE=python3-paraview

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
readonly PARAVIEW_PYTHON_DIR="${SETUP_PARAVIEW_PYTHON_DIR:-${script_dir}/build/ParaView/python3-paraview}"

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
  # Simulate first: never let an install remove a package (python3-vtk9 and libvtk9-dev would
  # go if python3-paraview or a recommendation that depends on it came in).
  simulation="$(run_apt apt-get install -s -y --no-install-recommends "${missing[@]}")" \
    || die "apt-get install -s failed for: ${missing[*]}"
  removed="$(sed -n 's/^Remv \([^ ]*\).*/\1/p' <<<"${simulation}" | tr '\n' ' ')"
  [[ -z "${removed}" ]] \
    || die "installing ${missing[*]} would remove ${removed}(apt-get install -s): refusing"
  run_apt "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}" \
    || die "apt-get install failed for: ${missing[*]}"
  for pkg in "${missing[@]}"; do
    is_installed "${pkg}" || die "package ${pkg} is still not installed"
  done
fi

# 3. python3-paraview, unpacked beside the build (never installed: see PARAVIEW_PYTHON_PACKAGE).
if [[ "${SETUP_SKIP_PARAVIEW_PYTHON:-0}" == 1 ]]; then
  echo "setup: ${PARAVIEW_PYTHON_PACKAGE} skipped (SETUP_SKIP_PARAVIEW_PYTHON=1)"
elif [[ -e "${PARAVIEW_PYTHON_DIR}/usr/lib/python3/dist-packages/paraview/__init__.py" ]]; then
  echo "setup: ${PARAVIEW_PYTHON_PACKAGE} is unpacked in ${PARAVIEW_PYTHON_DIR}"
else
  echo "setup: unpacking ${PARAVIEW_PYTHON_PACKAGE} into ${PARAVIEW_PYTHON_DIR}"
  apt_lock_deadline=$((SECONDS + apt_lock_timeout))
  download_dir="$(mktemp -d)"
  # apt-get download writes into the current folder, as the calling user (no root needed).
  (cd "${download_dir}" && run_apt apt-get download "${PARAVIEW_PYTHON_PACKAGE}") \
    || die "apt-get download ${PARAVIEW_PYTHON_PACKAGE} failed (run apt-get update?)"
  rm -rf "${PARAVIEW_PYTHON_DIR}.partial"
  mkdir -p "${PARAVIEW_PYTHON_DIR}.partial"
  dpkg -x "${download_dir}"/"${PARAVIEW_PYTHON_PACKAGE}"_*.deb "${PARAVIEW_PYTHON_DIR}.partial" \
    || die "dpkg -x of ${PARAVIEW_PYTHON_PACKAGE} failed"
  rm -rf "${download_dir}" "${PARAVIEW_PYTHON_DIR}"
  mv "${PARAVIEW_PYTHON_DIR}.partial" "${PARAVIEW_PYTHON_DIR}"
  [[ -e "${PARAVIEW_PYTHON_DIR}/usr/lib/python3/dist-packages/paraview/__init__.py" ]] \
    || die "${PARAVIEW_PYTHON_PACKAGE} has no paraview Python package"
fi

# 4. The default CT.
"${script_dir}/Data/convert-invesalius.sh" "$@" || die "converting the default CT failed"

echo "setup: done"
