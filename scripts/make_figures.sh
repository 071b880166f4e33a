#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The user manual's figures, doc/Spherical_wavelet/fig/*.png, from the examples
# and the command-line tool: they write meshes into a temporary directory, f3d
# renders each under xvfb-run, gnuplot puts the renders side by side with their
# titles, and each PNG is written atomically (a temporary sibling renamed over it).
#
# Usage: scripts/make_figures.sh [BUILD_DIR]      (default: build)
#
# Needs in BUILD_DIR: the examples and the tool (configure with
# -DSPHERICAL_WAVELET_BUILD_TOOLS=ON; cmake --build BUILD_DIR --target
# spherical_wavelet 01_hierarchy 04_levels 05_weightings 06_denoise 07_simplify 08_label),
# and CGAL's meshes bunny00.off and bull.off in $SW_DATA_DIR/meshes or
# BUILD_DIR/data/data/meshes (unpacked here from Debian's libcgal-demo archive
# when it is installed); f3d and xvfb-run (scripts/install_deps.sh --demo) and
# gnuplot (scripts/install_deps.sh --study).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
[ -d "$build" ] || { echo "make_figures.sh: no build directory '$build'" >&2; exit 2; }
build=$(cd "$build" && pwd)
fig=$root/doc/Spherical_wavelet/fig

