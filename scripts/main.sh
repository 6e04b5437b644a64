#!/usr/bin/env bash
# The main job on a fresh Debian 12 machine: installs what is missing, builds,
# and runs a local team session (deploy/sessions/local-4x.yaml): a 4x whose
# four seats are four station processes (synthetic rowers with different
# bodies and rhythm), its crew-boat integrator, a pace boat and a model crew,
# racing 1000 m over DDS on this machine's loopback network. The results are
# printed at the finish (about 4 minutes: the race runs in real time).
# The session is recorded (crewsim launch --record) into
# build/recordings/local-4x-<UTC time>/, and its race report (crewsim plot) is
# written there as report.svg, to open in a browser. While it runs, the coach
# console (crewsim gateway) serves the live race on a free loopback port; its
# address is printed at the start ("gateway | ... coach console at http://...").
# Pass --dds cyclonedds to run the session on Cyclone DDS instead of Fast DDS.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
crewsim=./build/release/services/crewsim/crewsim
recording="build/recordings/local-4x-$(date -u +%Y%m%dT%H%M%SZ)"
rc=0
"$crewsim" launch deploy/sessions/local-4x.yaml --record "$recording" --gateway 127.0.0.1:0 "$@" || rc=$?
if [ -f "$recording/manifest.yaml" ]; then
  "$crewsim" plot "$recording" || rc=$((rc == 0 ? 1 : rc))
  echo "recording: $recording (one CSV per topic; race report: $recording/report.svg)"
fi
exit "$rc"
