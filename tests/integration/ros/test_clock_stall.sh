#!/usr/bin/env bash
# The driver's clock timeout (driver.clock_timeout, 1 s of wall time) on simulated time, in both
# modes: rover0 driven along its route (plan mode), rover2 by random-walk (strategy mode).
# 1. The simulator stops publishing /clock 3 simulated seconds after the first command while
#    its world runs on for 8 more (--pause-clock 3:8, 4 s of wall time at rate 2): within the
#    timeout plus a tick each way both drivers send zero commands and keep the rovers still,
#    say so once, and drive on once /clock is back (the simulator's ground truth shows it).
# 2. The simulator is frozen (SIGSTOP: neither /clock nor the world moves) for about 2 s: a
#    TCPROS subscriber sees each driver's first zero command within the timeout plus a tick each
#    way, only zero commands at the wall rate while frozen, and driving again after SIGCONT;
#    each driver says once that time stands still and once that it moves again.
source "$(dirname "$0")/ros_common.sh" "$@"
RATE=2
"$SWARMPLAN" partition --field swarmathon-prelim --rovers 3 --out plan.json >partition.log 2>&1 ||
  { echo "FAIL swarmplan partition"; cat partition.log; exit 1; }
start_master
start_sim sim.log --noise ideal --rate "$RATE" --duration 300 --pause-clock 3:8 --summary summary.json
"$ROVER" --plan plan.json --rover rover0 --index 0 >drive0.log 2>&1 &
PLAN_PID=$!
"$ROVER" --strategy random-walk --rovers rover2 >drive2.log 2>&1 &
STRATEGY_PID=$!
PIDS+=("$PLAN_PID" "$STRATEGY_PID")
STALLED="clock: simulated time has not advanced for"
MOVING="clock: time is moving again"

# count_lines FILE PATTERN
count_lines() {
  local n
  n=$(grep -c -- "$2" "$1" 2>/dev/null)
  echo "${n:-0}"
}
# wait_for_count FILE PATTERN N SECONDS: waits until FILE has N lines matching PATTERN.
wait_for_count() {
  local i
  for i in $(seq 1 $(($4 * 10))); do
    [ "$(count_lines "$1" "$2")" -ge "$3" ] && return 0
    sleep 0.1
  done
  return 1
}

for log in drive0.log drive2.log; do
  if wait_for_count "$log" "$STALLED" 1 30 && wait_for_count "$log" "$MOVING" 1 15; then
    pass "$log: the paused /clock is reported, then its return"
  else
    fail "$log: no clock stall and return reported: $(tail -3 "$log")"
  fi
done

# A TCPROS subscriber to both drivers' commands (rostest.connect) logs each with its wall
# time: the simulator, frozen, cannot.
cat >probe.py <<'PY'
import struct, sys, threading, time, xmlrpc.client
import rostest
out = open(sys.argv[2], "w", buffering=1)
def follow(topic):
    master = xmlrpc.client.ServerProxy(sys.argv[1])  # one per thread: a proxy is not shared
    code, _, uris = master.registerSubscriber("/probe", topic, rostest.TWIST[0], "http://127.0.0.1:9/")
    connection = rostest.connect(uris[0], "/probe", topic)
    print("connected", topic, file=out)
    while True:
        v = struct.unpack("<6d", connection.message())  # a Twist
        print(topic, repr(time.time()), v[0], v[5], file=out)
for topic in sys.argv[3:]:
    threading.Thread(target=follow, args=(topic,), daemon=True).start()
while True:
    time.sleep(1)
PY
python3 probe.py "$ROS_MASTER_URI" probe.log /rover0/cmd_vel /rover2/cmd_vel 2>probe.err &
PROBE_PID=$!
PIDS+=("$PROBE_PID")
wait_for_count probe.log "^connected" 2 10 || fail "the probe did not connect: $(cat probe.err)"
sleep 1
STOP_AT=$(date +%s.%N)
kill -STOP "$SIM_PID"
for log in drive0.log drive2.log; do
  if wait_for_count "$log" "$STALLED" 2 5; then
    pass "$log: the frozen simulator is reported"
  else
    fail "$log: no second clock stall reported: $(tail -3 "$log")"
  fi
done
sleep 1
CONT_AT=$(date +%s.%N)
kill -CONT "$SIM_PID"
for log in drive0.log drive2.log; do
  if wait_for_count "$log" "$MOVING" 2 10; then
    pass "$log: time moves again after SIGCONT"
  else
    fail "$log: no return of the clock after SIGCONT: $(tail -3 "$log")"
  fi
