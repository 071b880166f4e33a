#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds tests with GCC's AddressSanitizer and UndefinedBehaviorSanitizer
# (-fsanitize=address,undefined -fno-sanitize-recover=all, -O1 -g, assertions
# on) in build-asan/ and runs them. Any sanitizer report fails the run: every
# report stops its process and is also written to build-asan/sanitizer-logs/,
# so that a report from a child process (the command-line tool run by test_cli)
# or one a test did not look at still counts.
# By default: the tests of the readers, the model file and the command-line
# tool (test_input, test_model, test_cli with the tool) and the fuzz replays
# (fuzz.replay.*); --all adds every other test and the examples.
# Usage: scripts/sanitize.sh [--all]
set -euo pipefail
cd "$(dirname "$0")/.."

all=0
for arg in "$@"; do
  case "$arg" in
    --all) all=1 ;;
    -h|--help) sed -n '3,12p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "sanitize.sh: unknown option '$arg' (expected --all)" >&2; exit 2 ;;
  esac
done

./scripts/install_deps.sh
# CGAL's bunny00 for the test on real data (skipped when the archive is absent)
archive=/usr/share/doc/libcgal-dev/data.tar.gz
if ((all)) && [[ -f "$archive" && ! -f build-asan/data/data/meshes/bunny00.off ]]; then
  mkdir -p build-asan/data
  tar xzf "$archive" -C build-asan/data data/meshes/bunny00.off
fi

build=build-asan
jobs=$(nproc 2>/dev/null || echo 2)
san="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
examples=OFF
((all)) && examples=ON
gen=()
command -v ninja >/dev/null && [[ ! -f "$build/CMakeCache.txt" ]] && gen=(-G Ninja)
t0=$SECONDS
cmake -S . -B "$build" "${gen[@]}" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$san" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DSPHERICAL_WAVELET_BUILD_BENCHMARKS=OFF -DSPHERICAL_WAVELET_BUILD_EXAMPLES=$examples >/dev/null
if ((all)); then
  cmake --build "$build" -j"$jobs"
else
  cmake --build "$build" -j"$jobs" --target test_input test_model test_cli spherical_wavelet \
    fuzz_replay_xyz fuzz_replay_ply fuzz_replay_off fuzz_replay_model
fi
build_s=$((SECONDS - t0))
echo "sanitize.sh: built in $build_s s"

logs=$PWD/$build/sanitizer-logs
rm -rf "$logs"
mkdir -p "$logs"
common="halt_on_error=1:abort_on_error=1:disable_coredump=1:print_stacktrace=1"
export ASAN_OPTIONS="$common:detect_leaks=1:strict_string_checks=1:check_initialization_order=1:log_path=$logs/asan"
export UBSAN_OPTIONS="$common:log_path=$logs/ubsan"
symbolizer=$(command -v llvm-symbolizer || ls /usr/lib/llvm-*/bin/llvm-symbolizer 2>/dev/null | head -n1 || true)
[[ -n "$symbolizer" ]] && export ASAN_SYMBOLIZER_PATH=$symbolizer

# Tests of executables not built here are only placeholders (NAME_NOT_BUILT);
# the install check builds a consumer without the sanitizers.
t0=$SECONDS
rc=0
ctest --test-dir "$build" --output-on-failure -j"$jobs" -E '_NOT_BUILT$|^install\.consumer$' || rc=$?
test_s=$((SECONDS - t0))
echo "sanitize.sh: tests ran in $test_s s"

reports=("$logs"/*)
if [[ -e "${reports[0]}" ]]; then
  echo "sanitize.sh: FAILED: ${#reports[@]} sanitizer report(s):" >&2
  for r in "${reports[@]}"; do
    echo "==== $r" >&2
    cat "$r" >&2
  done
  exit 1
fi
if ((rc != 0)); then
  echo "sanitize.sh: FAILED: tests failed under the sanitizers" >&2
  exit 1
fi
echo "sanitize.sh: no sanitizer report (build $build_s s, tests $test_s s)"
