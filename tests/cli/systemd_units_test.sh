#!/bin/bash
# ctest cli.systemd_units: fills the unit templates with this build's paths and checks
# them with `systemd-analyze verify` (directives, ExecStart executable, dependencies);
# then checks that the station unit's command line is one `crewsim station` accepts.
# usage: systemd_units_test.sh CREWSIM_EXE SOURCE_DIR
set -euo pipefail
exe=$1
src=$2
if ! command -v systemd-analyze >/dev/null; then
  echo "SKIP: systemd-analyze is not installed (Debian package systemd); the unit files are not checked"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/units" "$work/conf"
cp "$src/deploy/systemd/station.conf.example" "$work/conf/station-team-2.conf"
cp "$src/deploy/systemd/session.conf.example" "$work/conf/session.conf"
for t in "$src"/deploy/systemd/*.service.in; do
  out="$work/units/$(basename "${t%.in}")"
  sed -e "s|@CREWSIM_BINDIR@|$(dirname "$exe")|g" -e "s|@CREWSIM_CONFDIR@|$work/conf|g" \
      -e "s|@CREWSIM_DOCDIR@|$src/docs|g" -e "s|@CREWSIM_DEPLOYDIR@|$src/deploy|g" "$t" > "$out"
  if grep -n '@[A-Z_]*@' "$out"; then echo "FAIL: unfilled placeholder in $out"; exit 1; fi
done
# Instances as an operator would enable them.
cp "$work/units/crewsim-station@.service" "$work/units/crewsim-station@team-2.service"
cp "$work/units/crewsim-integrator@.service" "$work/units/crewsim-integrator@team.service"
# The crewsim binary is called "crewsim" in the units.
[ "$(basename "$exe")" = crewsim ] || { echo "FAIL: expected the crewsim executable, got $exe"; exit 1; }
cd "$work/units"
log=$(systemd-analyze verify --man=no ./crewsim-station@team-2.service ./crewsim-integrator@team.service \
        ./crewsim-race.service ./crewsim-opponents.service 2>&1) || { echo "$log"; echo "FAIL: systemd-analyze verify"; exit 1; }
# Anything it prints about our units is a finding (it also warns about the host's own units).
if echo "$log" | grep -E "crewsim-[a-z0-9@-]+\.service"; then echo "FAIL: systemd-analyze warnings above"; exit 1; fi
# The station's ExecStart, expanded with its environment file, parses as `crewsim station`
# arguments (--help after them: the parser checks every flag and exits 0).
set -a; . "$work/conf/station-team-2.conf"; set +a
"$exe" station --session "$CREWSIM_SESSION" --crew "$CREWSIM_CREW" --seat "$CREWSIM_SEAT" --help >/dev/null
for want in '^Restart=on-failure$' '^RestartSec=2$' '^KillSignal=SIGINT$'; do
  grep -q "$want" "$work/units/crewsim-station@.service" || { echo "FAIL: station unit lacks $want"; exit 1; }
done
echo "PASS: 4 units verified ($(systemd-analyze --version | head -1))"
