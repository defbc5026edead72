#!/usr/bin/env bash
# run-paraview-test.sh TEST: one ctest of the label "paraview" (ParaView/RayMarchParaView.cmake
# sets the environment). Every image is 256 x 256, compared with raymarch-image-compare (the
# project's vtkRayMarchImageMetrics):
#   load        pvpython loads the plugin and renders a 41^3 wavelet with "Ray March Volume"
#               and with ParaView's own "Volume" (vtkSmartVolumeMapper, same transfer
#               functions): not black (coverage >= 0.1), and >= LOAD_MIN_DB against "Volume".
#   pvbatch-2   mpiexec -n 2 pvbatch, the wavelet split across the two ranks, against pvbatch on
#               one rank (no jitter, with jittering on, and shaded under ParaView's light
#               kit), at a fixed step and with the
#               view's FXAA off (raymarch_paraview.py: ParaView applies it to volumes only
#               across ranks): >= 60 dB, the issue's bar (63.9 dB here).
#   pvbatch-2-bricks  mpiexec -n 2 pvbatch with each rank's piece in bricks of at most 16
#               points a side (RayMarchMaximumBrickSize) against one rank's one texture: the
#               same bar (past one texture and past one machine at once).
#   pvserver-2  pvpython driving a 2-rank pvserver (mpiexec -n 2 pvserver), in a network
#               namespace of its own (unshare -n: loopback only; 5.11's pvserver cannot bind to
#               127.0.0.1 alone) against pvbatch on one rank: the same bar.
# Prints "SKIP: ..." and exits 0 when ParaView or the plugin is absent.
set -euo pipefail
readonly LOAD_MIN_DB=30
readonly DISTRIBUTED_MIN_DB=60 # the issue's bar
test_name="$1"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
script="${here}/raymarch_paraview.py"

if [[ -n "${RAYMARCH_PARAVIEW_MISSING:-}" ]]; then
  echo "SKIP: the ParaView plugin is not built: ${RAYMARCH_PARAVIEW_MISSING}"
  exit 0
fi
[[ -e "${RAYMARCH_PARAVIEW_PLUGIN}" ]] || {
  echo "FAIL: ${RAYMARCH_PARAVIEW_PLUGIN} is not there (cmake --build builds it)"
  exit 1
}
unpacked="${RAYMARCH_PARAVIEW_PYTHON_DIR}"
export PYTHONPATH="${unpacked}/usr/lib/python3/dist-packages"
# OpenMPI refuses root without these (CI and containers run as root).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
out="${RAYMARCH_TEST_OUTPUT}/${test_name}"
rm -rf "${out}"
mkdir -p "${out}"
common=(--plugin "${RAYMARCH_PARAVIEW_PLUGIN}" --size 256)

compare()
{
  "${RAYMARCH_IMAGE_COMPARE}" "$@"
}

case "${test_name}" in
  load)
    "${unpacked}/usr/bin/pvpython" --force-offscreen-rendering "${script}" "${common[@]}" \
      --output "${out}/raymarch.png"
    "${unpacked}/usr/bin/pvpython" --force-offscreen-rendering "${script}" "${common[@]}" \
      --representation Volume --output "${out}/paraview-volume.png"
    compare "${out}/raymarch.png" "${out}/paraview-volume.png" "${LOAD_MIN_DB}" 0.1
    ;;
  pvbatch-2)
    status=0
    for jitter in "" --jitter --shade; do
      pvbatch "${script}" "${common[@]}" ${jitter} --step 0.5 --check-ranks 1 --output "${out}/one${jitter}.png"
      mpiexec -n 2 pvbatch "${script}" "${common[@]}" ${jitter} --step 0.5 --check-ranks 2 \
        --output "${out}/two${jitter}.png"
      compare "${out}/two${jitter}.png" "${out}/one${jitter}.png" "${DISTRIBUTED_MIN_DB}" 0.1 \
        || status=1
    done
    exit "${status}"
    ;;
  pvbatch-2-bricks)
    pvbatch "${script}" "${common[@]}" --step 0.5 --check-ranks 1 --output "${out}/one.png"
    mpiexec -n 2 pvbatch "${script}" "${common[@]}" --step 0.5 --check-ranks 2 --bricks 16 \
      --output "${out}/two-bricked.png"
    compare "${out}/two-bricked.png" "${out}/one.png" "${DISTRIBUTED_MIN_DB}" 0.1
    ;;
  pvserver-2)
    command -v ip >/dev/null 2>&1 || {
      echo "SKIP: ip (iproute2, which ./setup.sh installs) is needed to bring loopback up"
      exit 0
    }
    namespace=(unshare -n)
    if ! "${namespace[@]}" true 2>/dev/null; then
      namespace=(unshare -rn)
      "${namespace[@]}" true 2>/dev/null || {
        echo "SKIP: unshare -n (a network namespace, loopback only) is not allowed here"
        exit 0
      }
    fi
    pvbatch "${script}" "${common[@]}" --step 0.5 --check-ranks 1 --output "${out}/one.png"
    # In the namespace: loopback up, a 2-rank pvserver, pvpython connected to it.
    "${namespace[@]}" bash -c '
      set -euo pipefail
      ip link set lo up
      mpiexec -n 2 pvserver --force-offscreen-rendering --server-port=11111 >"$1/pvserver.log" 2>&1 &
      server=$!
      for _ in $(seq 1 60); do
        grep -q "Accepting connection" "$1/pvserver.log" && break
        sleep 0.5
      done
      grep -q "Accepting connection" "$1/pvserver.log" || {
        cat "$1/pvserver.log"; echo "FAIL: pvserver did not start"; kill "${server}"; exit 1; }
      shift
      "$@"
      wait "${server}"
    ' _ "${out}" "${unpacked}/usr/bin/pvpython" "${script}" "${common[@]}" \
      --server localhost:11111 --step 0.5 --check-ranks 2 --output "${out}/server.png"
    compare "${out}/server.png" "${out}/one.png" "${DISTRIBUTED_MIN_DB}" 0.1
    ;;
  *)
    echo "FAIL: unknown test '${test_name}'"
    exit 1
    ;;
esac
