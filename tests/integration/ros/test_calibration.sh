#!/usr/bin/env bash
# The calibration of the field's frame (docs/BEHAVIOUR.md "Calibration") on a driver stepped on
# ROS time: swarmplan-sim-ros turns every reading by field.rotation = 30 deg (physical noise);
# swarmplan-rover --strategy partitioned, not told the rotation, calibrates from its first step
# (the phase is timed from there, not from t = 0: ROS time starts anywhere), hears the team's
# estimates over the bus and ends with a GPS rotation near 30 deg. The rovers stand still for the
# phase (no command but zero in their first calibration.duration seconds).
source "$(dirname "$0")/ros_common.sh" "$@"
ROTATION=30
start_master
start_sim sim.log --noise physical --param field.rotation=$ROTATION --rate 6 --seed 3 \
  --duration 900 --summary summary.json
# /clock past the phase's 11 s before the driver's first step (on a loaded machine the
# simulator runs slower than its rate, so wait for the clock itself).
python3 -m rostest wait-clock "$ROS_MASTER_URI" 12 30 ||
  { echo "FAIL /clock did not pass 12 s"; exit 1; }
"$ROVER" --strategy partitioned --rovers rover0,rover1,rover2 --seed 3 \
  --param field.rotation_known=0 >drive.log 2>&1 &
DRIVER=$!
PIDS+=("$DRIVER")
sleep 8  # about 48 simulated seconds at rate 6: the phase (11 s) and some driving, with room
         # for a loaded machine's slower simulator
stop_driver "$DRIVER" drive.log
stop_sim
if python3 - "$ROTATION" <<'PY'; then
import json, re, sys
rotation = float(sys.argv[1])
ok = True
lines = re.findall(r"^  (rover\d): .*; calibration (.*): compass offset (\S+) deg, GPS rotation (\S+) deg$",
                   open("drive.log").read(), re.M)
if len(lines) != 3:
    print("expected a calibration line per rover, got", lines)
    sys.exit(1)
for name, how, offset, gps in lines:
    print(name, how, "compass offset", offset, "GPS rotation", gps)
    if how != "estimated (team 3)":
        print(name, "did not calibrate with the team:", how)
        ok = False
    if abs((float(gps) - rotation + 180.0) % 360.0 - 180.0) > 15.0:
        print(name, "GPS rotation", gps, "is not within 15 deg of", rotation)
        ok = False
# Standing still for the phase: the first non-zero command comes calibration.duration (10 s)
# or more after the rover's first command.
s = json.load(open("summary.json"))
for r in s["rovers"]:
    changes = r["command_changes"]
    moving = [c for c in changes if c[1] != 0.0 or c[2] != 0.0]
    if not changes or not moving:
        print(r["name"], "was never driven:", changes[:3])
        ok = False
    elif moving[0][0] - changes[0][0] < 10.0 - 0.5:
        print(r["name"], "drove", moving[0][0] - changes[0][0], "s after its first command")
        ok = False
sys.exit(0 if ok else 1)
PY
  pass "each rover calibrated from its first step on ROS time, with the team, near $ROTATION deg"
else
  fail "calibration over ROS: $(grep 'calibration' drive.log | tr '\n' ' ')"
fi
finish
