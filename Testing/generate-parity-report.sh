#!/usr/bin/env bash
# generate-parity-report.sh: run raymarch-compare on every scene of Testing/parity and write
# docs/parity.md, the table of figures of the parity matrix (vtkRayMarchVolumeMapper against
# vtkGPUVolumeRayCastMapper), naming the machine and the OpenGL renderer.
#
# Usage: Testing/generate-parity-report.sh BUILD_DIR [--output FILE]
#
#   BUILD_DIR      a configured and built tree (holds bin/raymarch-compare); its CMakeCache.txt
#                  gives RAYMARCH_SHARED_DATA_DIR and RAYMARCH_CRANIUM_CT (defaults as in
#                  Testing/CMakeLists.txt and Testing/ParityMatrix.cmake otherwise)
#   --output FILE  write the report there instead of docs/parity.md
#
# Needs an X display: without DISPLAY it runs itself again under xvfb-run. The images, heat
# maps and JSON of every scene are left in BUILD_DIR/Testing/Temporary/ParityReport.
# Exit status: 0 report written (whether or not every scene met its target), 1 an error,
# 2 bad usage.
set -euo pipefail

script_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo_dir="$(cd "${script_dir}/.." && pwd)"
scene_dir="${script_dir}/parity"

die()
{
  echo "generate-parity-report: error: $*" >&2
  exit 1
}

usage()
{
  sed -n '5,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'
}

build_dir=""
output="${repo_dir}/docs/parity.md"
while [[ $# -gt 0 ]]; do
  case "$1" in
    -h | --help)
      usage
      exit 0
      ;;
    --output)
      [[ $# -ge 2 ]] || {
        echo "generate-parity-report: error: --output needs a file" >&2
        exit 2
      }
      output="$2"
      shift
      ;;
    -*)
      echo "generate-parity-report: error: unknown option '$1'" >&2
      usage >&2
      exit 2
      ;;
    *)
      [[ -z "${build_dir}" ]] || {
        echo "generate-parity-report: error: more than one build folder given" >&2
        exit 2
      }
      build_dir="$1"
      ;;
  esac
  shift
done
[[ -n "${build_dir}" ]] || {
  echo "generate-parity-report: error: give the build folder (BUILD_DIR)" >&2
  usage >&2
  exit 2
}
[[ -d "${build_dir}" ]] || die "'${build_dir}' is not a folder"
build_dir="$(cd "${build_dir}" && pwd)"
compare="${build_dir}/bin/raymarch-compare"
[[ -x "${compare}" ]] || die "no ${compare}: build the raymarch-compare target first"
compgen -G "${scene_dir}/*.scene" > /dev/null || die "no scene files in ${scene_dir}"

# An X display for OpenGL: run again under Xvfb when there is none.
if [[ -z "${DISPLAY:-}" ]]; then
  command -v xvfb-run > /dev/null || die "no DISPLAY and no xvfb-run (apt-get install xvfb)"
  [[ -z "${RAYMARCH_REPORT_UNDER_XVFB:-}" ]] || die "xvfb-run gave no DISPLAY"
  export RAYMARCH_REPORT_UNDER_XVFB=1
  exec xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" "$0" "${build_dir}" --output "${output}"
fi

# Data paths, as the build configured them.
cache_value()
{
  local name="$1" default="$2" value=""
  if [[ -f "${build_dir}/CMakeCache.txt" ]]; then
    value="$(sed -n "s/^${name}:[A-Z]*=//p" "${build_dir}/CMakeCache.txt" | head -n 1)"
  fi
  echo "${value:-${default}}"
}
shared_dir="$(cache_value RAYMARCH_SHARED_DATA_DIR "${repo_dir}/Data")"
cranium="$(cache_value RAYMARCH_CRANIUM_CT "${repo_dir}/build/Data/cranium/cranium.mhd")"

out_dir="${build_dir}/Testing/Temporary/ParityReport"
mkdir -p "${out_dir}"

# The machine and the OpenGL context.
gl_info="$("${compare}" --print-gl-info)" || die "raymarch-compare --print-gl-info failed"
gl_value()
{
  sed -n "s/^$1: //p" <<< "${gl_info}"
}
cpu="$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2> /dev/null | head -n 1)"
[[ -n "${cpu}" ]] || cpu="$(uname -p)"
cores="$(nproc 2> /dev/null || echo '?')"
machine="$(uname -srm)"

