#!/usr/bin/env bash
# test-setup-apt-lock.sh SETUP WORKDIR: setup.sh against stand-ins for dpkg-query, apt-get and
# sudo (first on PATH). One package (clang-format) is missing; apt-get fails with apt's own
# lock error ("E: Could not get lock ...", status 100, as while Debian's apt-daily runs) on
# its first try of `update` and of `install`, then succeeds. Passes when setup.sh waits for
# the lock, says what it waits for, installs the package and finishes; and when, the lock
# never freed and SETUP_APT_LOCK_TIMEOUT=0, it stops at once with status 1 naming the lock.
# The default CT is converted for real into WORKDIR/cranium (invesalius-examples is needed).
set -euo pipefail
setup="$1"
work="$2"
inv3="${RAYMARCH_CRANIUM_INV3:-/usr/share/doc/invesalius-examples/examples/Cranium.inv3}"
if [[ ! -e "${inv3}" ]]; then
  echo "SKIP: ${inv3} is not there (./setup.sh installs invesalius-examples)"
  exit 0
fi
stubs="${work}/stubs"
state="${work}/state"
rm -rf "${stubs}" "${state}"
mkdir -p "${stubs}" "${state}"

cat >"${stubs}/dpkg-query" <<'EOF'
#!/usr/bin/env bash
# dpkg-query -W -f=FORMAT PACKAGE: clang-format is installed once apt-get installed it.
pkg="${!#}"
if [[ "${pkg}" != clang-format || -e "${STUB_STATE}/installed-${pkg}" ]]; then
  echo installed
else
  echo not-installed
fi
EOF
cat >"${stubs}/apt-get" <<'EOF'
#!/usr/bin/env bash
# Fails with apt's lock error STUB_LOCKED_TRIES times per command (forever when "always").
echo "apt-get $*" >>"${STUB_STATE}/calls"
# A simulation (install -s) removes nothing and takes no lock.
for arg in "$@"; do
  [[ "${arg}" == -s ]] && exit 0
done
command="update"
lock="/var/lib/apt/lists/lock"
for arg in "$@"; do
  [[ "${arg}" == install ]] && command="install" && lock="/var/lib/dpkg/lock-frontend"
done
tries="$(cat "${STUB_STATE}/tries-${command}" 2>/dev/null || echo 0)"
echo $((tries + 1)) >"${STUB_STATE}/tries-${command}"
if [[ "${STUB_LOCKED_TRIES}" == always || ${tries} -lt ${STUB_LOCKED_TRIES} ]]; then
  echo "E: Could not get lock ${lock}. It is held by process 4242 (apt-get)" >&2
  echo "E: Unable to lock directory ${lock%/*}/" >&2
  exit 100
fi
if [[ "${command}" == install ]]; then
  for arg in "$@"; do
    [[ "${arg}" == -* || "${arg}" == install ]] || touch "${STUB_STATE}/installed-${arg}"
  done
fi
echo "stub apt-get ${command}: done"
EOF
cat >"${stubs}/sudo" <<'EOF'
#!/usr/bin/env bash
exec "$@"
EOF
chmod +x "${stubs}"/*

fail()
{
  echo "FAIL: $*" >&2
  exit 1
}

# 1. The lock is held for the first try of each command: setup.sh waits and succeeds.
out="${work}/waits.log"
status=0
STUB_STATE="${state}" STUB_LOCKED_TRIES=1 SETUP_SKIP_PARAVIEW_PYTHON=1 PATH="${stubs}:${PATH}" \
  "${setup}" "${work}/cranium" >"${out}" 2>&1 || status=$?
cat "${out}"
[[ ${status} -eq 0 ]] || fail "setup.sh exited ${status} while the lock was held for a moment"
grep -q "waiting for apt's lock, which another process holds (Could not get lock /var/lib/apt/lists/lock" \
  "${out}" || fail "no message saying it waits for the lists lock"
grep -q "Could not get lock /var/lib/dpkg/lock-frontend" "${out}" \
  || fail "no message saying it waits for dpkg's frontend lock"
[[ -e "${state}/installed-clang-format" ]] || fail "clang-format was not installed"
[[ "$(cat "${state}/tries-update")" -eq 2 && "$(cat "${state}/tries-install")" -eq 2 ]] \
  || fail "expected 2 tries of update and of install"
grep -q "setup: done" "${out}" || fail "setup.sh did not finish"

# 2. The lock is never freed and no wait is allowed: status 1 at once, naming the lock.
rm -f "${state}"/*
out="${work}/times-out.log"
status=0
STUB_STATE="${state}" STUB_LOCKED_TRIES=always SETUP_APT_LOCK_TIMEOUT=0 SETUP_SKIP_PARAVIEW_PYTHON=1 PATH="${stubs}:${PATH}" \
  "${setup}" "${work}/cranium" >"${out}" 2>&1 || status=$?
cat "${out}"
[[ ${status} -eq 1 ]] || fail "setup.sh exited ${status} with the lock never freed (1 expected)"
grep -Eq "apt's lock is still held after [0-9]+ s \(Could not get lock /var/lib/apt/lists/lock" \
  "${out}" \
  || fail "no message naming the lock it gave up on"
echo "setup.sh waits for apt's lock"
