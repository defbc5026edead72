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
# The scene file's first comment paragraph (up to its "Tolerance:", "Not asserted" or
# "Expected:" paragraph): what it shows, as one line.
scene_what()
{
  awk '
    !/^#/ || /^# (Tolerance:|Not asserted|Expected:)/ { exit }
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

# One run of raymarch-compare on a scene file: run_compare SCENE_FILE PREFIX [OPTIONS...] sets
# rc and log (stdout and stderr).
run_compare()
{
  local scene_file="$1" prefix="$2"
  shift 2
  rm -f "${prefix}.json"
  set +e
  log="$("${compare}" --scene-file "${scene_file}" \
    --define "RAYMARCH_SHARED_DATA_DIR=${shared_dir}" \
    --define "RAYMARCH_CRANIUM_CT=${cranium}" \
    --output-prefix "${prefix}" "$@" 2>&1)"
  rc=$?
  set -e
}
# The figures of a run's JSON, as the tables show them: read_figures JSON sets psnr, rmse,
# max, w1, w2, ssim, terr, err and verdict (met, **missed** or "not asserted").
read_figures()
{
  local json="$1"
  [[ -f "${json}" ]] || die "raymarch-compare wrote no ${json}"
  psnr="$(fmt '%.2f' "$(json_value psnr "${json}")")"
  rmse="$(fmt '%.3f' "$(json_value rmse "${json}")")"
  max="$(json_value max_difference "${json}")"
  w1="$(percent "$(json_value within1 "${json}")")"
  w2="$(percent "$(json_value within2 "${json}")")"
  ssim="$(fmt '%.5f' "$(json_value ssim "${json}")")"
  terr="$(fmt '%.3f' "$(json_vtkdiff thresholded_error "${json}")")"
  err="$(fmt '%.1f' "$(json_vtkdiff error "${json}")")"
  if [[ "$(json_value checked "${json}")" != true ]]; then
    verdict="not asserted"
  elif [[ "$(json_value pass "${json}")" == true ]]; then
    verdict="met"
  else
    verdict="**missed**"
  fi
}
# A defaults run of the scene as a cell of the defaults table: defaults_cell SCENE_FILE
# PREFIX [OPTIONS...] sets cell (PSNR, max, within 2/255 and the verdict, or why there are
# none) and verdict.
defaults_cell()
{
  local scene_file="$1" prefix="$2"
  shift 2
  run_compare "${scene_file}" "${prefix}" --defaults on "$@"
  if [[ ${rc} -eq 1 ]] && grep -q "refused to render the scene" <<< "${log}"; then
    cell="refused by ours"
    verdict="refused"
  elif [[ ${rc} -ne 0 && ${rc} -ne 3 ]]; then
    echo "${log}" >&2
    die "raymarch-compare --defaults on $* failed on ${scene_file} (exit ${rc})"
  else
    read_figures "${prefix}.json"
    cell="${psnr} dB, max ${max}, ${w2}"
  fi
}

start_time="$(date +%s.%N)"
parity_rows=""
diff_rows=""
open_rows=""
refused_rows=""
defaults_rows=""
defaults_misses=""
declare -A miss_scenes=() # cause -> the scenes that miss for it
miss_causes=()            # the causes, in the order met
known_notes=""
count=0
misses=0
skipped=0
defaults_asserted=0
defaults_met=0
for scene_file in "${scene_dir}"/*.scene; do
  scene="$(basename "${scene_file}" .scene)"
  prefix="${out_dir}/${scene}"
  run_compare "${scene_file}" "${prefix}"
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
  expected_error="$(sed -n 's/^[[:space:]]*expect-error[[:space:]]*=[[:space:]]*//p' "${scene_file}" | head -n 1)"
  if [[ -n "${expected_error}" ]]; then
    # A scene ours must refuse: its message (without the object's address), in each mode.
    if [[ ${rc} -eq 1 ]]; then
      message="$(sed -n 's/^.*refused to render the scene: //p' <<< "${log}" | head -n 1 | sed 's/ (0x[0-9a-f]*)//')"
      result="refused: ${message}"
    else
      result="**not refused** (exit ${rc})"
      misses=$((misses + 1))
      cause="ours rendered a scene it should refuse (expect-error)"
      if [[ -z "${miss_scenes[${cause}]+set}" ]]; then
        miss_causes+=("${cause}")
        miss_scenes[${cause}]=""
      fi
      miss_scenes[${cause}]+="${miss_scenes[${cause}]:+; }\`${scene}\`"
    fi
    defaults_cell "${scene_file}" "${prefix}.defaults"
    compatible="${cell}"
    defaults_cell "${scene_file}" "${prefix}.defaults-exact" --vtk-compatible off \
      --min-psnr none --min-within2 none
    refused_rows+="| \`${scene}\` | ${what} | ${result} | ${compatible} | ${cell} |"$'\n'
    continue
  fi
  if [[ ${rc} -ne 0 && ${rc} -ne 3 ]]; then
    echo "${log}" >&2
    die "raymarch-compare failed on ${scene_file} (exit ${rc})"
  fi
  json="${prefix}.json"
  read_figures "${json}"
  matched="${psnr} dB, ${w2}"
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
    row="| \`${scene}\` | ${what} | ${psnr} | ${rmse} | ${max} | ${w1} | ${w2} | ${ssim} | ${terr} / ${err} | ${why} |"$'\n'
    if [[ "${scene}" == diff-* ]]; then
      diff_rows+="${row}"
    else
      open_rows+="${row}"
    fi
  fi

  # The same scene with every mapper setting at its default: ours VTK-compatible (also where
  # the matched run turns that off, as ParityMatrix.cmake runs it), then exact.
  compatible_args=()
  if grep -Eq '^[[:space:]]*vtk-compatible[[:space:]]*=[[:space:]]*off' "${scene_file}"; then
    compatible_args=(--vtk-compatible on)
  fi
  defaults_cell "${scene_file}" "${prefix}.defaults" "${compatible_args[@]}"
  compatible="${cell}"
  compatible_verdict="${verdict}"
  if [[ "${verdict}" != "not asserted" ]]; then
    defaults_asserted=$((defaults_asserted + 1))
    if [[ "${verdict}" == met ]]; then
      defaults_met=$((defaults_met + 1))
    else
      defaults_misses+="${defaults_misses:+, }\`${scene}\`"
    fi
  fi
  defaults_cell "${scene_file}" "${prefix}.defaults-exact" --vtk-compatible off \
    --min-psnr none --min-within2 none
  defaults_rows+="| \`${scene}\` | ${matched} | ${compatible} | ${compatible_verdict} | ${cell} |"$'\n'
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
compared pixel by pixel: with matched settings, and again with every mapper setting left at
its default ([the defaults mode](#the-defaults-mode-a-plain-class-swap)). The same runs are
the ctest matrix \`ParityMatrix.<scene>\`, \`ParityMatrix.<scene>.defaults\` and
\`ParityMatrix.<scene>.defaults-exact\` (\`Testing/ParityMatrix.cmake\`, labels
\`render;parity;matrix\`, the defaults runs also \`defaults\`; run them with
\`xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --test-dir BUILD_DIR -L matrix -j2\`).

| | |
|---|---|
| machine | ${machine}, ${cpu}, ${cores} cores |
| OpenGL | $(gl_value GL_RENDERER); $(gl_value GL_VERSION) ($(gl_value GL_VENDOR)) |
| VTK | $(gl_value VTK) |
| scenes | ${count}, each in three runs (matched, defaults, defaults exact), in ${elapsed} s (${skipped} skipped: their data is not on this machine) |
| generated | $(date -u '+%Y-%m-%d %H:%M UTC') |

## How the scenes are set up and measured

Matched settings: both mappers are set up as VTK's own GPU tests and
\`Testing/Cxx/TestParity.cxx\` set them up: the automatic sample distance off
(\`SetAutoAdjustSampleDistances(0)\`), the same \`SampleDistance\` for both, jitter off, no
sample cap for ours (\`SetMaximumNumberOfSamples(0)\`), and ours VTK-compatible
(\`SetVTKCompatible(1)\`, its default: 8-bit scale, faint opacities, first sample and plane
placement as VTK 9.1) unless a scene turns it off. One vtkVolume and vtkVolumeProperty, a
black background, no multisampling and nothing else in the renderer unless a scene asks for
them (\`multisamples\`, \`actor\`, \`depth-peeling\`), one window (128 x 128 unless a scene
says otherwise).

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
- Each run leaves \`*-raymarch.png\`, \`*-vtk.png\`, \`*-diff.png\` (heat map of the largest
  channel difference, full scale at 8 levels) and \`*.json\` in
  \`BUILD_DIR/Testing/Temporary/ParityReport/\` (\`SCENE\`, \`SCENE.defaults\`,
  \`SCENE.defaults-exact\`; the ctests in \`Testing/Temporary/ParityMatrix-*\`).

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
## The defaults mode: a plain class swap

A VTK program that swaps \`vtkGPUVolumeRayCastMapper\` for \`vtkRayMarchVolumeMapper\` sets
the input, the volume property, the camera, the blend mode and the clipping planes, and
leaves everything else as it is. \`raymarch-compare --defaults on\` renders each scene so:
no \`SetSampleDistance\` and no \`SetAutoAdjustSampleDistances\` (both mappers choose their
own step, the smallest voxel spacing), no sample cap, no jitter call, no \`SetVTKCompatible\`
(unless the run gives \`--vtk-compatible\`), the window at VTK's default multisampling (no
\`SetMultiSamples\`: 8 samples here) and the volume's outline beside the volume (opaque
lines, colour (0.9, 0.8, 0.1), line width 1) unless the scene names another actor. What only
our mapper has (classification, compositing, the wedge, the lab's isosurface, the gradient
step) is ignored, and the JSON and the printed settings say what was ignored.

- **defaults, VTK-compatible**: ours at its default (\`VTKCompatible\` on; a scene whose
  matched run turns it off gets \`--vtk-compatible on\`). Held to the scene's target where
  the scene has one (ctest \`ParityMatrix.<scene>.defaults\`).
- **defaults, exact**: the same with \`--vtk-compatible off\`, ours' own model (exact 8-bit
  scale, every opacity corrected, no sample past the exit, exact plane placement); never
  asserted (ctest \`ParityMatrix.<scene>.defaults-exact\`), its figures are shown here.

Defaults runs held to a target: ${defaults_met} of ${defaults_asserted} meet it${defaults_misses:+; missed by ${defaults_misses}}.

| scene | matched: PSNR, within 2/255 | defaults, VTK-compatible: PSNR, max, within 2/255 | result | defaults, exact: PSNR, max, within 2/255 |
|---|---|---|---|---|
${defaults_rows}
EOF
  if [[ -n "${refused_rows}" ]]; then
    cat << EOF
## Scenes ours refuses

A scene ours cannot render as VTK does is refused with an error (\`vtkErrorMacro\`), never
drawn wrong in silence; \`raymarch-compare\` exits 1 with the message, and the scene's
ctests (\`expect-error\` in the scene file) pass only when ours refuses with it.

| scene | what | matched | defaults, VTK-compatible | defaults, exact |
|---|---|---|---|---|
${refused_rows}
EOF
  fi
  if [[ -n "${open_rows}" ]]; then
    cat << EOF
## Scenes reported, not asserted yet

Their figures are shown; their ctests only check that both mappers render.

| scene | what | PSNR (dB) | RMSE | max | within 1/255 | within 2/255 | SSIM | vtkImageDifference thresholded / total | why not asserted |
|---|---|---|---|---|---|---|---|---|---|
${open_rows}
EOF
  fi
  cat << EOF
## Where vtkRayMarchVolumeMapper differs on purpose (not asserted)

These scenes show, with their figures, the differences that are there by design: ours' exact
model (\`VTKCompatible\` off) and the lab's settings; their ctests only check that both
mappers render.

- **First-order compositing** (\`Compositing = FIRST_ORDER\`, the lab's
  \`C += ds (1 - A) c\`): a different discretisation of the integral from VTK's opacity
  correction; the error grows with alpha * step.
- **The wedge clip** (\`ClipMode = CLIP_WEDGE\`, the lab's): removes only what lies behind
  both planes (keeps the union of the kept half-spaces); VTK keeps their intersection.
- **Exact clip-plane placement** (\`VTKCompatible\` off): VTK 9.1 evaluates its planes at
  positions it maps from texel-centre texture coordinates with its unadjusted matrix, which
  displaces a plane by up to half a voxel towards the faces; ours' exact model cuts exactly
  where the plane is.
- **Exact 8-bit density** (\`VTKCompatible\` off): ours normalizes 8-bit data by the exact
  1/255, VTK by 1/256
  (\`vtkVolumeTexture::GetScaleAndBias\`); a steep transfer function turns the 1/255 density
  shift into visible colour (with the smooth phantom TF, \`phantom-uchar\` still matches).
- **Opacity correction of every table entry** (\`VTKCompatible\` off): VTK leaves entries
  with alpha <= 1e-4 uncorrected, so at steps well below the unit distance its faint tissue
  is too opaque; ours' exact model corrects every entry (\`-expm1(r log1p(-a))\`, in double).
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
