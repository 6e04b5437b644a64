#!/usr/bin/env bash
# Soak benchmark (issue 16; not CI): the README's local 4x session, run for a long wall time at
# a high --speed, watched every 10 s.
#
#   bash tests/bench/soak.sh [--duration MIN] [--speed X] [--domain N] [--dds VENDOR]
#                            [--jitter-delay S] [--csv FILE] [--interval S]
#
# Domain 230 by default (clear of the tests, 2..215, and the benchmarks, 220..229; the CLI
# takes 0..230). Run it inside a private network namespace (docs/benchmarks.md, "Soak"):
#   scripts/isolated.sh NAME bash tests/bench/soak.sh --duration 30
#
# It writes a session file of its own: deploy/sessions/local-4x.yaml with a race long enough
# for the wall duration at the speed (the team rows about 4.4 m/s; the race is planned at
# 5 m/s, so it is still on when the soak stops it), the pace boat, no model crew (ModelCrew
# computes its whole race when it starts and is limited to 20 km). It starts `crewsim launch`
# and every --interval s records the VmRSS of every process of the launch (from /proc), the
# integrator's accepted and late counters (its status heartbeat, `crewsim status`) and the
# 1-minute load average into the CSV. At the end it stops the launch (SIGINT, as Ctrl-C) and
# prints the verdict:
#   * memory: per process, the least-squares slope of RSS over the second half of the run, in
#     kB/min; limit: the growth that would add 1 % of the process's mean RSS over the whole
#     run (0.01 * mean_RSS / duration_min kB/min);
#   * late samples: late / (late + accepted) in each window, summed over the first and the last
#     third of the windows after a warm-up minute (reported, not judged); limit: last - first
#     <= first + 0.001 (not more than doubled, plus 0.1 percentage point for a quiet start).
# Exit 0 when both hold and the launch ran the whole duration, 1 otherwise, 2 on usage errors.
#
# The jitter buffer (--jitter-delay) is in session seconds, so at --speed X it gives the wall
# clock only 1/X of it: the default 30 ms is 3 ms of wall time at --speed 10, less than one
# scheduler slice on a loaded host. The default here is 0.03 s * X (capped at the allowed 0.5 s):
# the same 30 ms of wall-clock slack as a real-time session with the default buffer.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
crewsim="${CREWSIM:-$here/build/release/services/crewsim/crewsim}"
duration_min=30 speed=10 domain=230 dds=fastdds jitter="" interval_s=10
csv="soak-$(date -u +%Y%m%dT%H%M%SZ).csv"

usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [[ $# -gt 0 ]]; do
  case "$1" in
    --duration) duration_min="${2:?}"; shift 2 ;;
    --speed) speed="${2:?}"; shift 2 ;;
    --domain) domain="${2:?}"; shift 2 ;;
    --dds) dds="${2:?}"; shift 2 ;;
    --jitter-delay) jitter="${2:?}"; shift 2 ;;
    --csv) csv="${2:?}"; shift 2 ;;
    --interval) interval_s="${2:?}"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "soak: unknown argument '$1'" >&2; usage ;;
  esac
done
awk -v d="$duration_min" -v s="$speed" -v i="$interval_s" 'BEGIN { exit !(d >= 1 && d <= 120 && s >= 1 && s <= 20 && i >= 2 && i <= 60) }' \
  || { echo "soak: --duration must be 1..120 min, --speed 1..20, --interval 2..60 s" >&2; exit 2; }
[[ -x "$crewsim" ]] || { echo "soak: no crewsim at $crewsim (build first: bash scripts/build.sh)" >&2; exit 2; }
[[ -n "$jitter" ]] || jitter="$(awk -v s="$speed" 'BEGIN { j = 0.03 * s; if (j > 0.5) j = 0.5; printf "%.3f", j }')"
distance_m="$(awk -v d="$duration_min" -v s="$speed" 'BEGIN { printf "%d", d * 60 * s * 5.0 + 500 }')"
(( distance_m <= 100000 )) || { echo "soak: a race of $distance_m m is over the 100 km limit; lower --duration or --speed" >&2; exit 2; }

