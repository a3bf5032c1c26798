#!/usr/bin/env bash
# Builds the HTML manual (user manual and reference) with doxygen, and fails on
# any doxygen warning.
# Usage: scripts/doc.sh [OUTPUT_DIR]   (default: build/doc; the manual is OUTPUT_DIR/html/index.html)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$root/build/doc}
mkdir -p "$out"
out=$(cd "$out" && pwd)
if ! command -v doxygen >/dev/null; then
  echo "error: doxygen not found (Debian package doxygen; scripts/setup.sh installs it)" >&2
  exit 2
fi
log=$out/doxygen_warnings.log
rm -f "$log"
status=0
GSS_SOURCE_DIR=$root GSS_DOC_OUTPUT=$out doxygen "$root/doc/Gaussian_sphere_sampling/Doxyfile" || status=$?
if [ "$status" -ne 0 ] || [ -s "$log" ]; then
  [ -s "$log" ] && cat "$log" >&2
  echo "error: doxygen failed (exit $status) or warned; see $log" >&2
  exit 1
fi
echo "manual: $out/html/index.html"
