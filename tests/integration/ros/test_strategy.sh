#!/usr/bin/env bash
# swarmplan-rover --strategy against swarmplan-sim-ros: random-walk on three simulated rovers
# (swarmathon noise) over ROS collects cubes and every cube is accounted for (collected +
# carried + in the field = total); then SIGINT to the driver leaves every rover stopped: its
# last command is zero and it stands still from then on while the simulator runs on. The same
# with the swarmie profile and ddsa, and with anthill. The driver's rovers plan with the run's
# seed and fill the shared map from the bus, as in the simulator (anthill's visited points).
source "$(dirname "$0")/ros_common.sh" "$@"
start_master

check_run() {
  local profile=$1 strategy=$2 wall=$3
  start_sim "sim_$profile.log" --profile "$profile" --rate 6 --seed 3 --duration 900 \
    --summary "summary_$profile.json"
  "$ROVER" --strategy "$strategy" --rovers rover0,rover1,rover2 --profile "$profile" --seed 3 \
    >"drive_$profile.log" 2>&1 &
  local driver=$!
  PIDS+=("$driver")
  sleep "$wall"
  kill -INT "$driver"
  if wait_pid "$driver" 20 && [ "$WAIT_RC" -eq 0 ] && grep -q "stopped 3 rovers" "drive_$profile.log"; then
    pass "$profile/$strategy: SIGINT: the driver stops its rovers and exits 0"
  else
    fail "$profile/$strategy: driver after SIGINT: rc $WAIT_RC: $(tail -3 "drive_$profile.log")"
  fi
  # The rovers were built as the simulator builds them (buildControllers): with the run's seed,
  # and with the shared map, which the driver feeds from the bus. Anthill shares its visited
  # points from the first steps, so its map cannot stay empty; the others' may (no wall in
  # sonar range yet).
  if python3 - "drive_$profile.log" "$strategy" <<'PY'; then
import re, sys
m = re.search(r"shared map: (\d+) visited cells, (\d+) obstacle cells; run seed (\d+)",
              open(sys.argv[1]).read())
filled = m is not None and int(m.group(1)) + int(m.group(2)) > 0
sys.exit(0 if m and int(m.group(3)) == 3 and (filled or sys.argv[2] != "anthill") else 1)
PY
    pass "$profile/$strategy: the rovers planned with the run's seed and filled the shared map"
  else
    fail "$profile/$strategy: shared map or seed: $(grep 'shared map' "drive_$profile.log")"
  fi
  sleep 1.5  # about 9 simulated seconds in which an unstopped rover would move
  stop_sim
  if python3 - "$profile" <<'PY'; then
import json, math, sys
s = json.load(open(f"summary_{sys.argv[1]}.json"))
ok = True
if not s["conserved"] or s["collected"] + s["carried"] + s["in_field"] != s["cubes_total"]:
    print("cubes not conserved:", s["collected"], s["carried"], s["in_field"], s["cubes_total"])
    ok = False
if s["collected"] < 1:
    print("no cube collected in", s["sim_seconds"], "s")
    ok = False
print("collected", s["collected"], "of", s["cubes_total"], "in", s["sim_seconds"], "s")
for r in s["rovers"]:
    changes = r["command_changes"]
    last = changes[-1]
    if last[1] != 0.0 or last[2] != 0.0:
        print(r["name"], "last command", last, "is not stop")
        ok = False
    if s["sim_seconds"] - last[0] < 3.0:
        print(r["name"], "was still commanded", s["sim_seconds"] - last[0], "s before the end")
        ok = False
    after = [p for p in r["track"] if p[0] >= last[0] + 0.2]
    moved = max(math.hypot(p[1] - after[-1][1], p[2] - after[-1][2]) for p in after)
    if moved > 0.01:
        print(r["name"], "moved", moved, "m after its stop command")
        ok = False
    if r["distance_m"] < 1.0:
        print(r["name"], "hardly moved:", r["distance_m"], "m")
        ok = False
sys.exit(0 if ok else 1)
PY
    pass "$profile/$strategy: cubes collected and conserved; every rover stopped after SIGINT"
  else
    fail "$profile/$strategy: summary check"
  fi
}

check_run generic random-walk 14
check_run swarmie ddsa 10
check_run generic anthill 10
finish
