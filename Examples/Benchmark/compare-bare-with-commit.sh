#!/usr/bin/env bash
# Do the scenes that use none of issue #17's features cost what they cost at an earlier
# commit? ("scenes that use none of them cost what they cost before".)
#
# Builds raymarch-benchmark of COMMIT in WORK (git archive, ccache, only that target), then
# runs it and this tree's benchmark in turns, ROUNDS times each, the order swapped every round
# (old new, new old, ...), both --features on the phantom 128^3 at 256^2, the explicit step
# of 1/2 voxel (the new tree turns AutoAdjustSampleDistances off, which the old one did not
# have), MaximumNumberOfSamples 0, FRAMES timed frames per run (round robin inside the run,
# each after an untimed frame). ROWS=bare (default): the old run is cut to the bare rows
# (bare, bare, control; a sed of its BenchmarkFeatures.cxx), the new one is --bare-only
# (bare with VTKCompatible on, off, control). ROWS=all: every row of both. Prints a Markdown
# table: per row the median of the runs' medians, their spread, and new / old.
#
# Usage: [ROWS=bare|all] [WORK=DIR] Examples/Benchmark/compare-bare-with-commit.sh \
#          NEW_BENCHMARK [COMMIT] [ROUNDS] [FRAMES]
#   NEW_BENCHMARK  this tree's raymarch-benchmark (e.g. build/bin/raymarch-benchmark)
#   COMMIT         the earlier commit (default 0ca4169, before issue #17's work)
#   ROUNDS         runs of each binary (default 8); FRAMES: --frames of each run (default 15)
#   WORK           where the old tree is built (default /tmp/raymarch-ROWS-COMMIT)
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
rows=${ROWS:-bare}
[[ "$rows" == bare || "$rows" == all ]] || { echo "$0: ROWS must be bare or all" >&2; exit 2; }
[[ "$rounds" =~ ^[1-9][0-9]*$ && "$frames" =~ ^[1-9][0-9]*$ ]] ||
  { echo "$0: ROUNDS and FRAMES must be whole numbers > 0" >&2; exit 2; }
source_dir=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
work=${WORK:-/tmp/raymarch-$rows-$commit}
old="$work/build/bin/raymarch-benchmark"

if [[ ! -x "$old" ]]; then
  mkdir -p "$work"
  git -C "$source_dir" archive "$commit" | tar -x -C "$work"
  features="$work/Examples/Benchmark/BenchmarkFeatures.cxx"
  line='  const std::vector<Feature> features = Features();'
  if [[ "$rows" == bare ]]; then
    grep -qF "$line" "$features" ||
      { echo "$0: $features has no '$line' to cut to the bare rows" >&2; exit 1; }
    sed -i "s|^$line\$|  const std::vector<Feature> features = { Features().front(), Features().front(), Features().back() };|" \
      "$features"
  fi
  export CCACHE_BASEDIR="$work" CCACHE_NOHASHDIR=true
  launcher=()
  command -v ccache >/dev/null &&
    launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  cmake -S "$work" -B "$work/build" "${launcher[@]}" >"$work/configure.log"
  cmake --build "$work/build" -j2 --target raymarch-benchmark >"$work/build.log"
fi

# One run: prints "label<TAB>round<TAB>row<TAB>median ms" for each row the benchmark prints.
run() {
  local label=$1 round=$2 binary=$3
  shift 3
  "$binary" --features "$@" --frames "$frames" --output "$work/out-$label" |
    awk -v label="$label" -v round="$round" 'BEGIN { OFS = "\t" }
      / ms  [0-9.]+ x bare/ {
        for (i = 1; i < NF; ++i) if ($(i + 1) == "ms") break
        name = $1; for (j = 2; j < i; ++j) name = name " " $j
        print label, round, name, $i }'
}

new_args=(--feature-scenes phantom)
[[ "$rows" == bare ]] && new_args+=(--bare-only)
results="$work/runs.tsv"
: >"$results"
echo "uptime before: $(uptime)"
for ((r = 1; r <= rounds; ++r)); do
  if ((r % 2)); then
    run old "$r" "$old" >>"$results"
    run new "$r" "$new" "${new_args[@]}" >>"$results"
  else
    run new "$r" "$new" "${new_args[@]}" >>"$results"
    run old "$r" "$old" >>"$results"
  fi
  echo "round $r of $rounds done"
done
echo "uptime after: $(uptime)"

# Per row: the median over the runs of the runs' medians (a row's first line in each run),
# their spread (max - min) / median, and new / old; rows of the new tree only against the
# old bare row.
python3 - "$results" <<'PY'
import statistics, sys
runs = {"old": {}, "new": {}}  # label -> round -> row -> ms (a row's first line in a run)
for line in open(sys.argv[1]):
    label, round_, row, ms = line.rstrip("\n").split("\t")
    runs[label].setdefault(round_, {}).setdefault(row, float(ms))
runs = {label: list(by_round.values()) for label, by_round in runs.items()}
def stats(label, row):
    v = [r[row] for r in runs[label] if row in r]
    m = statistics.median(v)
    return m, f"{m:.2f} ({min(v):.2f} to {max(v):.2f}, {100 * (max(v) - min(v)) / m:.0f} %)"
rows = list(runs["new"][0]) + [r for r in runs["old"][0] if r not in runs["new"][0]]
print(f"{len(runs['old'])} runs of each, medians of the runs' medians (spread of the runs)\n")
print("| row | old ms | new ms | new / old |\n|---|---|---|---|")
bare = stats("old", next(iter(runs["old"][0])))[0]
for row in rows:
    has_old, has_new = row in runs["old"][0], row in runs["new"][0]
    o = stats("old", row) if has_old else (bare, "-")
    n = stats("new", row) if has_new else (None, "-")
    ratio = f"{n[0] / o[0]:.3f}" if has_new else "-"
    if has_new and not has_old:
        ratio += " (against old bare)"
    print(f"| {row} | {o[1]} | {n[1]} | {ratio} |")
PY
