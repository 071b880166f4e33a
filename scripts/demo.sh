#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The demo for the core: installs dependencies, builds the teaching examples in
# build/ (Release) and prints their tables (a function analysed and synthesised
# level by level; the four weightings compared). To be replaced by the full
# point-cloud pipeline.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
# only the examples: the demo needs nothing else
cmake --build build -j"$jobs" --target hierarchy_to_off transform_function compare_weightings
echo
echo "== transform_function: a function on the sphere, level by level (spherical-area weights)"
./build/bin/transform_function
echo
echo "== compare_weightings: uniform, planar, spherical, exact on the same data"
./build/bin/compare_weightings