work="$(mktemp -d /tmp/crewsim-soak.XXXXXX)"
launcher=""
cleanup() {
  trap - EXIT INT TERM
  if [[ -n "$launcher" ]] && kill -0 "$launcher" 2>/dev/null; then
    kill -INT "$launcher" 2>/dev/null || true
    for _ in $(seq 1 150); do kill -0 "$launcher" 2>/dev/null || break; sleep 0.1; done
  fi
  # Whatever is left: the launcher's group and each child's own group (the launcher starts
  # every child in a process group of its own).
  if [[ -f "$work/launch.log" ]]; then
    for pid in $(grep -oE 'running \(pid [0-9]+' "$work/launch.log" | grep -oE '[0-9]+$' | sort -u); do
      # only a process of this launch (its command line names our session file), not a reused pid
      grep -qF "$work/soak-4x.yaml" "/proc/$pid/cmdline" 2>/dev/null && kill -KILL -- "-$pid" 2>/dev/null || true
    done
  fi
  [[ -n "$launcher" ]] && kill -KILL -- "-$launcher" 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM

# The session: local-4x with a long race, the pace boat, its own domain.
awk -v dist="$distance_m" -v dom="$domain" '
  /^opponents:/ { opp = 1 }
  /^races:/ { opp = 0 }
  opp && /^  - id: model/ { skip = 1 }
  skip && /^races:/ { skip = 0 }
  skip { next }
  /^  domain:/ { sub(/[0-9]+/, dom) }
  /^    distance_m:/ { sub(/[0-9]+/, dist) }
  /^    lanes:/ { $0 = "    lanes: [team, pace]" }
  { print }' "$here/deploy/sessions/local-4x.yaml" | sed 's/^session: local-4x/session: soak-4x/' > "$work/soak-4x.yaml"

echo "soak: $(date -u +%FT%TZ) duration ${duration_min} min, --speed $speed, --jitter-delay $jitter s, race $distance_m m, $dds domain $domain"
echo "soak: uptime at start: $(uptime)"
setsid "$crewsim" launch "$work/soak-4x.yaml" --dds "$dds" --domain "$domain" --speed "$speed" \
  --jitter-delay "$jitter" > "$work/launch.log" 2>&1 &
launcher=$!

# name -> newest pid, from the launcher's "launch | NAME  running (pid N)" lines.
pids() { grep -oE '^launch \| [^ ]+ +running \(pid [0-9]+' "$work/launch.log" | awk '{ p[$3] = $6 } END { for (n in p) print n, p[n] }' | sort; }
rss_kb() { awk '/^VmRSS:/ { print $2 }' "/proc/$1/status" 2>/dev/null || echo NA; }
# "accepted A late L" of the team's integrator, from its heartbeat.
counters() {
  timeout 8 "$crewsim" status --dds "$dds" --domain "$domain" 2>/dev/null \
    | grep -oE 'team: accepted [0-9]+, late [0-9]+' | head -1 | awk '{ gsub(/,/, ""); print $3, $5 }'
}

# Wait (bounded) for the 7 processes (race, opponents, integrator, 4 stations).
for _ in $(seq 1 120); do
  (( $(pids | wc -l) >= 7 )) && break
  kill -0 "$launcher" 2>/dev/null || break
  sleep 0.5
done
mapfile -t names < <(pids | awk '{ print $1 }')
(( ${#names[@]} >= 7 )) || { echo "soak: the launch did not start its 7 processes:"; tail -20 "$work/launch.log"; exit 1; }
{ printf 'time_s'; for n in "${names[@]}"; do printf ',rss_kB_%s' "${n//\//_}"; done; printf ',accepted,late,load1\n'; } > "$csv"

t0=$(date +%s.%N)
end=$(awk -v t="$t0" -v d="$duration_min" 'BEGIN { printf "%.0f", t + d * 60 }')
n_samples=$(( duration_min * 60 / interval_s + 1 ))
ran_out=0
for k in $(seq 0 $((n_samples - 1))); do
  kill -0 "$launcher" 2>/dev/null || { ran_out=1; break; }
  due=$(awk -v t="$t0" -v k="$k" -v i="$interval_s" 'BEGIN { printf "%.3f", t + k * i }')
  now=$(date +%s.%N)
  awk -v a="$now" -v b="$due" 'BEGIN { exit !(b > a) }' && sleep "$(awk -v a="$now" -v b="$due" 'BEGIN { printf "%.3f", b - a }')"
  t=$(awk -v a="$(date +%s.%N)" -v b="$t0" 'BEGIN { printf "%.1f", a - b }')
  declare -A cur=()
  while read -r n p; do cur[$n]=$p; done < <(pids)
  row="$t"
  for n in "${names[@]}"; do row+=",$(rss_kb "${cur[$n]:-0}")"; done
  c="$(counters)"; [[ -n "$c" ]] || c="NA NA"
  read -r acc late <<< "$c"
  row+=",$acc,$late,$(cut -d' ' -f1 /proc/loadavg)"
  echo "$row" >> "$csv"
  (( $(date +%s) < end )) || break
done
echo "soak: uptime at end:   $(uptime)"
restarts=$(grep -cE 'restart [0-9]+ of' "$work/launch.log" || true)

# Stop the launch as Ctrl-C does; its processes print their counters lines.
kill -INT "$launcher" 2>/dev/null || true
for _ in $(seq 1 150); do kill -0 "$launcher" 2>/dev/null || break; sleep 0.1; done
grep -E 'counters: integrator team|counters: station|Results|^race \| [0-9 ]+ +[0-9]+ +[a-z]' "$work/launch.log" || true
echo "soak: CSV $csv; $restarts restarts; the launch $([[ $ran_out == 1 ]] && echo "ENDED EARLY" || echo "ran the whole duration")"
tail -5 "$work/launch.log" | sed 's/^/soak: launch log: /'

# Verdict, from the CSV.
awk -F, -v dur="$duration_min" -v ran_out="$ran_out" '
  NR == 1 { for (i = 2; i <= NF - 3; i++) name[i] = substr($i, 8); ncol = NF; next }
  { n++; t[n] = $1 / 60; for (i = 2; i <= ncol - 3; i++) r[n, i] = $i; acc[n] = $(ncol - 2); late[n] = $(ncol - 1); load[n] = $ncol }
  END {
    ok = !ran_out
    if (n < 9) { print "soak: verdict: too few samples (" n ")"; exit 1 }
    printf "soak: memory (slope over the second half, %.1f..%.1f min; limit 1 %% of the mean RSS over %g min)\n", t[int(n / 2) + 1], t[n], dur
    printf "soak:   %-18s %10s %10s %10s %12s %12s %8s\n", "process", "start_kB", "end_kB", "mean_kB", "slope_kB/min", "limit_kB/min", "ratio"
    for (i = 2; i <= ncol - 3; i++) {
      sx = sy = sxx = sxy = m = mn = 0; mean = 0
      for (k = 1; k <= n; k++) if (r[k, i] != "NA") { mean += r[k, i]; mn++ }
      mean /= mn; mn = 0
      for (k = int(n / 2) + 1; k <= n; k++) if (r[k, i] != "NA") { m++; sx += t[k]; sy += r[k, i]; sxx += t[k] * t[k]; sxy += t[k] * r[k, i] }
      slope = (m * sxy - sx * sy) / (m * sxx - sx * sx)
      lim = 0.01 * mean / dur
      printf "soak:   %-18s %10d %10d %10.0f %12.2f %12.2f %8.2f\n", name[i], r[1, i], r[n, i], mean, slope, lim, slope / lim
      if (slope > lim) ok = 0
    }
    # Late fraction per window; sums over the first and the last third of the windows.
    # The windows after the warm-up (the first minute: at the start the first samples of the
    # stations meet an integrator that is still joining them, thousands dropped at once).
    j0 = 1; while (j0 < n && t[j0] < 1.0) j0++
    for (j = 1; j < j0; j++) if (acc[j] != "NA" && acc[j + 1] != "NA") { wl += late[j + 1] - late[j]; wa += acc[j + 1] - acc[j] }
    printf "soak: warm-up (0..%.1f min, not judged): %d late of %d\n", t[j0], wl, wl + wa
    w = n - j0; third = int(w / 3)
    for (j = j0; j < n; j++) {
      if (acc[j] == "NA" || acc[j + 1] == "NA") continue
      dl = late[j + 1] - late[j]; da = acc[j + 1] - acc[j]
      if (j - j0 < third) { fl += dl; fa += da; fL += load[j + 1]; fn++ } else if (j - j0 >= w - third) { ll += dl; la += da; lL += load[j + 1]; ln++ }
      if (da + dl > 0 && dl / (da + dl) > worst) { worst = dl / (da + dl); worst_t = t[j + 1] }
    }
    f1 = fl + fa > 0 ? fl / (fl + fa) : 0; f3 = ll + la > 0 ? ll / (ll + la) : 0
    lim = f1 + 0.001
    printf "soak: late fraction: first third %.5f (%d of %d), last third %.5f (%d of %d); worst window %.5f at %.1f min\n", f1, fl, fl + fa, f3, ll, ll + la, worst, worst_t
    printf "soak:   load average (1 min) over the first third %.1f, over the last third %.1f (late samples follow it)\n", fn ? fL / fn : 0, ln ? lL / ln : 0
    printf "soak:   growth last - first %.5f against limit %.5f (first + 0.001): ratio %.2f\n", f3 - f1, lim, (f3 - f1) / lim
    if (f3 - f1 > lim) ok = 0
    if (fa + la == 0) { print "soak: no integrator counters were read"; ok = 0 }
    print "soak: verdict: " (ok ? "PASS (memory and late samples flat)" : "FAIL")
    exit !ok
  }' "$csv"
