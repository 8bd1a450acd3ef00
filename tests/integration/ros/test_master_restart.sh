#!/usr/bin/env bash
# The ROS master goes away during a run and comes back on the same port (a new rosmaster that
# knows no node). Two drivers take rover0 and rover1 along their routes; the master is killed
# (SIGKILL) while they drive, and while it is away the simulator cuts rover0's odometry
# (--cut-odometry). The guarantee checked against the simulator's ground truth and the new
# master: each driver says once that the master is gone and drives on over the live
# connections; the watchdog stops rover0 within its timeout (plus a tick each way) and it
# stays still; rover1 keeps being driven after the master is back; each driver registers its
# topics with the new master again, so that a node that connects afterwards (here a TCPROS
# subscriber written in Python) gets rover1's commands from the driver. Then the master goes
# again and a fake one that refuses every registration takes its port: the drivers stop their
# rovers and exit 1. Rate 2x real time.
source "$(dirname "$0")/ros_common.sh" "$@"
"$SWARMPLAN" partition --field swarmathon-prelim --rovers 3 --out plan.json >partition.log 2>&1 ||
  { echo "FAIL swarmplan partition"; cat partition.log; exit 1; }
start_master
start_sim sim.log --noise ideal --rate 2 --duration 300 --cut-odometry rover0:9 --summary summary.json
PIDS_DRIVERS=()
for i in 0 1; do
  "$ROVER" --plan plan.json --rover "rover$i" --index "$i" --param driver.master_check_period=0.5 \
    >"drive$i.log" 2>&1 &
  PIDS+=($!)
  PIDS_DRIVERS+=($!)
done
wait_for_line drive0.log "drives route" 20 && wait_for_line drive1.log "drives route" 20 ||
  { echo "FAIL the drivers did not start"; tail -3 drive0.log drive1.log; exit 1; }
sleep 2  # both rovers on their way (about 4 simulated seconds)

kill -KILL "$MASTER_PID"
wait "$MASTER_PID" 2>/dev/null
GONE=0
for i in 0 1; do
  if wait_for_line "drive$i.log" "master: the ROS master at .* is gone" 5; then
    GONE=$((GONE + 1))
  fi
done
if [ "$GONE" -eq 2 ]; then
  pass "both drivers notice that the master is gone"
else
  fail "a driver did not report the lost master: $(tail -2 drive0.log drive1.log)"
fi
sleep 3.5  # the master stays away; rover0's odometry is cut meanwhile (9 simulated s in)

run_master master2.log
BACK=0
for i in 0 1; do
  wait_for_line "drive$i.log" "master: the ROS master at .* is back" 5 && BACK=$((BACK + 1))
done
if [ "$BACK" -eq 2 ]; then
  pass "both drivers notice that the master is back and register again"
else
  fail "a driver did not report the master's return: $(tail -2 drive0.log drive1.log)"
fi
for i in 0 1; do
  n=$(grep -c "master: the ROS master at .* is gone" "drive$i.log")
  [ "$n" -eq 1 ] || fail "rover$i's driver said $n times that the master is gone (once expected)"
done

# A node that comes after the restart finds the driver through the new master and gets its
# commands: registerSubscriber, requestTopic to the driver, then one message over TCPROS.
if timeout 20 python3 - "$ROS_MASTER_URI" <<'PY'; then
import sys, xmlrpc.client
import rostest
master = xmlrpc.client.ServerProxy(sys.argv[1])
me, topic, kind = "/probe", "/rover1/cmd_vel", "geometry_msgs/Twist"
code, _, state = master.getSystemState(me)
pubs = dict((t, n) for t, n in state[0])
subs = dict((t, n) for t, n in state[1])
if "/swarmplan_rover_rover1" not in pubs.get(topic, []):
    print("the new master has no publisher of", topic, ":", pubs.get(topic))
    sys.exit(1)
if "/swarmplan_rover_rover0" not in subs.get("/rover0/odom", []):
    print("the new master has no subscriber of /rover0/odom:", subs.get("/rover0/odom"))
    sys.exit(1)
code, _, uris = master.registerSubscriber(me, topic, kind, "http://127.0.0.1:9/")
if code != 1 or not uris:
    print("registerSubscriber gave no publisher:", code, uris)
    sys.exit(1)
