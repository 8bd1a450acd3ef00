"""Helpers of the ROS end-to-end tests' Python checks (on PYTHONPATH through ros_common.sh).

- connect(): a TCPROS subscriber written from the protocol (ROS wiki, "ROS/TCPROS"), so that a
  test can read a driver's commands without rospy;
- moved(): how far a summary.json track strays within a time window;
- watchdog_stop(): the odometry watchdog's guarantee, read from the simulator's ground truth;
- python3 rostest.py wait-clock MASTER_URI SECONDS TIMEOUT: waits until /clock has passed
  SECONDS (exit 0), or TIMEOUT seconds of wall time (exit 1).
"""
import math
import socket
import struct
import sys
import time
import xmlrpc.client

TWIST = ("geometry_msgs/Twist", b"9f195f881246fdfa2798d1d3eebca84a")
CLOCK = ("rosgraph_msgs/Clock", b"a9c97c1d230cfc112e270351a944ee47")


class Connection:
    """One TCPROS connection after the header exchange: read each message's bytes in turn."""

    def __init__(self, sock):
        self.sock = sock

    def read(self, n):
        data = b""
        while len(data) < n:
            chunk = self.sock.recv(n - len(data))
            if not chunk:
                raise EOFError("closed")
            data += chunk
        return data

    def message(self):
        """The next message (or header): a little-endian length, then that many bytes."""
        return self.read(struct.unpack("<I", self.read(4))[0])

    def close(self):
        self.sock.close()


def connect(publisher_uri, me, topic, kind=TWIST, timeout=None):
    """Asks the publisher at publisher_uri (its XML-RPC slave API) for topic over TCPROS, sends
    our connection header and reads the publisher's. None when the publisher refuses."""
    code, _, proto = xmlrpc.client.ServerProxy(publisher_uri).requestTopic(me, topic, [["TCPROS"]])
    if code != 1:
        return None
    sock = socket.create_connection((proto[1], proto[2]), timeout=timeout)
    fields = [b"callerid=" + me.encode(), b"topic=" + topic.encode(), b"type=" + kind[0].encode(),
              b"md5sum=" + kind[1], b"tcp_nodelay=1"]
    body = b"".join(struct.pack("<I", len(f)) + f for f in fields)
    sock.sendall(struct.pack("<I", len(body)) + body)
    connection = Connection(sock)
    connection.message()  # the publisher's header
    return connection


def moved(track, t0, t1):
    """The largest distance, in metres, of a track's points in [t0, t1] from the first of them
    (track: summary.json's [[t, x, y, ...], ...])."""
    pts = [p for p in track if t0 <= p[0] <= t1]
    return max((math.hypot(p[1] - pts[0][1], p[2] - pts[0][2]) for p in pts), default=0.0)


def watchdog_stop(rover, cut, timeout=0.5, tick=0.4):
    """Checks, on a rover of the simulator's summary.json whose odometry was cut at `cut`, that
    a zero command came within the watchdog's timeout plus a tick, that nothing followed it and
    that the rover then stood still. Prints what failed; returns (ok, time of the stop)."""
    stops = [c for c in rover["command_changes"] if c[0] >= cut and c[1] == 0.0 and c[2] == 0.0]
    if not stops or stops[0][0] > cut + timeout + tick:
        print("no stop within the watchdog's time:", rover["command_changes"][-3:])
        return False, None
    stop = stops[0][0]
    ok = True
    later = [c for c in rover["command_changes"] if c[0] > stop]
    if later:
        print("commanded again after the stop:", later[:3])
        ok = False
    drift = moved(rover["track"], stop + 0.2, 1e9)
    if drift > 0.01:
        print("moved", drift, "m after the watchdog's stop")
        ok = False
    return ok, stop


def wait_clock(master_uri, seconds, timeout):
    """Whether /clock passes `seconds` of ROS time within `timeout` seconds of wall time."""
    deadline = time.time() + timeout
    me = "/rostest_clock"
    master = xmlrpc.client.ServerProxy(master_uri)
    while time.time() < deadline:
        code, _, uris = master.registerSubscriber(me, "/clock", CLOCK[0], "http://127.0.0.1:9/")
        for uri in uris if code == 1 else []:
            connection = connect(uri, me, "/clock", CLOCK, timeout=max(0.1, deadline - time.time()))
            if connection is None:
                continue
            try:
                while time.time() < deadline:
                    secs, nsecs = struct.unpack("<II", connection.message())
                    if secs + 1e-9 * nsecs > seconds:
                        return True
            except (OSError, EOFError):
                pass
            finally:
                connection.close()
                master.unregisterSubscriber(me, "/clock", "http://127.0.0.1:9/")
        time.sleep(0.1)
    return False


if __name__ == "__main__":
    if len(sys.argv) == 5 and sys.argv[1] == "wait-clock":
        sys.exit(0 if wait_clock(sys.argv[2], float(sys.argv[3]), float(sys.argv[4])) else 1)
    sys.exit("usage: rostest.py wait-clock MASTER_URI SECONDS TIMEOUT")
