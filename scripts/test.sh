#!/usr/bin/env bash
# Quick start, command 2: runs the whole test suite through ctest, after
# installing and building whatever is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
. scripts/common.sh
gss_prepare
ctest --test-dir build --output-on-failure -j "$(nproc)"
