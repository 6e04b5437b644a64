#!/usr/bin/env bash
# DDS Security overhead, secured against unsecured in the same run, per vendor:
#  1. a writer and a reader process (tests/security/security_peer) on rower_sample at
#     RATE Hz for SECONDS: one-way latency p50/p99 (arrival - header.t_source_ns) and the
#     CPU time (user + system) of each process; unsecured and secured runs alternate,
#     REPEATS times each;
#  2. a whole session (`crewsim launch`, 2x + pace boat over 60 m, recorder on): the CPU
#     time of every process together (user + system of launch and its children).
# Run inside a private network namespace (scripts/isolated.sh NAME bash ...) or on a quiet
# host; domains 114..117. Usage: bench_security.sh [BUILD_DIR] [RATE] [SECONDS] [REPEATS]
set -euo pipefail
BUILD=${1:-build/release}; RATE=${2:-1000}; SECONDS_=${3:-10}; REPEATS=${4:-3}
PEER=$BUILD/tests/security_peer; CREWSIM=$BUILD/services/crewsim/crewsim
export CREWSIM_SOURCE_DIR=${CREWSIM_SOURCE_DIR:-$PWD}
WORK=$(mktemp -d); trap 'rm -rf "$WORK"' EXIT
cat > "$WORK/s.yaml" <<YAML
session: bench-secure
dds: {vendor: fastdds, domain: 116, network: loopback}
crews:
  - id: duo
    boat: 2x
    seats:
      - {name: A, height_m: 1.80, mass_kg: 78}
      - {name: B, height_m: 1.88, mass_kg: 86}
opponents:
  - {id: fast, kind: pace, split_500m_s: 80}
races:
  - {id: heat, distance_m: 60, countdown_s: 3, lanes: [duo, fast], dnf_timeout_s: 5, max_duration_s: 60}
YAML
"$CREWSIM" pki init "$WORK/pki" --session "$WORK/s.yaml" > /dev/null
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<< "$2"; }
echo "date: $(date -u +%FT%TZ)  load: $(cut -d' ' -f1-3 /proc/loadavg)  rate: $RATE Hz  seconds: $SECONDS_"
printf "%-11s %-9s %-3s %10s %10s %10s %10s %9s\n" vendor mode run p50_us p99_us w_cpu_s r_cpu_s received
for vendor in fastdds cyclonedds; do
  dom=$([ $vendor = fastdds ] && echo 114 || echo 115)
  for run in $(seq 1 "$REPEATS"); do
    for mode in plain secured; do
      sec=""; [ $mode = secured ] && sec="--pki $WORK/pki"
      r=$("$PEER" --dds $vendor --domain $dom $sec --identity integrator-duo --partition crew.duo --read \
            --seconds $((SECONDS_ + 3)) 2>/dev/null | grep '^peer:' &
          sleep 1
          "$PEER" --dds $vendor --domain $dom $sec --identity station-duo-1 --partition crew.duo --write 100 \
            --rate "$RATE" --seconds "$SECONDS_" 2>/dev/null | grep '^peer:' > "$WORK/w.txt"; wait)
      w=$(cat "$WORK/w.txt")
      printf "%-11s %-9s %-3s %10s %10s %10s %10s %9s\n" $vendor $mode $run "$(field lat_p50_us "$r")" \
        "$(field lat_p99_us "$r")" "$(field cpu_s "$w")" "$(field cpu_s "$r")" "$(field received "$r")"
    done
  done
done
echo
printf "%-11s %-9s %10s %8s\n" vendor mode cpu_s exit
for vendor in fastdds cyclonedds; do
  for mode in plain secured; do
    sec=""; [ $mode = secured ] && sec="--pki $WORK/pki"
    rm -rf "$WORK/rec"
    TIMEFORMAT="%U %S"  # bash's time: user and system of launch and its children
    { time "$CREWSIM" launch "$WORK/s.yaml" --dds $vendor $sec \
        --domain $([ $vendor = fastdds ] && echo 116 || echo 117) --record "$WORK/rec" > "$WORK/l.txt" 2>&1 || true; } \
      2> "$WORK/t.txt"
    rc=$(grep -c "all processes stopped, exit 0" "$WORK/l.txt" || true)
    printf "%-11s %-9s %10s %8s\n" $vendor $mode "$(awk '{print $1 + $2}' "$WORK/t.txt")" "$([ "$rc" = 1 ] && echo ok || echo FAIL)"
  done
done
