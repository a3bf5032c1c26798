#!/usr/bin/env bash
# Pictures for the documentation and the benchmark report, from our own runs:
#   <name>_approximation.png  the input beside its approximation, faces coloured by partition
#   <name>_persistence.png    the persistence of each vertex (viridis: dark 0, yellow 1)
# Usage (as root on Debian 12, after scripts/setup.sh): scripts/render.sh MESH [LEVEL [OUT_DIR]]
# Renders off-screen with Debian's f3d under xvfb-run; installs them (and
# imagemagick, to put the pictures side by side) when missing.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
mesh=${1:?usage: scripts/render.sh MESH [LEVEL [OUT_DIR]]}
level=${2:-2}
out=${3:-doc/Gaussian_sphere_sampling/fig}
missing=$(gss_missing_packages f3d xvfb xauth imagemagick)
if [ -n "$missing" ]; then
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $missing
fi
name=$(basename "${mesh%.*}")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"

render() {  # file png [extra f3d options]
  local file=$1 png=$2; shift 2
  xvfb-run -a f3d --output="$png" --resolution=640,480 --camera-azimuth-angle=30 \
    --camera-elevation-angle=20 "$@" "$file" >/dev/null 2>&1
}
./build/bin/gsa features "$mesh" "$work/input.ply" --level "$level" >/dev/null
./build/bin/gsa approximate "$mesh" "$work/output.ply" --level "$level" --patches "$work/patches.ply" --quiet >/dev/null
./build/bin/gsa persistence "$mesh" "$work/persistence.ply" --level "$level" --rotations 100 >/dev/null
render "$work/input.ply" "$work/input.png" -s -c -y
render "$work/patches.ply" "$work/patches.png" -s -c -y --edges
render "$work/persistence.ply" "$out/${name}_persistence.png" -s -y
convert "$work/input.png" "$work/patches.png" +append "$out/${name}_approximation.png"
echo "wrote $out/${name}_approximation.png and $out/${name}_persistence.png"
