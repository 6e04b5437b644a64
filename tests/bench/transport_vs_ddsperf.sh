#!/usr/bin/env bash
# The transport benchmark against raw Cyclone DDS in the same run.
#
# The limit of what any DDS program gets from this machine is Cyclone's own `ddsperf`
# (cyclonedds-tools) with the project's loopback profile: two processes, reliable,
# `ping`/`pong` at 1 kHz for the round trip, `pub`/`sub` keep-all with 8 keys for the rate,
# payload SIZE octets (a RowerSample's CDR form is about 200). Then bench_transport runs
# every vendor pair on the same machine a few seconds later; the script prints each figure
# against the ddsperf reference as a ratio (docs/benchmarks.md, "DDS transport").
#   one-way latency: bench p50 / (ddsperf round-trip p50 / 2), the same for p99;
#   rate: bench samples/s / ddsperf samples/s.
# With a fourth argument `session`, the live-session latency (bench_session --latency, an 8+
# at 100 Hz per vendor, domains 224..229) is measured after the ddsperf round trip instead,
# and set against it: a station sample reaches the display through two DDS hops (station ->
# integrator -> display), about one round trip of raw DDS; the last hop alone against RTT/2.
# Run inside a private network namespace (scripts/isolated.sh NAME bash ...) or on a quiet
# host; domains 86..91 (ddsperf on 86 and 87, the four pairs on 88..91).
# Usage: transport_vs_ddsperf.sh [BUILD_DIR] [SECONDS] [SIZE] [transport|session]
set -euo pipefail
BUILD=${1:-build/release}; SECONDS_=${2:-6}; SIZE=${3:-200}; MODE=${4:-transport}
BENCH=$BUILD/tests/bench/bench_transport
command -v ddsperf > /dev/null || { echo "ddsperf not found (Debian cyclonedds-tools)" >&2; exit 1; }
SESSION_BENCH=$BUILD/tests/bench/bench_session
for b in "$BENCH" "$SESSION_BENCH"; do
  [ -x "$b" ] || { echo "$b not built (-DCREWSIM_BUILD_BENCHMARKS=ON)" >&2; exit 1; }
done
export CREWSIM_SOURCE_DIR=${CREWSIM_SOURCE_DIR:-$PWD}
export CYCLONEDDS_URI=file://$CREWSIM_SOURCE_DIR/deploy/network/cyclonedds/loopback.xml
WORK=$(mktemp -d); trap 'rm -rf "$WORK"; kill $(jobs -p) 2>/dev/null || true' EXIT

# Median of the numbers on stdin.
median() { sort -g | awk '{v[NR]=$1} END {if (NR == 0) print "nan"; else print (NR % 2 ? v[(NR+1)/2] : (v[NR/2]+v[NR/2+1])/2)}'; }

echo "date: $(date -u +%FT%TZ)  load: $(cut -d' ' -f1-3 /proc/loadavg)  seconds: $SECONDS_  size: $SIZE"
# 1. ddsperf round trip at 1 kHz: the per-second lines after the first.
ddsperf -i 86 -D $((SECONDS_ + 2)) pong > "$WORK/pong" 2>&1 &
sleep 0.5
ddsperf -i 86 -D "$SECONDS_" ping 1000Hz size "$SIZE" > "$WORK/ping" 2>&1 || true
wait
lat_lines=$(grep ' 50% ' "$WORK/ping" | tail -n +2 || true)
rtt50=$(sed -n 's/.* 50% \([0-9.]*\)us.*/\1/p' <<< "$lat_lines" | median)
rtt99=$(sed -n 's/.* 99% \([0-9.]*\)us.*/\1/p' <<< "$lat_lines" | median)
# 2. ddsperf rate: reliable keep-all, 8 keys, as fast as it goes; the full seconds only.
ddsperf -i 87 -D $((SECONDS_ + 2)) -k all -n 8 sub > "$WORK/sub" 2>&1 &
sleep 0.5
ddsperf -i 87 -D "$SECONDS_" -k all -n 8 pub size "$SIZE" > "$WORK/pub" 2>&1 || true
wait
rate=$(grep ' rate ' "$WORK/sub" | sed -n 's/.* rate \([0-9.]*\) kS\/s.*/\1/p' | awk '$1 > 0' | tail -n +2 | head -n -1 |
         median)
echo "ddsperf: round trip p50 ${rtt50} us, p99 ${rtt99} us (median of the per-second figures); rate ${rate} kS/s"
if [ "$MODE" = session ]; then
  "$SESSION_BENCH" --latency --seconds 15 --rate 100 | tee "$WORK/session"
  echo
  echo "| vendor | every sample -> state p50, / ddsperf RTT p50 | p99, / ddsperf RTT p99 | state write -> display p50, / ddsperf RTT/2 p50 |"
  echo "|---|---|---|---|"
  grep '^latency ' "$WORK/session" | while read -r line; do
    vendor=$(awk '{print $2}' <<< "$line")
    e50=$(sed -n 's/.*every sample p50 \([0-9.]*\) p99.*/\1/p' <<< "$line")
    e99=$(sed -n 's/.*every sample p50 [0-9.]* p99 \([0-9.]*\) max.*/\1/p' <<< "$line")
    hop=$(grep -A1 "^latency $vendor " "$WORK/session" | sed -n 's/.*state write -> display p50 \([0-9.]*\) p99.*/\1/p')
    awk -v v="$vendor" -v e50="$e50" -v e99="$e99" -v hop="$hop" -v r50="$rtt50" -v r99="$rtt99" \
      'BEGIN {printf "| %s | %.3f ms, %.1f | %.3f ms, %.2f | %.3f ms, %.1f |\n", v, e50, e50 * 1000 / r50,
              e99, e99 * 1000 / r99, hop, hop * 1000 / (r50 / 2)}'
  done
  exit 0
fi
# 3. bench_transport, every pair (latency at 1 kHz, then a keep-all burst).
"$BENCH" --latency-samples 5000 --seconds 3 --domain 88 | tee "$WORK/bench"
# 4. Ratios.
echo
echo "| writer -> reader | p50 one-way / ddsperf p50 RTT/2 | p99 one-way / ddsperf p99 RTT/2 | samples/s / ddsperf samples/s |"
echo "|---|---|---|---|"
grep -E '^\| (fastdds|cyclonedds) -> ' "$WORK/bench" | while IFS='|' read -r _ pair p50 p99 _ _ sps _; do
  awk -v pair="$pair" -v p50="$p50" -v p99="$p99" -v sps="$sps" -v r50="$rtt50" -v r99="$rtt99" -v rate="$rate" \
    'BEGIN {printf "|%s| %.2f (%d us / %.1f us) | %.2f (%d us / %.1f us) | %.3f (%d / %.0f) |\n", pair,
            p50 / (r50 / 2), p50, r50 / 2, p99 / (r99 / 2), p99, r99 / 2, sps / (rate * 1000), sps, rate * 1000}'
done
