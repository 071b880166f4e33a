#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzzes the package's readers (test/fuzz/README.md): builds the libFuzzer
# harnesses with clang++, ASan and UBSan in build-fuzz/, then runs each for a
# bounded time from its seed corpus and every past reproducer. Fails on any
# finding (crash, sanitizer report, undocumented exception, failed harness
# check, input slower than 10 s, leak, more than 2 GB); the input is left in
# build-fuzz/artifacts/HARNESS/ (emptied at each run). Skips with a note
# (exit 0) when clang++ or libFuzzer is missing.
# Usage: scripts/fuzz.sh [--seconds S] [HARNESS...]
#   S: seconds per harness (default 60, or $SW_FUZZ_SECONDS)
#   HARNESS: xyz ply off model (default: all)
# New inputs found along the way accumulate in build-fuzz/corpus/HARNESS/.
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${SW_FUZZ_SECONDS:-60}
harnesses=()
while (($#)); do
  case "$1" in
    --seconds) seconds=${2:?--seconds needs a value}; shift 2 ;;
    -h|--help) sed -n '3,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    xyz|ply|off|model) harnesses+=("$1"); shift ;;
    *) echo "fuzz.sh: unknown argument '$1' (expected --seconds S or a harness: xyz ply off model)" >&2; exit 2 ;;
  esac
done
((${#harnesses[@]})) || harnesses=(xyz ply off model)
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: --seconds wants a whole number, not '$seconds'" >&2; exit 2; }

./scripts/install_deps.sh

build=build-fuzz
cxx=clang++
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' >"$probe/probe.cpp"
: >"$probe/err"
if ! command -v "$cxx" >/dev/null ||
   ! "$cxx" -fsanitize=fuzzer,address,undefined "$probe/probe.cpp" -o "$probe/probe" 2>"$probe/err"; then
  echo "fuzz.sh: SKIPPED: '$cxx' cannot build a libFuzzer program (install clang and libclang-rt-dev:" \
       "scripts/install_deps.sh does); no fuzzing done" >&2
  sed 's/^/  /' "$probe/err" >&2
  exit 0
fi

gen=()
command -v ninja >/dev/null && [[ ! -f "$build/CMakeCache.txt" ]] && gen=(-G Ninja)
jobs=$(nproc 2>/dev/null || echo 2)
t0=$SECONDS
cmake -S test/fuzz -B "$build" "${gen[@]}" -DCMAKE_CXX_COMPILER="$cxx" >/dev/null
cmake --build "$build" -j"$jobs" --target $(printf 'fuzz_%s ' "${harnesses[@]}")
echo "fuzz.sh: built in $((SECONDS - t0)) s"

# The harnesses' own options: a finding stops the run at once, with symbolised stacks.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1:check_initialization_order=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -n1 || true)
[[ -n "$symbolizer" ]] && export ASAN_SYMBOLIZER_PATH=$symbolizer

failed=()
summary=()
for h in "${harnesses[@]}"; do
  corpus=$build/corpus/$h
  artifacts=$build/artifacts/$h
  log=$build/logs/$h.log
  rm -rf "$artifacts"
  mkdir -p "$corpus" "$artifacts" "$(dirname "$log")"
  dirs=("$corpus" "test/fuzz/corpus/$h")
  [[ -d "test/fuzz/regressions/$h" ]] && dirs+=("test/fuzz/regressions/$h")
  opts=(-max_total_time="$seconds" -max_len=4096 -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
        -artifact_prefix="$artifacts/")
  [[ -f "test/fuzz/dict/$h.dict" ]] && opts+=(-dict="test/fuzz/dict/$h.dict")
  echo "fuzz.sh: $h: fuzzing for $seconds s (log: $log)"
  t0=$SECONDS
  rc=0
  "$build/bin/fuzz_$h" "${opts[@]}" "${dirs[@]}" >"$log" 2>&1 || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  line="$h: ${runs:-?} executions in $((SECONDS - t0)) s"
  if ((rc != 0)); then
    failed+=("$h")
    echo "fuzz.sh: $h: FINDING (exit $rc); the end of the log:" >&2
    tail -n 60 "$log" >&2
    for a in "$artifacts"/*; do
      [[ -f "$a" ]] || continue
      echo "fuzz.sh: $h: input $a; reproduce: $build/bin/fuzz_$h $a;" \
           "keep it: cp $a test/fuzz/regressions/$h/NAME" >&2
    done
    line+=", FINDING"
  else
    line+=", no finding"
  fi
  summary+=("$line")
done

printf 'fuzz.sh: %s\n' "${summary[@]}"
if ((${#failed[@]})); then
  echo "fuzz.sh: FAILED: findings in ${failed[*]}" >&2
  exit 1
fi
