#!/usr/bin/env bash
# Installs, builds and runs the whole default test suite (unit, integration, validation at
# coarse resolution). This is what CI runs (.ci/run).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j "$(nproc)" --timeout 900