got = False
for uri in uris:
    connection = rostest.connect(uri, me, topic, timeout=5)
    if connection is None:
        continue
    msg = connection.message()  # one Twist: six doubles
    got = len(msg) == 48
    connection.close()
master.unregisterSubscriber(me, topic, "http://127.0.0.1:9/")
sys.exit(0 if got else 1)
PY
  pass "the new master knows the drivers' topics and a new subscriber gets rover1's commands"
else
  fail "no new connection to the driver after the master's restart"
fi

sleep 2.5  # rover1 drives on with the new master (about 5 simulated seconds)

# The master goes again and what comes back refuses every registration: a driver that cannot
# register stops its rover and exits 1 with one line, rather than drive on unknown to the master.
kill -KILL "$MASTER_PID"
wait "$MASTER_PID" 2>/dev/null
python3 - "$MASTER_PORT" >refusing_master.log 2>&1 <<'PY' &
import sys
from xmlrpc.server import SimpleXMLRPCServer
class Refusing:
    def _dispatch(self, method, params):
        if method == "getPid":
            return [1, "", 4242]
        if method.startswith("register"):
            return [-1, "refused by the test", 0]
        return [1, "", 0]
SimpleXMLRPCServer.allow_reuse_address = True
server = SimpleXMLRPCServer(("127.0.0.1", int(sys.argv[1])), logRequests=False, allow_none=True)
server.register_instance(Refusing())
server.serve_forever()
PY
PIDS+=($!)
for i in 0 1; do
  if wait_pid "${PIDS_DRIVERS[$i]}" 10 && [ "$WAIT_RC" -eq 1 ] &&
     grep -q "could not register with it again.*stopping every rover" "drive$i.log"; then
    pass "rover$i's driver stops and exits 1 when the master that came back refuses it"
  else
    fail "rover$i's driver with a refusing master: rc $WAIT_RC, $(tail -2 "drive$i.log")"
  fi
done
sleep 1  # rover1 would move on if its stop had not been sent
stop_sim
GONE_AT=$(sed -n 's/^master: .* is gone.* at t = \([0-9.]*\) s:.*/\1/p' drive1.log | head -1)
BACK_AT=$(sed -n 's/^master: .* is back at t = \([0-9.]*\) s.*/\1/p' drive1.log | head -1)
# (A master that came back between two checks is "gone (restarted between two checks) at t = ...".)
LOST_AGAIN_AT=$(sed -n 's/^master: .* is gone.* at t = \([0-9.]*\) s:.*/\1/p' drive1.log | sed -n 2p)
if python3 - "${GONE_AT:-0}" "${BACK_AT:-0}" "${LOST_AGAIN_AT:-0}" <<'PY'; then
import json, sys
from rostest import moved, watchdog_stop
gone, back, again = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
s = json.load(open("summary.json"))
ok = True
r0, r1 = s["rovers"][0], s["rovers"][1]
if "odometry_cut_at" not in r0:
    print("rover0's odometry was never cut")
    sys.exit(1)
cut = r0["odometry_cut_at"]
print("master gone at", gone, "s, odometry cut at", cut, "s, master back at", back, "s (ROS time)")
if not (gone < cut < back):
    print("the odometry was not cut while the master was away")
    ok = False
if moved(r0["track"], gone, cut) < 0.2:
    print("rover0 was not driven while the master was away:", moved(r0["track"], gone, cut), "m")
    ok = False
stopped, stop = watchdog_stop(r0, cut)
if not stopped:
    print("rover0: the watchdog's guarantee failed with the master away (above)")
    ok = False
else:
    print("rover0 stopped at", stop, "s")
after = moved(r1["track"], back, again)
if after < 0.3:
    print("rover1 was not driven after the master came back:", after, "m")
    ok = False
last = r1["command_changes"][-1] if r1["command_changes"] else None
if not last or last[1] != 0.0 or last[2] != 0.0 or last[0] < again:
    print("rover1's last command is not the stop sent when the refusing master came:", last)
    ok = False
elif moved(r1["track"], last[0] + 0.2, 1e9) > 0.01:
    print("rover1 moved after its driver's final stop")
    ok = False
sys.exit(0 if ok else 1)
PY
  pass "rover0 stops within the watchdog's time with the master away; rover1 drives on after it is back"
else
  fail "master restart summary check"
fi
finish
