#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The weighting study (doc/weighting_study.md), end to end: installs what it
# needs (CGAL's data set, gnuplot), builds benchmark/weighting_study, runs it,
# draws its plots into doc/images/ and replaces the chapter's generated tables.
# About a minute on 2 cores once built.
# Usage: scripts/weighting_study.sh [BUILD_DIR]   (default: build)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath -m "${1:-$root/build}")
"$root/scripts/install_deps.sh" --study
# the study's real shapes (scripts/test.sh unpacks only some of the data set)
for m in bull camel armadillo bunny00; do
  if [[ ! -f "$build/data/data/meshes/$m.off" ]]; then
    mkdir -p "$build/data"
    tar xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$build/data" data/meshes
    break
  fi
done
[[ -f "$build/CMakeCache.txt" ]] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --target weighting_study -j "$(nproc)"
out="$build/weighting_study"
rm -rf "$out"
"$build/bin/weighting_study" --data "$build/data/data" --out "$out"
(cd "$out" && gnuplot plots.gp)
for p in weighting_linear weighting_nonlinear weighting_areas; do
  tmp=$(mktemp "$root/doc/images/.$p.XXXXXX")
  cp "$out/$p.png" "$tmp" && mv "$tmp" "$root/doc/images/$p.png"
done
# the chapter's tables: everything between the two markers is the program's output
chapter="$root/doc/weighting_study.md"
tmp=$(mktemp "$root/doc/.weighting_study.XXXXXX")
awk -v tables="$out/tables.md" '
  /<!-- generated tables: begin -->/ { print; while ((getline l < tables) > 0) print l; skip = 1; next }
  /<!-- generated tables: end -->/ { skip = 0 }
  !skip { print }' "$chapter" > "$tmp"
grep -q "generated tables: end" "$tmp" || { rm -f "$tmp"; echo "weighting_study.sh: markers missing in $chapter" >&2; exit 1; }
mv "$tmp" "$chapter"
echo "weighting_study.sh: tables in $chapter, plots in doc/images/weighting_*.png"
