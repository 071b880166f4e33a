#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Side-by-side pictures of the fitting suite: for each shape, ours started from
# the alpha wrap (level 4; the tool's default), ours started from the sphere
# (level 4), ours with the paper's deformable model (level 4), Open3D's
# screened Poisson and CGAL's Poisson, from the clean vertex cloud, into
# doc/images/fit_<shape>.png. Runs benchmark/bench_fit_suite with --write-dir first.
# Usage: scripts/render_fit_comparison.sh [shape ...]   (default: bunny00 bull cow hand armadillo)
set -euo pipefail
cd "$(dirname "$0")/.."
shapes=("$@")
((${#shapes[@]})) || shapes=(bunny00 bull cow hand armadillo)
./scripts/install_deps.sh --demo --bench
archive=/usr/share/doc/libcgal-dev/data.tar.gz
mkdir -p build/data
[[ -d build/data/data/meshes ]] || tar xzf "$archive" -C build/data data/meshes
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc 2>/dev/null || echo 2)" --target bench_fit_suite
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
list=$(IFS=,; echo "${shapes[*]}")
./build/bin/bench_fit_suite --shapes "$list" --write-dir "$dir" >/dev/null
for s in "${shapes[@]}"; do
  files=("$dir/${s}_clean_ours_wr_l4.off" "$dir/${s}_clean_ours_sa_l4.off" "$dir/${s}_clean_ours_dm_l4.off")
  [[ -f "$dir/${s}_clean_open3d_poisson.off" ]] && files+=("$dir/${s}_clean_open3d_poisson.off")
  files+=("$dir/${s}_clean_cgal_poisson.off")
  ./scripts/render_levels.sh "doc/images/fit_${s}.png" "${files[@]}"
done
