#!/usr/bin/env bash
# Configures and builds crewsim (Release, warnings as errors) in build/release.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release > build-configure.log 2>&1 || { cat build-configure.log; exit 1; }
rm -f build-configure.log
cmake --build --preset release -j 2
