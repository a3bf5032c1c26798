#!/usr/bin/env bash
# Quick start, command 1: on a fresh Debian 12 machine, as root, installs what is
# missing, builds in Release into build/ and runs the main job: the approximation of fandisk.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
gss_prepare
./build/bin/gsa approximate data/meshes/fandisk.off build/fandisk_approximation.off --level 2 --measure
