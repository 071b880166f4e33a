#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs bench_scale one row a process (the peak resident set is per process) and
# prints the markdown table of benchmark/README.md, "Scale".
#   benchmark/scale.sh [BUILD_DIR] [FILTER]   (FILTER: a regex on the row names)
set -euo pipefail
build=${1:-build}
filter=${2:-.}
bin="$build/bin/bench_scale"
[[ -x "$bin" ]] || { echo "scale.sh: no $bin (cmake --build $build --target bench_scale)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mapfile -t rows < <("$bin" --benchmark_list_tests | grep -E -- "$filter")
[[ ${#rows[@]} -gt 0 ]] || { echo "scale.sh: no row matches '$filter'" >&2; exit 2; }
echo "| points | level | nodes | threads | fit s (CPU s) | analysis s | report s (CPU s) | report / fit, CPU | guard's estimate MiB | peak MiB | peak / estimate |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for r in "${rows[@]}"; do
  json="$out/row.json"
  "$bin" --benchmark_filter="^${r}\$" --benchmark_out="$json" --benchmark_out_format=json >/dev/null 2>&1 ||
    { echo "| $r | failed |"; continue; }
  python3 - "$json" <<'PY'
import json, sys
b = json.load(open(sys.argv[1]))["benchmarks"][0]
name = b["name"].split("/")
arg = {k: v for k, v in (p.split(":") for p in name[1:] if ":" in p)}
print("| {} | {} | {} | {} | {:.2f} ({:.2f}) | {:.2f} | {:.2f} ({:.2f}) | {:.2f} | {:.0f} | {:.0f} | {:.2f} |".format(
    arg["points"], int(b["level"]), int(b["nodes"]), arg["threads"], b["fit_s"], b["fit_cpu_s"], b["model_s"],
    b["report_s"], b["report_cpu_s"], b["report_cpu_ratio"], b["estimate_MiB"], b["peak_MiB"],
    b["peak_over_estimate"]))
PY
done
