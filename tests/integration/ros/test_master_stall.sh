#!/usr/bin/env bash
# A ROS master that holds its connections without answering (stopped with SIGSTOP: what a
# link to its machine that drops without a reset looks like from the driver). roscpp's own
# master calls would wait for ever; the driver's check has a deadline (driver.master_timeout),
# so it says within the check period plus that timeout that the master is gone, drives on,
# says it is back once the master answers again (SIGCONT), and stops its rover and exits 0 on
# SIGINT. Rate 2x real time.
source "$(dirname "$0")/ros_common.sh" "$@"
"$SWARMPLAN" partition --field swarmathon-prelim --rovers 3 --out plan.json >partition.log 2>&1 ||
  { echo "FAIL swarmplan partition"; cat partition.log; exit 1; }
start_master
start_sim sim.log --noise ideal --rate 2 --duration 300 --summary summary.json
PERIOD=0.5
TIMEOUT=1
"$ROVER" --plan plan.json --rover rover0 --index 0 --param driver.master_check_period=$PERIOD \
  --param driver.master_timeout=$TIMEOUT >drive.log 2>&1 &
DRIVER=$!
PIDS+=("$DRIVER")
wait_for_line drive.log "drives route" 20 || { echo "FAIL the driver did not start"; tail -3 drive.log; exit 1; }
sleep 1

STOP_AT=$(date +%s.%N)
kill -STOP "$MASTER_PID"
if wait_for_line drive.log "master: the ROS master at .* is gone" 5; then
  took=$(python3 -c "import sys, time; print(round(time.time() - float(sys.argv[1]), 2))" "$STOP_AT")
  if python3 -c "import sys; sys.exit(0 if float(sys.argv[1]) <= $PERIOD + $TIMEOUT + 1.0 else 1)" "$took"; then
    pass "the stopped master is reported gone ${took} s after SIGSTOP (period $PERIOD s + timeout $TIMEOUT s)"
  else
    fail "the stopped master was reported gone only ${took} s after SIGSTOP"
  fi
else
  fail "no report of the stopped master: $(tail -2 drive.log)"
fi
sleep 1
kill -CONT "$MASTER_PID"
if wait_for_line drive.log "master: the ROS master at .* is back" 5; then
  pass "the master is reported back once it answers again"
else
  fail "no report of the master's return after SIGCONT: $(tail -2 drive.log)"
fi
n=$(grep -c "master: the ROS master at .* is gone" drive.log)
[ "$n" -eq 1 ] || fail "the driver said $n times that the master is gone (once expected)"

stop_driver "$DRIVER" drive.log
stop_sim
finish
