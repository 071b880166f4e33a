#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Renders a strip of surfaces (OFF files, given coarse to fine or fine to coarse)
# side by side into one PNG with f3d under xvfb-run. Prints a note and exits 0
# when the renderer is missing: pictures are optional.
# Usage: scripts/render_levels.sh OUT.png A.off B.off ...
set -euo pipefail
out=$1; shift
if ! command -v f3d >/dev/null || ! command -v xvfb-run >/dev/null; then
  echo "render_levels.sh: f3d or xvfb-run missing: no picture (install f3d xvfb to get one)" >&2
  exit 0
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# Merge the meshes into one OFF, each shifted along x by 1.15 x the widest bounding box.
awk '
  function flush() {}
  FNR == 1 { file++; state = 0; next }                       # "OFF" header line (COFF etc. tolerated)
  /^#/ || NF == 0 { next }
  state == 0 { nv[file] = $1; nf[file] = $2; state = 1; vi = 0; next }
  state == 1 { x[file, vi] = $1; y[file, vi] = $2; z[file, vi] = $3;
               if (!(file in xmin) || $1 < xmin[file]) xmin[file] = $1;
               if (!(file in xmax) || $1 > xmax[file]) xmax[file] = $1;
               if (++vi == nv[file]) { state = 2; fi = 0 } next }
  state == 2 { line[file, fi++] = $0; next }
  END {
    w = 0; V = 0; F = 0
    for (f = 1; f <= file; f++) { if (xmax[f] - xmin[f] > w) w = xmax[f] - xmin[f]; V += nv[f]; F += nf[f] }
    print "OFF"; print V, F, 0
    for (f = 1; f <= file; f++) for (i = 0; i < nv[f]; i++)
      printf "%.9g %.9g %.9g\n", x[f, i] - xmin[f] + (f - 1) * 1.15 * w, y[f, i], z[f, i]
    base = 0
    for (f = 1; f <= file; f++) {
      for (i = 0; i < nf[f]; i++) {
        n = split(line[f, i], t, " "); s = t[1]
        for (k = 2; k <= t[1] + 1; k++) s = s " " (t[k] + base)
        print s
      }
      base += nv[f]
    }
  }' "$@" > "$tmp/strip.off"
n=$#
xvfb-run -a f3d "$tmp/strip.off" --output="$out" --resolution=$((240 * n)),300 --up=+Y \
  --camera-azimuth-angle=0 --camera-elevation-angle=10 --camera-view-angle=$((52 / n)) >/dev/null 2>&1 \
  || { echo "render_levels.sh: f3d failed: no picture" >&2; exit 0; }
echo "render_levels.sh: wrote $out"