done
sleep 2  # about 4 simulated seconds of driving on
for log in drive0.log drive2.log; do
  if [ "$(count_lines "$log" "$STALLED")" -eq 2 ] && [ "$(count_lines "$log" "$MOVING")" -eq 2 ]; then
    pass "$log: each stall and each return said once"
  else
    fail "$log: stalls and returns not said once each: $(grep '^clock:' "$log")"
  fi
done
kill "$PROBE_PID"
for pid in "$PLAN_PID" "$STRATEGY_PID"; do kill -INT "$pid"; wait_pid "$pid" 20; done
stop_sim

if STOP_AT=$STOP_AT CONT_AT=$CONT_AT python3 <<'PY'; then
import os, sys
stop, cont = float(os.environ["STOP_AT"]), float(os.environ["CONT_AT"])
timeout, tick = 1.0, 0.1  # driver.clock_timeout, 1 / driver.rate: wall s
ok = True
rows = [l.split() for l in open("probe.log") if not l.startswith("connected")]
for topic in ("/rover0/cmd_vel", "/rover2/cmd_vel"):
    got = [(float(r[1]), float(r[2]), float(r[3])) for r in rows if r[0] == topic]
    frozen = [g for g in got if stop + timeout + 2 * tick <= g[0] <= cont]
    first_zero = next((g[0] for g in got if g[0] >= stop and g[1] == 0.0 and g[2] == 0.0), None)
    print(topic, "first zero command", None if first_zero is None else round(first_zero - stop, 3),
          "s after SIGSTOP;", len(frozen), "commands while frozen")
    if first_zero is None or first_zero > stop + timeout + 2 * tick:
        print(topic, ": no zero command within the clock timeout plus a tick each way")
        ok = False
    # Zero commands at about the wall rate while frozen, and nothing else.
    if len(frozen) < (cont - stop - timeout - 2 * tick) / tick * 0.5 or any(g[1:] != (0.0, 0.0) for g in frozen):
        print(topic, ": not only zero commands at the wall rate while frozen:", frozen[:5])
        ok = False
    if not any(g[0] > cont and g[1:] != (0.0, 0.0) for g in got):
        print(topic, ": not driven again after SIGCONT")
        ok = False
sys.exit(0 if ok else 1)
PY
  pass "the frozen simulator's rovers are sent zero commands within the timeout, driven after SIGCONT"
else
  fail "clock stall probe check"
fi

if RATE=$RATE python3 <<'PY'; then
import json, math, os, sys
rate = float(os.environ["RATE"])
timeout = 1.0  # driver.clock_timeout, wall s
s = json.load(open("summary.json"))
if "clock_paused" not in s:
    print("/clock was never paused (no command heard?)")
    sys.exit(1)
a, b = s["clock_paused"]
zero = lambda c: c[1] == 0.0 and c[2] == 0.0
ok = True
for k in (0, 2):
    r = s["rovers"][k]
    changes = r["command_changes"]
    if not any(not zero(c) and c[0] < a for c in changes):
        print(r["name"], "was not being driven before /clock stopped")
        ok = False
        continue
    # Within the timeout (wall s, so timeout * rate simulated s) plus a tick of latency each way.
    stops = [c for c in changes if a <= c[0] and zero(c)]
    if not stops or stops[0][0] > a + timeout * rate + 0.4:
        print(r["name"], ": no stop within the clock timeout:", [c for c in changes if c[0] >= a][:3])
        ok = False
        continue
    stop = stops[0][0]
    during = [c for c in changes if stop < c[0] < b]
    if during:
        print(r["name"], "was commanded while /clock was paused:", during[:3])
        ok = False
    still = [p for p in r["track"] if stop + 0.2 <= p[0] <= b]
    moved = max(math.hypot(p[1] - still[0][1], p[2] - still[0][2]) for p in still)
    if moved > 0.01:
        print(r["name"], "moved", moved, "m while /clock was paused")
        ok = False
    print(r["name"], "stopped at", stop, "s; /clock paused from", a, "to", b, "s")
    after = [c for c in changes if c[0] >= b]
    if not after or not any(not zero(c) for c in after):
        print(r["name"], "was not driven again after the pause:", after[:3])
        ok = False
sys.exit(0 if ok else 1)
PY
  pass "each rover is stopped within the clock timeout, stays still, and drives on after"
else
  fail "clock stall summary check"
fi
finish