missing=()
for t in f3d xvfb-run gnuplot; do command -v "$t" >/dev/null || missing+=("$t"); done
if ((${#missing[@]})); then
  echo "make_figures.sh: missing ${missing[*]} (f3d, xvfb-run: scripts/install_deps.sh --demo;" \
       "gnuplot: scripts/install_deps.sh --study): no figure made" >&2
  exit 1
fi
exe() { # the path of a built program of BUILD_DIR, or a message and exit
  local p
  for p in "$build/bin/$1" "$build/examples/$1" "$build/tools/$1"; do [ -x "$p" ] && { echo "$p"; return; }; done
  echo "make_figures.sh: $1 is not built (cmake --build $build --target $1)" >&2
  exit 1
}
cli=$(exe spherical_wavelet)
for e in 01_hierarchy 04_levels 05_weightings 06_denoise 07_simplify 08_label; do exe "$e" >/dev/null; done

if [ -n "${SW_DATA_DIR:-}" ]; then
  # absolute: the examples run in temporary directories
  SW_DATA_DIR=$(cd "$SW_DATA_DIR" && pwd) || { echo "make_figures.sh: no directory SW_DATA_DIR='$SW_DATA_DIR'" >&2; exit 1; }
  export SW_DATA_DIR
fi
data=${SW_DATA_DIR:-$build/data/data}
archive=/usr/share/doc/libcgal-dev/data.tar.gz
for m in bunny00 bull; do
  [ -f "$data/meshes/$m.off" ] && continue
  if [ -z "${SW_DATA_DIR:-}" ] && [ -f "$archive" ]; then
    # unpacked aside, then moved: an interrupted run leaves no truncated mesh
    mkdir -p "$build/data/data/meshes"
    part=$(mktemp -d "$build/data/.unpack.XXXXXX")
    tar xzf "$archive" -C "$part" "data/meshes/$m.off"
    mv -f "$part/data/meshes/$m.off" "$build/data/data/meshes/$m.off"
    rm -rf "$part"
  else
    echo "make_figures.sh: CGAL's $data/meshes/$m.off is missing (scripts/install_deps.sh --demo)" >&2
    exit 1
  fi
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$fig"

# ply OFF PLY: an OFF mesh (vertices, polygons) as an ASCII PLY, which f3d draws
# with the color asked (its OFF importer keeps its own).
ply() {
  awk 'NR == 1 { next } /^#/ || NF == 0 { next }
       !n { nv = $1; nf = $2; n = 1; printf "ply\nformat ascii 1.0\nelement vertex %d\n", nv
            print "property double x\nproperty double y\nproperty double z"
            printf "element face %d\nproperty list uchar int vertex_indices\nend_header\n", nf; next }
       v < nv { print $1, $2, $3; v++; next }
       { print }' "$1" > "$2"
}
# render IN OUT.png WIDTH HEIGHT [f3d options]: white background, anti-aliased.
render() {
  local in=$1 out=$2 w=$3 h=$4
  shift 4
  case $in in *.off) ply "$in" "${in%.off}.render.ply"; in=${in%.off}.render.ply ;; esac
  xvfb-run -a f3d "$in" --output="$out" --resolution="$w,$h" --bg-color=1,1,1 --fxaa "$@" >/dev/null 2>&1 || true
  [ -s "$out" ] || { echo "make_figures.sh: f3d could not render $in" >&2; exit 1; }
}
# points OFF PLY: the vertices of an OFF mesh as a point cloud f3d can draw.
points() {
  awk 'NR == 1 { next } NR == 2 { n = $1; printf "ply\nformat ascii 1.0\nelement vertex %d\n", n
                                  print "property float x\nproperty float y\nproperty float z\nend_header"; next }
       NF >= 3 && c < n { print $1, $2, $3; c++ }' "$1" > "$2"
}
# compose NAME WIDTH HEIGHT ROWS COLS TITLE [PANEL_TITLE PANEL.png]...: the figure's
# title on top, the panels row by row in a grid, each with its title (a literal \n
# breaks a line; a panel "-" is left empty), then fig/NAME.png atomically.
compose() {
  local name=$1 width=$2 height=$3 rows=$4 cols=$5 title=$6 i=0
  shift 6
  {
    echo "set terminal pngcairo size $width,$height font 'DejaVu Sans,10' noenhanced"
    echo "set output '$tmp/$name.png'"
    echo "set multiplot"
    echo "unset border; unset tics; unset key"
    echo "set lmargin 0; set rmargin 0; set bmargin 0; set tmargin 2.6"
    echo "top = 28.0 / $height"
    echo "set label 1 \"$title\" at screen 0.5, screen 1 - top / 2 center font 'DejaVu Sans,12'"
    while (($#)); do
      if [ "$2" != - ]; then
        echo "set origin $((i % cols)).0 / $cols, (1 - top) * (1 - $((i / cols + 1)).0 / $rows)"
        echo "set size ratio -1 1.0 / $cols, (1 - top) / $rows"
        printf 'set title "%s"\nplot "%s" binary filetype=png with rgbimage\nunset label 1\n' "$1" "$2"
      fi
      i=$((i + 1))
      shift 2
    done
    echo "unset multiplot"
  } > "$tmp/$name.gp"
  gnuplot "$tmp/$name.gp"
  cp "$tmp/$name.png" "$fig/.$name.png.tmp" || { rm -f "$fig/.$name.png.tmp"; exit 1; }
  mv -f "$fig/.$name.png.tmp" "$fig/$name.png"
  echo "make_figures.sh: wrote doc/Spherical_wavelet/fig/$name.png ($(($(wc -c < "$fig/$name.png") / 1024)) KB)"
}
run() { # run DIR PROGRAM [ARGS]: a program in its own directory, output kept in DIR/stdout.txt
  local dir=$tmp/$1
  shift
  mkdir -p "$dir"
  (cd "$dir" && "$@" > stdout.txt)
}
colors=(--scalars=RGBA --comp=-2)        # a mesh's own vertex colors
face_colors=(--scalars=RGBA --cells --comp=-2) # a mesh's own face colors

# --- hierarchy_numbering.png: 01_hierarchy's numbering_0..2.ply, seen from facet 7
run h "$(exe 01_hierarchy)" 2
# facet 7's direction from level 0's face 7 (the PLY's 12 vertices, then its faces)
eye=$(awk '/end_header/ { h = 1; next } h && nv < 12 { x[nv] = $1; y[nv] = $2; z[nv] = $3; nv++; next }
           h && f++ == 7 { cx = x[$2] + x[$3] + x[$4]; cy = y[$2] + y[$3] + y[$4]; cz = z[$2] + z[$3] + z[$4]
                           n = sqrt(cx * cx + cy * cy + cz * cz); printf "%.6f,%.6f,%.6f", cx / n, cy / n, cz / n }' \
      "$tmp/h/numbering_0.ply")
scaled() { awk -v e="$1" -v s="$2" 'BEGIN { split(e, c, ","); printf "%.6f,%.6f,%.6f", s * c[1], s * c[2], s * c[3] }'; }
for i in 0 1 2; do
  render "$tmp/h/numbering_$i.ply" "$tmp/h/n$i.png" 420 420 "${face_colors[@]}" --edges \
    --camera-position="$(scaled "$eye" 4.5)" --camera-focal-point=0,0,0 --camera-view-up=0,0,1
done
compose hierarchy_numbering 1000 400 1 3 "the children of facet k of level j are the facets 4k+l, l = 0..3, of level j+1 (01_hierarchy)" \
  "level 0\nfacet k = 7" "$tmp/h/n0.png" \
  "level 1: its children 28..31\n28 red (l = 0), 29 blue, 30 green, 31 yellow" "$tmp/h/n1.png" \
  "level 2: their children 112..127\nin their parent's color, shaded by l" "$tmp/h/n2.png"

# --- weightings_facet.png: 05_weightings' weights_<name>.ply, facet 7's children up close
run w "$(exe 05_weightings)"
panels=()
for n in uniform planar spherical exact; do
  render "$tmp/w/weights_$n.ply" "$tmp/w/$n.png" 400 400 "${face_colors[@]}" --edges \
    --camera-position="$(scaled "$eye" 3.0)" --camera-focal-point="$(scaled "$eye" 0.85)" --camera-view-up=0,0,1
  # "spherical children at level 1: w0 w1 w2 w3" in the example's output
  wt=$(awk -v n="$n" '$1 == n && $5 == "1:" { printf "central %.4f, corners %.4f", $6, $7 }' \
       "$tmp/w/stdout.txt")
  panels+=("$n\n$wt" "$tmp/w/$n.png")
done
compose weightings_facet 1000 330 1 4 "the weights w_l of the 4 children of facet 7 of level 0 (05_weightings; blue 0.21, white 0.25, red 0.29)" \
  "${panels[@]}"

# --- fitted_levels.png: bull's vertices and 04_levels' level_0..4.off
run l "$(exe 04_levels)"
points "$data/meshes/bull.off" "$tmp/l/cloud.ply"
render "$tmp/l/cloud.ply" "$tmp/l/cloud.png" 400 300 --point-size=2 --color=0.2,0.3,0.6
panels=("bull.off: 6200 points" "$tmp/l/cloud.png")
J=$(awk '/^wrote level_0.off/ { sub(/level_/, "", $4); sub(/\.off/, "", $4); print $4 }' "$tmp/l/stdout.txt")
for ((j = 0; j <= J; ++j)); do
  render "$tmp/l/level_$j.off" "$tmp/l/level_$j.png" 400 300 --color=0.85,0.78,0.65
  panels+=("level $j: $((20 * 4 ** j)) triangles" "$tmp/l/level_$j.png")
done
compose fitted_levels 1000 600 2 3 "CGAL's bull.off (its vertices) and the levels of detail of its model (04_levels)" "${panels[@]}"

# --- matching.png: the paper's deformable model on a cone's tip (paper Fig. 4),
# directional (eq. 11) against Euclidean matching, by the tool
mkdir -p "$tmp/m"
# 8000 points, area-uniform, on a cone of radius 0.5 and height 2 closed by its base
# disk (synthetic_shapes.h's Arrow_tip; Park-Miller's generator: the same cloud with every awk)
awk 'BEGIN { s = 12345; M = 2147483647; pi = 3.141592653589793; R = 0.5; H = 2
             lat = pi * R * sqrt(R * R + H * H); base = pi * R * R
             for (i = 0; i < 8000; i++) {
               s = (16807 * s) % M; u = s / M; s = (16807 * s) % M; v = s / M; s = (16807 * s) % M; w = s / M
               if (u * (lat + base) < lat) { t = sqrt(v); r = R * t; z = 1.5 - H * t } else { r = R * sqrt(v); z = -0.5 }
               printf "%.9f %.9f %.9f\n", r * cos(2 * pi * w), r * sin(2 * pi * w), z } }' > "$tmp/m/cone.xyz"
for mt in directional euclidean; do
  "$cli" fit "$tmp/m/cone.xyz" -o "$tmp/m/$mt.swm" --method paper --matching "$mt" --level 4 --no-report --quiet
  "$cli" surface "$tmp/m/$mt.swm" -o "$tmp/m/$mt.off" --quiet
  render "$tmp/m/$mt.off" "$tmp/m/$mt.png" 400 500 --up=+Z --color=0.85,0.78,0.65 --camera-elevation-angle=10 \
    --camera-view-angle=24
done
awk 'BEGIN { print "OFF" } { n++; p[n] = $0 } END { print n, 0, 0; for (i = 1; i <= n; i++) print p[i] }' \
  "$tmp/m/cone.xyz" > "$tmp/m/cone.off"
points "$tmp/m/cone.off" "$tmp/m/cloud.ply"
render "$tmp/m/cloud.ply" "$tmp/m/cloud.png" 400 500 --up=+Z --point-size=2 --color=0.2,0.3,0.6 --camera-elevation-angle=10 \
  --camera-view-angle=24
compose matching 1000 450 1 3 "the paper's deformable model at level 4 on a cone's cloud (spherical_wavelet fit --method paper; paper Fig. 4)" \
  "the cloud: 8000 points" "$tmp/m/cloud.png" "--matching euclidean (nearest point)" "$tmp/m/euclidean.png" \
  "--matching directional (eq. 11)" "$tmp/m/directional.png"

# --- denoise.png: 06_denoise's noisy vase, and after zeroing and thresholding
run d "$(exe 06_denoise)"
for n in noisy zeroed thresholded; do
  render "$tmp/d/$n.off" "$tmp/d/$n.png" 400 500 --up=+Z --color=0.85,0.78,0.65 --camera-elevation-angle=20 \
    --camera-view-angle=21
done
compose denoise 1000 450 1 3 "the level-5 model of a vase's cloud with noise 0.5 % of its diagonal (06_denoise)" \
  "unfiltered" "$tmp/d/noisy.png" "details of levels 3 and 4 zeroed\n(paper Fig. 11c)" "$tmp/d/zeroed.png" \
  "automatic threshold (universal, hard)" "$tmp/d/thresholded.png"

# --- fusion_pattern.png: 07_simplify's active facets by level and its crack-free surface
run f "$(exe 07_simplify)"
view=(--up=+Z --camera-azimuth-angle=35 --camera-elevation-angle=35)
render "$tmp/f/fusion_pattern.ply" "$tmp/f/pattern.png" 500 400 "${face_colors[@]}" --edges "${view[@]}"
render "$tmp/f/fused_surface.off" "$tmp/f/surface.png" 500 400 --edges --color=0.85,0.78,0.65 "${view[@]}"
compose fusion_pattern 1000 460 1 2 "selective fusion of a box's level-5 model, rugosity threshold 0.01 (07_simplify; paper Fig. 13)" \
  "the active facets, by level:\n1 blue, 2 cyan, 3 green, 4 yellow, 5 red" "$tmp/f/pattern.png" \
  "the closed, crack-free surface\n($(awk '/^wrote fused_surface.off/ { sub(/\(/, "", $3); print $3 }' "$tmp/f/stdout.txt") triangles)" \
  "$tmp/f/surface.png"

# --- label_runs.png: 08_label's amphora colored by the trend of its runs, and its
# slices' sizes (the example's output) in the same colors (paper Fig. 14)
run a "$(exe 08_label)"
render "$tmp/a/label_runs.ply" "$tmp/a/amphora.png" 400 560 "${colors[@]}" --up=+Z --camera-elevation-angle=15
# slice, radius, color of its run's trend (the colors of 08_label)
awk '/^slice tags/ { getline; for (i = 1; i <= NF; i++) r[i - 1] = substr($i, 2); n = NF }
     /^description 0:/ { while (match($0, /\[[0-9]+\.\.[0-9]+ [a-z]+\]/)) {
                           split(substr($0, RSTART + 1, RLENGTH - 2), t, /\.\.| /); $0 = substr($0, RSTART + RLENGTH)
                           for (k = t[1]; k <= t[2]; k++) tr[k] = t[3] } }
     END { c["constant"] = 15777320; c["increasing"] = 15094834; c["decreasing"] = 2649810
           c["convex"] = 3975760; c["concave"] = 9848490
           for (k = 0; k < n; k++) print k, r[k], c[tr[k]] }' "$tmp/a/stdout.txt" > "$tmp/a/slices.dat"
gnuplot <<GP
set terminal pngcairo size 420,560 font 'DejaVu Sans,10' noenhanced
set output '$tmp/a/slices.png'
set xlabel "slice's equivalent radius"; set ylabel 'slice, bottom to top'
set xrange [0:*]; set yrange [-1:$(wc -l < "$tmp/a/slices.dat")]; unset key
set style fill solid 1.0 noborder
plot '$tmp/a/slices.dat' using (\$2 / 2):1:(\$2 / 2):(0.42):3 with boxxyerror lc rgb variable
GP
label=$(awk '/^global label:/ { sub(/^global label: /, ""); print }' "$tmp/a/stdout.txt")
compose label_runs 900 600 1 2 "an amphora's label (08_label): $label" \
  "level-4 model, colored by the trend of each run:\nincreasing red, decreasing blue, constant yellow" "$tmp/a/amphora.png" \
  "the 40 slices' sizes, colored the same" "$tmp/a/slices.png"

# --- pipeline.png: bunny00's vertices through every stage, by the tool and 08_label
mkdir -p "$tmp/p"
points "$data/meshes/bunny00.off" "$tmp/p/cloud.ply"
"$cli" fit "$data/meshes/bunny00.off" -o "$tmp/p/bunny.swm" --no-report --quiet
"$cli" surface "$tmp/p/bunny.swm" --all-levels "$tmp/p" --quiet
"$cli" surface "$tmp/p/bunny.swm" --wireframe -o "$tmp/p/dome.off" --level 3 --quiet
"$cli" denoise "$tmp/p/bunny.swm" -o "$tmp/p/denoised.swm" --zero-levels 4 --quiet
"$cli" surface "$tmp/p/denoised.swm" -o "$tmp/p/denoised.off" --quiet
"$cli" simplify "$tmp/p/bunny.swm" -o "$tmp/p/simplified.off" --target-faces 2000 --quiet
run p/label "$(exe 08_label)" "$data/meshes/bunny00.off"
render "$tmp/p/cloud.ply" "$tmp/p/cloud.png" 400 300 --point-size=1 --color=0.2,0.3,0.6
render "$tmp/p/dome.off" "$tmp/p/dome.png" 400 300 --edges --color=0.85,0.78,0.65
for j in 1 3; do render "$tmp/p/level_$j.off" "$tmp/p/level_$j.png" 400 300 --color=0.85,0.78,0.65; done
render "$tmp/p/denoised.off" "$tmp/p/denoised.png" 400 300 --color=0.85,0.78,0.65
render "$tmp/p/simplified.off" "$tmp/p/simplified.png" 400 300 --edges --color=0.85,0.78,0.65
render "$tmp/p/label/label_runs.ply" "$tmp/p/label.png" 400 300 "${colors[@]}"
plabel=$(awk '/^global label:/ { print $3 }' "$tmp/p/label/stdout.txt")
compose pipeline 1000 440 2 4 "CGAL's bunny00.off (37706 vertices): cloud, fitted dome, levels of detail, then denoise, simplify, label" \
  "1. the cloud" "$tmp/p/cloud.png" "2. the fitted dome (level 3 shown)" "$tmp/p/dome.png" \
  "3. level of detail 1" "$tmp/p/level_1.png" "3. level of detail 3" "$tmp/p/level_3.png" \
  "4. denoised (level 4's details zeroed)" "$tmp/p/denoised.png" \
  "4. simplified: selective fusion\nto 2000 triangles" "$tmp/p/simplified.png" \
  "4. labelled $plabel\n(slices colored by their run's trend)" "$tmp/p/label.png"
