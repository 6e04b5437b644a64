#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds,
# and rows a 2000 m race of a default 8+ crew with `crewsim simulate`,
# writing the time series and the summary to out/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
mkdir -p out
./build/release/services/crewsim/crewsim simulate --boat 8+ --rate 36 --power 400 \
  --distance 2000 --out out/race.csv --summary out/race.json