# One JSON value (the compare tool writes one key per line).
json_value()
{
  sed -n "s/^  \"$1\": \(.*\),\{0,1\}$/\1/p" "$2" | head -n 1 | sed 's/,$//; s/^"//; s/"$//'
}
# The vtkImageDifference figures, from their one-line object.
json_vtkdiff()
{
  sed -n "s/^  \"vtk_image_difference\": .*\"$1\": \([^,}]*\).*/\1/p" "$2" | head -n 1
}
fmt()
{
  local format="$1" value="$2"
  case "${value}" in
    "" | null) echo "-" ;;
    1e999) echo "inf" ;;
    *)
      # shellcheck disable=SC2059 # the format is the caller's
      LC_ALL=C printf "${format}" "${value}"
      ;;
  esac
}
percent()
{
  [[ -n "$1" && "$1" != null ]] || {
    echo "-"
    return
  }
  LC_ALL=C awk -v v="$1" 'BEGIN { printf "%.3f %%", 100 * v }'
}
# The scene file's first comment paragraph (up to its "Tolerance:" or "Not asserted"
# paragraph): what it shows, as one line.
scene_what()
{
  awk '
    !/^#/ || /^# (Tolerance:|Not asserted)/ { exit }
    { sub(/^# */, ""); text = text (NR > 1 ? " " : "") $0 }
    END { print text }' "$1"
}
# A comment paragraph of a scene file that starts with `# <marker>`, as one line.
scene_comment()
{
  awk -v marker="# $2" '
    index($0, marker) == 1 { on = 1; sub(/^# */, ""); text = $0; next }
    on && /^# / && !/^# [A-Z][a-z]+( [a-z]+)*( \(|:)/ { sub(/^# */, ""); text = text " " $0; next }
    on { exit }
    END { print text }' "$1"
}

start_time="$(date +%s.%N)"
parity_rows=""
diff_rows=""
declare -A miss_scenes=() # cause -> the scenes that miss for it
miss_causes=()            # the causes, in the order met
known_notes=""
count=0
misses=0
skipped=0
for scene_file in "${scene_dir}"/*.scene; do
  scene="$(basename "${scene_file}" .scene)"
  prefix="${out_dir}/${scene}"
  rm -f "${prefix}.json"
  set +e
  log="$("${compare}" --scene-file "${scene_file}" \
    --define "RAYMARCH_SHARED_DATA_DIR=${shared_dir}" \
    --define "RAYMARCH_CRANIUM_CT=${cranium}" \
    --output-prefix "${prefix}" 2>&1)"
  rc=$?
  set -e
  count=$((count + 1))
  what="$(scene_what "${scene_file}")"
  if [[ ${rc} -eq 77 ]]; then
    skipped=$((skipped + 1))
    reason="skipped: $(sed -n 's/^skipped: //p' <<< "${log}")"
    if [[ "${scene}" == diff-* ]]; then
      diff_rows+="| \`${scene}\` | ${what} | ${reason} | | | | | | | |"$'\n'
    else
      parity_rows+="| \`${scene}\` | ${what} | ${reason} | | | | | | | | |"$'\n'
    fi
    continue
  fi
  if [[ ${rc} -ne 0 && ${rc} -ne 3 ]]; then
    echo "${log}" >&2
    die "raymarch-compare failed on ${scene_file} (exit ${rc})"
  fi
  json="${prefix}.json"
  [[ -f "${json}" ]] || die "raymarch-compare wrote no ${json}"
  psnr="$(fmt '%.2f' "$(json_value psnr "${json}")")"
  rmse="$(fmt '%.3f' "$(json_value rmse "${json}")")"
  max="$(json_value max_difference "${json}")"
  w1="$(percent "$(json_value within1 "${json}")")"
  w2="$(percent "$(json_value within2 "${json}")")"
  ssim="$(fmt '%.5f' "$(json_value ssim "${json}")")"
  terr="$(fmt '%.3f' "$(json_vtkdiff thresholded_error "${json}")")"
  err="$(fmt '%.1f' "$(json_vtkdiff error "${json}")")"
  min_psnr="$(json_value min_psnr "${json}")"
  min_w2="$(json_value min_within2 "${json}")"
  if [[ "$(json_value checked "${json}")" == true ]]; then
    target="$(fmt '%g' "${min_psnr}") dB, $(LC_ALL=C awk -v v="${min_w2}" 'BEGIN { printf "%g %%", 100 * v }')"
    if [[ "$(json_value pass "${json}")" == true ]]; then
      result="met"
      known="$(scene_comment "${scene_file}" "Known difference")"
      known="${known#Known difference (within the target): }"
      if [[ -n "${known}" ]]; then
        known_notes+="- \`${scene}\` (PSNR ${psnr} dB, ${w2} within 2/255, max ${max}): ${known^}"$'\n'
      fi
    else
      result="**missed**"
      misses=$((misses + 1))
      cause="$(scene_comment "${scene_file}" "Known miss")"
      cause="${cause#Known miss (docs/parity.md): }"
      cause="${cause:-not diagnosed yet}"
      if [[ -z "${miss_scenes[${cause}]+set}" ]]; then
        miss_causes+=("${cause}")
        miss_scenes[${cause}]=""
      fi
      miss_scenes[${cause}]+="${miss_scenes[${cause}]:+; }\`${scene}\` (PSNR ${psnr} dB, ${w2} within 2/255, max ${max})"
    fi
    parity_rows+="| \`${scene}\` | ${what} | ${psnr} | ${rmse} | ${max} | ${w1} | ${w2} | ${ssim} | ${terr} / ${err} | ${target} | ${result} |"$'\n'
  else
    why="$(scene_comment "${scene_file}" "Not asserted")"
    why="${why#Not asserted (a documented difference, docs/parity.md): }"
    diff_rows+="| \`${scene}\` | ${what} | ${psnr} | ${rmse} | ${max} | ${w1} | ${w2} | ${ssim} | ${terr} / ${err} | ${why} |"$'\n'
  fi
done
elapsed="$(LC_ALL=C awk -v a="${start_time}" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')"

mkdir -p "$(dirname "${output}")"
{
  cat << EOF
# Pixel parity with vtkGPUVolumeRayCastMapper

Generated by \`Testing/generate-parity-report.sh BUILD_DIR\` (do not edit by hand: change the
scene files in \`Testing/parity/\` or the script, and run it again). Each row is one scene
file, rendered by \`raymarch-compare\` (\`Examples/Compare\`) with \`vtkRayMarchVolumeMapper\`
and with VTK's \`vtkGPUVolumeRayCastMapper\` in the same window, with the same camera, and
compared pixel by pixel. The same scenes are the ctest matrix \`ParityMatrix.<scene>\`
(\`Testing/ParityMatrix.cmake\`, labels \`render;parity;matrix\`; run them with
\`xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --test-dir BUILD_DIR -L matrix\`).

| | |
|---|---|
| machine | ${machine}, ${cpu}, ${cores} cores |
| OpenGL | $(gl_value GL_RENDERER); $(gl_value GL_VERSION) ($(gl_value GL_VENDOR)) |
| VTK | $(gl_value VTK) |
| scenes | ${count} run in ${elapsed} s (${skipped} skipped: their data is not on this machine) |
| generated | $(date -u '+%Y-%m-%d %H:%M UTC') |

## How the scenes are set up and measured

Both mappers are set up as VTK's own GPU tests and \`Testing/Cxx/TestParity.cxx\` set them up:
VTK's automatic sample distance off (\`SetAutoAdjustSampleDistances(0)\`), the same
\`SampleDistance\` for both, jitter off, no sample cap for ours
(\`SetMaximumNumberOfSamples(0)\`), and for the clipping scenes ours places its planes as VTK
9.1 does (\`SetVTKCompatibleClipping(1)\`). One vtkVolume and vtkVolumeProperty, a black
background, no multisampling, one window (128 x 128 unless a scene says otherwise).

- PSNR = 20 log10(255 / RMSE), RMSE over all RGB channels in 8-bit levels; max: the largest
  per-channel difference in levels; within 1/255 and 2/255: the share of pixels whose every
  channel is within 1 and 2 levels; SSIM: mean over 7 x 7 windows
  (\`vtkRayMarchImageMetrics::Compare\`).
- vtkImageDifference: VTK 9.1's own regression metric as \`vtkTesting::RegressionTest\` runs it
  (its defaults: threshold 105 per channel, a shift of up to 2 pixels, 3 x 3 averaging),
  \`GetThresholdedError()\` / \`GetError()\`, both sums over the pixels;
  \`vtkRegressionTestImage\` passes at a thresholded error <= 0.15. It is far more lenient than
  the figures above (it passes every parity scene here, and most of the differences below).
  Its total error is no distance between the two images: for each pixel it keeps the first
  of its shifted comparisons that is under the threshold (the shift by (-2, -2) pixels, as a
  rule), so two equal images still add up to a few hundred.
- Target for matched settings: PSNR >= 45 dB and >= 99.5 % of the pixels within 2/255 (and
  the volume covering >= 5 % of the image). Every scene file states its tolerance and why.
- One scene by hand: \`xvfb-run -a BUILD_DIR/bin/raymarch-compare --scene-file
  Testing/parity/phantom-shaded.scene --output-prefix /tmp/shaded\` (scenes on the CTs also
  need \`--define RAYMARCH_SHARED_DATA_DIR=DIR\` or \`--define RAYMARCH_CRANIUM_CT=FILE\`);
  any option overrides the file, e.g. \`--size 512 --heat-scale 32\`; \`--help\` lists them.
- Each scene leaves \`*-raymarch.png\`, \`*-vtk.png\`, \`*-diff.png\` (heat map of the largest
  channel difference, full scale at 8 levels) and \`*.json\` in
  \`BUILD_DIR/Testing/Temporary/ParityReport/\` (the ctests in \`Testing/Temporary/ParityMatrix-*\`).

## Parity scenes (asserted)

| scene | what | PSNR (dB) | RMSE | max | within 1/255 | within 2/255 | SSIM | vtkImageDifference thresholded / total | target | result |
|---|---|---|---|---|---|---|---|---|---|---|
${parity_rows}
EOF
  if [[ ${misses} -gt 0 ]]; then
    cat << EOF
## Scenes that miss the target (${misses})

Their ctests keep the honest target and fail until the cause (in \`Mapper/\`) is fixed.

EOF
    for cause in "${miss_causes[@]}"; do
      printf -- '- %s\n\n  %s\n\n' "${miss_scenes[${cause}]}" "${cause^}"
    done
  else
    printf '## Scenes that miss the target\n\nNone: every parity scene meets its target.\n\n'
  fi
  if [[ -n "${known_notes}" ]]; then
    cat << EOF
## Differences that stay within the target

${known_notes}
EOF
  fi
  cat << EOF
## Where vtkRayMarchVolumeMapper differs on purpose (not asserted)

These scenes show, with their figures, the differences that are there by design; their
ctests only check that both mappers render.

- **First-order compositing** (\`Compositing = FIRST_ORDER\`, the lab's
  \`C += ds (1 - A) c\`): a different discretisation of the integral from VTK's opacity
  correction; the error grows with alpha * step.
- **The wedge clip** (\`ClipMode = CLIP_WEDGE\`, the lab's): removes only what lies behind
  both planes (keeps the union of the kept half-spaces); VTK keeps their intersection.
- **Exact clip-plane placement** (\`VTKCompatibleClipping\` off, our default): VTK 9.1
  evaluates its planes at positions it maps from texel-centre texture coordinates with its
  unadjusted matrix, which displaces a plane by up to half a voxel towards the faces; ours
  cuts exactly where the plane is. The parity scenes turn VTK-compatible placement on.
- **Exact 8-bit density**: ours normalizes 8-bit data by the exact 1/255, VTK by 1/256
  (\`vtkVolumeTexture::GetScaleAndBias\`); a steep transfer function turns the 1/255 density
  shift into visible colour (with the smooth phantom TF, \`phantom-uchar\` still matches).
- **Opacity correction of every table entry**: VTK leaves entries with alpha <= 1e-4
  uncorrected, so at steps well below the unit distance its faint tissue is too opaque;
  ours corrects every entry (\`-expm1(r log1p(-a))\`, in double).
- Also shown: jitter (VTK's Perlin noise against our blue noise: never a parity scene), the
  lab's isosurface model, and the lab's 1 x 100 table filtered linearly (with nearest
  filtering it matches VTK: \`phantom-tissue-lab-table\`).

| scene | what | PSNR (dB) | RMSE | max | within 1/255 | within 2/255 | SSIM | vtkImageDifference thresholded / total | why it differs |
|---|---|---|---|---|---|---|---|---|---|
${diff_rows}
EOF
} > "${output}.tmp"
mv "${output}.tmp" "${output}"
echo "generate-parity-report: wrote ${output} (${count} scenes, ${misses} missing their target, ${skipped} skipped, ${elapsed} s)"
