# Sourced by the ROS end-to-end tests: arguments, a private rosmaster on a free loopback port,
# process bookkeeping (every process a test starts is stopped by its pid on exit, also on
# failure), and small helpers. Usage in a test: source ros_common.sh "$@"; start_master.
# Arguments: SIM_ROS_BINARY ROVER_BINARY SWARMPLAN_BINARY SCRATCH_DIR
set -uo pipefail

SIM=${1:?usage: TEST SIM_ROS ROVER SWARMPLAN SCRATCH}
ROVER=${2:?usage: TEST SIM_ROS ROVER SWARMPLAN SCRATCH}
SWARMPLAN=${3:?usage: TEST SIM_ROS ROVER SWARMPLAN SCRATCH}
SCRATCH=${4:?usage: TEST SIM_ROS ROVER SWARMPLAN SCRATCH}
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
# The tests' Python checks import rostest.py (TCPROS subscriber, track and watchdog checks).
export PYTHONPATH="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)${PYTHONPATH:+:$PYTHONPATH}"
SIM=$(abs "$SIM")
ROVER=$(abs "$ROVER")
SWARMPLAN=$(abs "$SWARMPLAN")
rm -rf "$SCRATCH"
mkdir -p "$SCRATCH"
cd "$SCRATCH" || exit 1

FAILURES=0
pass() { echo "ok   $*"; }
fail() {
  echo "FAIL $*"
  FAILURES=$((FAILURES + 1))
}

PIDS=()
cleanup() {
  local pid
  for pid in "${PIDS[@]}"; do kill "$pid" 2>/dev/null; done
  for pid in "${PIDS[@]}"; do wait "$pid" 2>/dev/null; done
}
trap cleanup EXIT

# Starts rosmaster --core on a free loopback port with a private ROS_HOME; waits until it answers.
# Sets MASTER_PORT and MASTER_PID.
start_master() {
  MASTER_PORT=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI="http://127.0.0.1:$MASTER_PORT" ROS_IP=127.0.0.1 ROS_HOME="$SCRATCH/ros_home"
  unset ROS_HOSTNAME
  mkdir -p "$ROS_HOME"
  run_master master.log
}

# run_master LOG: starts rosmaster on MASTER_PORT (again, after a test stopped it) and waits
# until it answers; sets MASTER_PID.
run_master() {
  rosmaster --core -p "$MASTER_PORT" >"$1" 2>&1 &
  MASTER_PID=$!
  PIDS+=("$MASTER_PID")
  local i
  for i in $(seq 1 100); do
    if python3 -c "import xmlrpc.client, sys; xmlrpc.client.ServerProxy('$ROS_MASTER_URI').getPid('/t')" 2>/dev/null; then
      return 0
    fi
    sleep 0.1
  done
  echo "FAIL rosmaster did not start on port $MASTER_PORT"
  cat "$1"
  exit 1
}

# wait_for_line FILE PATTERN SECONDS: waits until FILE has a line matching PATTERN.
wait_for_line() {
  local i
  for i in $(seq 1 $(($3 * 10))); do
    grep -q -- "$2" "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}

# wait_pid PID SECONDS: waits for a child to exit and sets WAIT_RC; 124 if it did not in time.
wait_pid() {
  local i
  for i in $(seq 1 $(($2 * 10))); do
    if ! kill -0 "$1" 2>/dev/null; then
      wait "$1"
      WAIT_RC=$?
      return 0
    fi
    sleep 0.1
  done
  WAIT_RC=124
  return 1
}

# start_sim LOG ARGS...: starts swarmplan-sim-ros and waits for its "ready" line; SIM_PID.
start_sim() {
  local log=$1
  shift
  "$SIM" "$@" >"$log" 2>&1 &
  SIM_PID=$!
  PIDS+=("$SIM_PID")
  if ! wait_for_line "$log" '^ready' 30; then
    echo "FAIL swarmplan-sim-ros did not get ready"
    cat "$log"
    exit 1
  fi
}

# stop_driver PID LOG: SIGINT to a driver, which stops its rovers and exits 0.
stop_driver() {
  kill -INT "$1"
  if wait_pid "$1" 20 && [ "$WAIT_RC" -eq 0 ]; then
    pass "the driver stops on SIGINT and exits 0"
  else
    fail "driver after SIGINT: rc $WAIT_RC: $(tail -3 "$2")"
  fi
}

# stop_sim: SIGINT to the simulator, which writes its summary and exits 0.
stop_sim() {
  kill -INT "$SIM_PID"
  if wait_pid "$SIM_PID" 30 && [ "$WAIT_RC" -eq 0 ]; then
    pass "swarmplan-sim-ros stops on SIGINT with exit 0"
  else
    fail "swarmplan-sim-ros did not stop cleanly on SIGINT (rc $WAIT_RC)"
  fi
}

finish() {
  if [ "$FAILURES" -gt 0 ]; then
    echo "$FAILURES check(s) failed"
    exit 1
  fi
  echo "all checks passed"
  exit 0
}
