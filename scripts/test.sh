#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The project's test command: installs dependencies, configures build/ (Release),
# builds everything and runs the whole test suite.
# With --clang: the same with Debian's clang++ in build-clang/ (tests and
# examples; the benchmarks are built by the GCC run).
# Usage: scripts/test.sh [--clang]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build
extra=()
for arg in "$@"; do
  case "$arg" in
    --clang) build=build-clang
             extra=(-DCMAKE_CXX_COMPILER=clang++ -DSPHERICAL_WAVELET_BUILD_BENCHMARKS=OFF) ;;
    -h|--help) sed -n '3,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "test.sh: unknown option '$arg' (expected --clang)" >&2; exit 2 ;;
  esac
done
./scripts/install_deps.sh --demo
# CGAL's meshes and kitten for the tests on real data (skipped when the archive is absent)
archive=/usr/share/doc/libcgal-dev/data.tar.gz
data=(data/meshes/bunny00.off data/meshes/bull.off data/meshes/armadillo.off data/meshes/camel.off data/meshes/diplodocus.off
      data/meshes/hand.off data/meshes/dino.off data/points_3/kitten.xyz)
missing=0
for f in "${data[@]}"; do [[ -f "$build/data/$f" ]] || missing=1; done
if [[ -f "$archive" ]] && ((missing)); then
  mkdir -p "$build/data"
  tar xzf "$archive" -C "$build/data" "${data[@]}"
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release "${extra[@]}"
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
