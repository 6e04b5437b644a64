#!/usr/bin/env bash
# Tests `crewsim simulate` as a user runs it: help, exit codes, one-line
# errors, the CSV and JSON outputs, a crew file with a recorded rig seat.
set -u
CREWSIM="$1"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
pass=0; fail=0
check() {  # check NAME CONDITION-EXIT-CODE
  if [ "$2" -eq 0 ]; then pass=$((pass + 1)); echo "ok   $1"; else fail=$((fail + 1)); echo "FAIL $1"; fi
}
expect_exit() {  # expect_exit NAME CODE PATTERN -- command...
  local name="$1" code="$2" pattern="$3"; shift 4
  "$@" > "$WORK/out" 2> "$WORK/err"; local rc=$?
  local ok=0
  [ "$rc" -eq "$code" ] || { ok=1; echo "  exit $rc, expected $code"; }
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$WORK/out" "$WORK/err"; then ok=1; echo "  no '$pattern' in output"; cat "$WORK/err"; fi
  check "$name" $ok
}

expect_exit "help lists simulate" 0 "simulate" -- "$CREWSIM" --help
expect_exit "no command is a usage error" 2 "usage" -- "$CREWSIM"
expect_exit "unknown command" 2 "unknown command" -- "$CREWSIM" fly
expect_exit "simulate --help" 0 "--boat" -- "$CREWSIM" simulate --help
expect_exit "unknown flag named" 2 "--bogus" -- "$CREWSIM" simulate --bogus
expect_exit "bad boat class named" 2 "3x" -- "$CREWSIM" simulate --boat 3x
expect_exit "non-numeric rate" 2 "--rate" -- "$CREWSIM" simulate --rate fast
expect_exit "rate out of range" 2 "rate_spm" -- "$CREWSIM" simulate --rate 90
expect_exit "two force modes" 2 "at most one" -- "$CREWSIM" simulate --power 300 --ratio 0.4
expect_exit "missing crew file" 1 "cannot be opened" -- "$CREWSIM" simulate --crew "$WORK/none.yaml"
cat > "$WORK/typo.yaml" <<'YAML'
boat: 2x
seats:
  - height_m: 1.80
    mass_kg: 75
  - height_m: 1.85
    mas_kg: 80
YAML
expect_exit "crew file typo named with seat" 1 "seat 2: unknown key 'mas_kg'" -- "$CREWSIM" simulate --crew "$WORK/typo.yaml"
# Errors are one line.
"$CREWSIM" simulate --boat 9x 2> "$WORK/err1"; check "error is one line" $([ "$(wc -l < "$WORK/err1")" -eq 1 ]; echo $?)

# A 1x over 200 m with both outputs.
expect_exit "1x 200 m runs" 0 "rowed 200 m" -- "$CREWSIM" simulate --boat 1x --rate 30 --power 300 --distance 200 \
  --out "$WORK/run.csv" --summary "$WORK/run.json"
header="$(head -1 "$WORK/run.csv")"
for col in t_s distance_m speed_mps accel_mps2 heave_m pitch_rad phi_1_rad F_1_N Px_1_N Py_1_N Qy_1_N; do
  echo "$header" | tr ',' '\n' | grep -qx "$col"; check "CSV has column $col" $?
done
rows=$(($(wc -l < "$WORK/run.csv") - 1))
last_t=$(tail -1 "$WORK/run.csv" | cut -d, -f1)
python3 - "$WORK/run.json" "$rows" "$last_t" <<'PY'
import json, sys, math
s = json.load(open(sys.argv[1])); rows = int(sys.argv[2]); t = float(sys.argv[3])
assert s["finished"] and abs(s["distance_m"] - 200) < 1e-3, s["distance_m"]
assert abs(s["elapsed_s"] - t) < 1e-4, (s["elapsed_s"], t)  # CSV has 7 significant digits
assert abs(rows - (1000 * t + 2)) <= 2, (rows, t)         # 1 kHz CSV plus the finish row
assert abs(s["split_500m_s"] - 500 / s["mean_speed_mps"]) < 1e-9
seat = s["seats"][0]
for k in ["stroke_rate_spm", "drive_ratio", "peak_force_N", "power_W", "catch_angle_deg", "lambda", "sync_vs_stroke_seat"]:
    assert k in seat, k
assert 27 < seat["stroke_rate_spm"]["mean"] < 33, seat["stroke_rate_spm"]
assert 270 < seat["power_W"]["mean"] < 330, seat["power_W"]
assert seat["lambda"]["handle_force"] >= 0
print("summary fields and values consistent")
PY
check "CSV rows and JSON summary agree" $?

# A crew file whose stroke seat is a recorded rig file (force path).
python3 - "$WORK/rig.csv" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    f.write("t_s,seat_m,phi_1_rad,alpha_1_rad,F_1_N,phi_2_rad,alpha_2_rad,F_2_N\n")
    T = 2.0
    for k in range(0, 60 * 100 + 1):
        t = k / 100.0; u = (t % T) / T
        drive = u < 0.4
        s = u / 0.4 if drive else 1 - (u - 0.4) / 0.6
        phi = -1.0 + 1.6 * (0.5 - 0.5 * math.cos(math.pi * s))
        x = 0.40 + 0.50 * (0.5 - 0.5 * math.cos(math.pi * s))
        F = 300 * math.sin(math.pi * s) ** 2 if drive else 0.0
        f.write(f"{t:.3f},{x:.5f},{phi:.5f},0.2,{F:.2f},{phi:.5f},0.2,{F:.2f}\n")
PY
cat > "$WORK/crew.yaml" <<YAML
boat: 2x
rate_spm: 30
power_W: 250
seats:
  - name: Ann
    height_m: 1.78
    mass_kg: 72
  - name: Rig
    height_m: 1.88
    mass_kg: 86
    source: rig
    rig_file: rig.csv
YAML
expect_exit "crew with a rig seat" 0 "Rig" -- "$CREWSIM" simulate --crew "$WORK/crew.yaml" --distance 150 --summary "$WORK/crew.json"
python3 -c "import json,sys; s=json.load(open('$WORK/crew.json')); assert s['seats'][1]['source']=='rig'; assert s['finished']" ; check "rig seat reported as rig" $?

echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
