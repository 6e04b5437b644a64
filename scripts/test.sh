#!/usr/bin/env bash
# Every test on a fresh Debian 12 machine: installs what is missing, builds,
# and runs the whole ctest suite (unit, integration, CLI, DDS; the
# network-namespace tests need root and say so when skipped; Chromium is
# installed for the coach console's real-browser test), then the fuzz tests
# (scripts/fuzz.sh: a clang build in build/fuzz, each parser fuzzed for 14 s).
# Extra arguments go to ctest, e.g. `bash scripts/test.sh -L unit` for the fast
# tier alone (docs/operations.md, "Tests: the ctest tiers"); with any, the fuzz
# tests are left out.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --with-browser
bash scripts/build.sh
cd build/release
ctest --output-on-failure -j 2 --timeout 600 "$@"
cd ../..
if [ $# -eq 0 ]; then
  bash scripts/fuzz.sh
fi
