#!/usr/bin/env bash
# The driver's watchdog: the simulator stops publishing rover0's odometry 4 simulated seconds
# after its driver's first command (--cut-odometry) while the driver is taking it along a long
# route; within the watchdog's 0.5 s (plus a tick of latency each way) the driver sends stop,
# the rover stands still from then on, and the driver says so. rover1's odometry is not cut:
# it keeps being driven. Rate 2x real time keeps the latency slack wide on a loaded machine.
source "$(dirname "$0")/ros_common.sh" "$@"
"$SWARMPLAN" partition --field swarmathon-prelim --rovers 3 --out plan.json >partition.log 2>&1 ||
  { echo "FAIL swarmplan partition"; cat partition.log; exit 1; }
start_master
start_sim sim.log --noise ideal --rate 2 --duration 300 --cut-odometry rover0:4 --summary summary.json
PIDS_DRIVERS=()
for i in 0 1; do
  "$ROVER" --plan plan.json --rover "rover$i" --index "$i" >"drive$i.log" 2>&1 &
  PIDS+=($!)
  PIDS_DRIVERS+=($!)
done
if wait_for_line drive0.log "watchdog: rover0 has no fresh odometry: stopped" 30; then
  pass "the driver reports the stale odometry"
else
  fail "no watchdog message: $(tail -3 drive0.log)"
fi
sleep 4  # about 8 simulated seconds in which a rover that was not stopped would move (a loaded
         # machine runs the simulator slower than its rate: at 2 s it once got only 1.9 s past
         # the cut, short of the 2 s in which rover1 must still be driven)
for pid in "${PIDS_DRIVERS[@]}"; do kill -INT "$pid"; wait_pid "$pid" 20; done
stop_sim
if python3 <<'PY'; then
import json, sys
from rostest import watchdog_stop
s = json.load(open("summary.json"))
ok = True
r0, r1 = s["rovers"][0], s["rovers"][1]
if "odometry_cut_at" not in r0:
    print("rover0's odometry was never cut (no command heard?)")
    sys.exit(1)
cut = r0["odometry_cut_at"]
driven_before = any(c[1] != 0.0 and c[0] < cut for c in r0["command_changes"])
stopped, stop = watchdog_stop(r0, cut)
if not driven_before:
    print("rover0 was not being driven before the cut")
    ok = False
if not stopped:
    print("rover0: the watchdog's guarantee failed (above)")
    ok = False
else:
    print("rover0 stopped at", stop, "s, odometry cut at", cut, "s")
if "odometry_cut_at" in r1 or not any(c[0] > cut + 2.0 and c[1] != 0.0 for c in r1["command_changes"]):
    print("rover1 was not driven after the cut: the watchdog must stop only the stale rover")
    ok = False
sys.exit(0 if ok else 1)
PY
  pass "the stale rover is stopped within the timeout and stays still; the other drives on"
else
  fail "watchdog summary check"
fi
finish
