#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The project's test command: installs dependencies, configures build/ (Release),
# builds everything and runs the whole test suite.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_deps.sh --demo
# CGAL's bunny00, bull and kitten for the tests on real data (skipped when the archive is absent)
archive=/usr/share/doc/libcgal-dev/data.tar.gz
if [[ -f "$archive" && ! ( -f build/data/data/meshes/bunny00.off && -f build/data/data/meshes/bull.off &&
                           -f build/data/data/points_3/kitten.xyz ) ]]; then
  mkdir -p build/data
  tar xzf "$archive" -C build/data data/meshes/bunny00.off data/meshes/bull.off data/points_3/kitten.xyz
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$jobs"
ctest --test-dir build --output-on-failure -j"$jobs"
