#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds,
# and runs a local team session (deploy/sessions/local-4x.yaml): a 4x whose
# four seats are four station processes (synthetic rowers with different
# bodies and rhythm), its crew-boat integrator, a pace boat and a model crew,
# racing 1000 m over DDS on this machine's loopback network. The results are
# printed at the finish (about 4 minutes: the race runs in real time).
# Pass --dds cyclonedds to run the session on Cyclone DDS instead of Fast DDS.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec ./build/release/services/crewsim/crewsim launch deploy/sessions/local-4x.yaml "$@"
