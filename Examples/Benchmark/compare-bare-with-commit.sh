#!/usr/bin/env bash
# Does the bare scene cost what it cost at an earlier commit? (issue #17: "scenes that use
# none of them cost what they cost before".)
#
# Builds raymarch-benchmark of COMMIT in WORK (git archive, ccache, only that target), with
# its per-feature run cut to the bare rows (bare, bare, control), then runs it and this
# tree's benchmark (--features --bare-only: bare with VTKCompatible on, off, control) in
# turns, ROUNDS times each, the order swapped every round (old new, new old, ...). Both on the
# phantom 128^3 at 256^2, the explicit step of 1/2 voxel (AutoAdjustSampleDistances off in
# the new tree, which the old one did not have), MaximumNumberOfSamples 0, FRAMES timed frames
# per run (round robin inside the run, each after an untimed frame). Prints each run's
# medians, then the median over the runs, their spread and the ratios new / old.
#
# Usage: Examples/Benchmark/compare-bare-with-commit.sh NEW_BENCHMARK [COMMIT] [ROUNDS] [FRAMES]
#   NEW_BENCHMARK  this tree's raymarch-benchmark (e.g. build/bin/raymarch-benchmark)
#   COMMIT         the earlier commit (default 0ca4169, before issue #17's work)
#   ROUNDS         runs of each binary (default 8); FRAMES: --frames of each run (default 15)
# WORK (environment): where the old tree is built (default /tmp/raymarch-bare-COMMIT).
# Run it under a display (xvfb-run), as the benchmark.
set -euo pipefail
if [[ $# -lt 1 || ! -x "$1" ]]; then
  echo "usage: $0 NEW_BENCHMARK [COMMIT] [ROUNDS] [FRAMES] (NEW_BENCHMARK: an executable)" >&2
  exit 2
fi
new=$(realpath "$1")
commit=${2:-0ca4169}
rounds=${3:-8}
frames=${4:-15}
[[ "$rounds" =~ ^[1-9][0-9]*$ && "$frames" =~ ^[1-9][0-9]*$ ]] ||
  { echo "$0: ROUNDS and FRAMES must be whole numbers > 0" >&2; exit 2; }
source_dir=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
work=${WORK:-/tmp/raymarch-bare-$commit}
old="$work/build/bin/raymarch-benchmark"

if [[ ! -x "$old" ]]; then
  mkdir -p "$work"
  git -C "$source_dir" archive "$commit" | tar -x -C "$work"
  features="$work/Examples/Benchmark/BenchmarkFeatures.cxx"
  line='  const std::vector<Feature> features = Features();'
  grep -qF "$line" "$features" ||
    { echo "$0: $features has no '$line' to cut to the bare rows" >&2; exit 1; }
  sed -i "s|^$line\$|  const std::vector<Feature> features = { Features().front(), Features().front(), Features().back() };|" \
    "$features"
  export CCACHE_BASEDIR="$work" CCACHE_NOHASHDIR=true
  launcher=()
  command -v ccache >/dev/null &&
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "$work" -B "$work/build" "${launcher[@]}" >"$work/configure.log"
  cmake --build "$work/build" -j2 --target raymarch-benchmark >"$work/build.log"
fi

# One run: prints "label ms ms ms" (the three rows' medians, in the order printed).
run() {
  local label=$1 binary=$2
  shift 2
  "$binary" --features "$@" --frames "$frames" --output "$work/out-$label" |
    awk -v label="$label" '/ ms  [0-9.]+ x bare/ { for (i = 1; i < NF; ++i) if ($(i + 1) == "ms") { v = v " " $i; break } }
      END { print label v }'
}

results="$work/runs.txt"
: >"$results"
echo "uptime before: $(uptime)"
for ((r = 1; r <= rounds; ++r)); do
  if ((r % 2)); then
    run old "$old" | tee -a "$results"
    run new "$new" --bare-only --feature-scenes phantom | tee -a "$results"
  else
    run new "$new" --bare-only --feature-scenes phantom | tee -a "$results"
    run old "$old" | tee -a "$results"
  fi
done
echo "uptime after: $(uptime)"

# Medians over the runs; spread = (max - min) / median of the runs' medians.
awk '
  function median(a, n,   i, j, t) {
    for (i = 2; i <= n; ++i) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; --j) a[j + 1] = a[j]; a[j + 1] = t }
    return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2
  }
  function summarize(name, a, n,   m, lo, hi, i) {
    lo = hi = a[1]; for (i = 2; i <= n; ++i) { if (a[i] < lo) lo = a[i]; if (a[i] > hi) hi = a[i] }
    m = median(a, n)
    printf "%-44s %7.2f ms  (runs %.2f to %.2f, spread %.1f %%, %d runs)\n", name, m, lo, hi, 100 * (hi - lo) / m, n
    return m
  }
  $1 == "old" { o1[++no] = $2; o2[no] = $3; o3[no] = $4 }
  $1 == "new" { n1[++nn] = $2; n2[nn] = $3; n3[nn] = $4 }
  END {
    old = summarize("old: bare", o1, no); oldb = summarize("old: bare, second row", o2, no)
    oldc = summarize("old: control", o3, no)
    newon = summarize("new: bare, VTKCompatible on (default)", n1, nn)
    newoff = summarize("new: bare, VTKCompatible off", n2, nn)
    newc = summarize("new: control (VTKCompatible on)", n3, nn)
    printf "new / old, bare: VTKCompatible on %.3f, off %.3f; control / control %.3f\n", newon / old, newoff / old, newc / oldc
  }' "$results"
