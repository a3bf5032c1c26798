#!/usr/bin/env bash
# Pictures of the stages of the approximation for the user manual, from our own
# runs (the manual's figures of the algorithm, after the paper's Figure 2):
#   <name>_classification.png  the input | its faces coloured by the Gauss triangle they pierce
#   <name>_features.png        the featureless regions | feature edges (black), feature vertices (red)
#   <name>_triangulation.png   the output of the first iteration | the converged output
#   <name>_levels.png          the converged output at levels 1, 2 and 3
# Usage (after scripts/setup.sh): scripts/render_stages.sh MESH.off [LEVEL [OUT_DIR]]
# MESH must be an ASCII OFF triangle mesh (the feature picture is assembled
# from it). Renders off-screen with Debian's f3d under xvfb-run, as render.sh does.
set -euo pipefail
cd "$(dirname "$0")/.."
mesh=${1:?usage: scripts/render_stages.sh MESH.off [LEVEL [OUT_DIR]]}
level=${2:-2}
out=${3:-doc/Gaussian_sphere_sampling/fig}
for tool in f3d xvfb-run convert; do
  if ! command -v "$tool" >/dev/null; then
    echo "error: $tool not found (Debian packages f3d xvfb xauth imagemagick; scripts/render.sh installs them)" >&2
    exit 2
  fi
done
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
name=$(basename "$mesh" .off)

view() {  # file png width height [extra f3d options]: one panel, all from the same camera
  local file=$1 png=$2 size=$3,$4; shift 4
  xvfb-run -a f3d --output="$png" --resolution="$size" --camera-azimuth-angle=60 \
    --camera-elevation-angle=25 --camera-view-angle=28 "$@" "$file" >/dev/null 2>&1
}
panel() { view "$1" "$2" 320 280 "${@:3}"; }

./build/bin/detect_features "$mesh" "$level" 0 "$work/gauss.ply" >/dev/null
./build/bin/gsa features "$mesh" "$work/partitions.ply" --level "$level" >/dev/null
./build/bin/gsa approximate "$mesh" "$work/first.off" --level "$level" --iterations 1 \
  --patches "$work/first.ply" --quiet >/dev/null
levels="1 2 3"
case " $levels " in *" $level "*) ;; *) levels="$levels $level" ;; esac  # each level run once
for l in $levels; do
  ./build/bin/gsa approximate "$mesh" "$work/final$l.off" --level "$l" --patches "$work/final$l.ply" \
    --quiet >/dev/null
done

# The feature picture as VTK polydata, which f3d draws with lines and points:
# the input's faces, one line per feature edge (from gsa's polylines) and one
# point per feature vertex, the endpoint of more than two feature edges.
awk '
FNR == NR {
  if ($0 ~ /^#/ || NF == 0 || (FNR == 1 && $1 == "OFF" && NF == 1)) next
  if (!counts) { if ($1 == "OFF") $1 = ""; $0 = $0; nv = $1; nf = $2; counts = 1; next }
  if (vi < nv) { point[vi++] = $1 " " $2 " " $3; next }
  if (fi < nf) { face[fi++] = $2 " " $3 " " $4 }
  next
}
{
  a = $2 " " $3 " " $4; b = $5 " " $6 " " $7
  from[ne] = a; to[ne++] = b
  if (!(a in id)) { id[a] = np; end[np++] = a }
  if (!(b in id)) { id[b] = np; end[np++] = b }
  degree[a]++; degree[b]++
}
END {
  print "# vtk DataFile Version 3.0"; print "feature edges and feature vertices"; print "ASCII"
  print "DATASET POLYDATA"; print "POINTS", nv + np, "double"
  for (i = 0; i < nv; i++) print point[i]
  for (i = 0; i < np; i++) print end[i]
  for (p in degree) if (degree[p] > 2) fv[nfv++] = p
  print "VERTICES", nfv, 2 * nfv; for (i = 0; i < nfv; i++) print 1, nv + id[fv[i]]
  print "LINES", ne, 3 * ne; for (i = 0; i < ne; i++) print 2, nv + id[from[i]], nv + id[to[i]]
  print "POLYGONS", nf, 4 * nf; for (i = 0; i < nf; i++) print 3, face[i]
  print "CELL_DATA", nfv + ne + nf; print "COLOR_SCALARS rgb 3"
  for (i = 0; i < nfv; i++) print "0.85 0.1 0.1"
  for (i = 0; i < ne; i++) print "0.05 0.05 0.05"
  for (i = 0; i < nf; i++) print "0.9 0.9 0.9"
}' "$mesh" "$work/partitions.polylines.txt" > "$work/features.vtk"

panel "$mesh" "$work/input.png"
panel "$work/gauss.ply" "$work/gauss.png" -s -c -y
panel "$work/partitions.ply" "$work/partitions.png" -s -c -y
panel "$work/features.vtk" "$work/features.png" -s -c -y --line-width 2 --point-size 6
panel "$work/first.ply" "$work/first.png" -s -c -y --edges
panel "$work/final$level.ply" "$work/final.png" -s -c -y --edges
for l in 1 2 3; do view "$work/final$l.ply" "$work/level$l.png" 240 210 -s -c -y --edges; done

convert "$work/input.png" "$work/gauss.png" +append "$out/${name}_classification.png"
convert "$work/partitions.png" "$work/features.png" +append "$out/${name}_features.png"
convert "$work/first.png" "$work/final.png" +append "$out/${name}_triangulation.png"
convert "$work/level1.png" "$work/level2.png" "$work/level3.png" +append "$out/${name}_levels.png"
echo "wrote $out/${name}_{classification,features,triangulation,levels}.png"
