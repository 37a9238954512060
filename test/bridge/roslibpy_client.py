"""The bridge seen by roslibpy: rate of /joint_states, commands that change the motion, lockstep
stamps equal to the reported simulation time, and every /sim and rosapi service.
Usage: roslibpy_client.py PORT BODY_YAML. Exits non-zero on the first failed check."""
import math
import re
import sys
import threading
import time

import roslibpy

import checks
from checks import check

PORT = int(sys.argv[1])
BODY = open(sys.argv[2]).read()


ros = roslibpy.Ros("127.0.0.1", PORT)
ros.run(timeout=10)
check(ros.is_connected, "connected")


def call(name, args=None, timeout=5):
    return roslibpy.Service(ros, name, "any").call(roslibpy.ServiceRequest(args or {}), timeout=timeout)


# rosapi, as roslibpy's helpers call it (3 s timeouts)
topics = ros.get_topics()
check("/joint_states" in topics and "/rosout" in topics and "/tf" in topics, "rosapi/topics lists the state topics")
check(ros.get_topic_type("/joint_states") == "sensor_msgs/JointState", "rosapi/topic_type")
check("/sim/step" in ros.get_services() and "/rosapi/get_param" in ros.get_services(), "rosapi/services")
raw = call("/rosapi/topics_and_raw_types")
i = raw["topics"].index("/joint_states")
check(raw["types"][i] == "sensor_msgs/JointState" and "float64[] position" in raw["typedefs_full_text"][i]
      and "MSG: std_msgs/Header" in raw["typedefs_full_text"][i], "rosapi/topics_and_raw_types with full definitions")
check(call("/rosapi/nodes")["nodes"] == ["/tentou_sim"], "rosapi/nodes")
defs = {d["type"]: d for d in ros.get_message_details("sensor_msgs/JointState")["typedefs"]}
check(defs["sensor_msgs/JointState"]["fieldnames"] == ["header", "name", "position", "velocity", "effort"]
      and defs["sensor_msgs/JointState"]["fieldarraylen"] == [-1, 0, 0, 0, 0]
      and defs["std_msgs/Header"]["fieldtypes"] == ["uint32", "time", "string"] and "time" in defs,
      "get_message_details: JointState, Header and time")
det = call("/rosapi/node_details", {"node": "/tentou_sim"})
check("/joint_command" in det["subscribing"] and "/joint_states" in det["publishing"] and "/sim/reset" in det["services"],
      "rosapi/node_details")
urdf = roslibpy.Param(ros, "robot_description").get(timeout=3)
check(isinstance(urdf, str) and urdf.startswith("<?xml") and "<robot" in urdf, "get_param robot_description is the URDF")
desc = []
roslibpy.Topic(ros, "/robot_description", "std_msgs/String").subscribe(lambda m: desc.append(m["data"]))
t0 = ros.get_time()
check(set(t0.keys()) >= {"secs", "nsecs"}, "rosapi/get_time has secs and nsecs")

# free-running at 100 Hz of simulated time: consecutive JointState stamps 10 ms of simulated time
# apart per seq (whatever the wall clock does on a loaded machine), seq in order
msgs = []
lock = threading.Lock()


def on_js(m):
    with lock:
        msgs.append(m)


def stamp_s(st):
    return st["secs"] + st["nsecs"] * 1e-9


js = roslibpy.Topic(ros, "/joint_states", "sensor_msgs/JointState")
js.subscribe(on_js)
deadline = time.monotonic() + 30
while time.monotonic() < deadline:
    with lock:
        if len(msgs) >= 50:
            break
    time.sleep(0.05)
with lock:
    got = list(msgs)
n = len(got)
seqs = [m["header"]["seq"] for m in got]
stamps = [stamp_s(m["header"]["stamp"]) for m in got]
last = got[-1] if got else None
print("joint_states received: %d" % n)
check(n >= 50, "/joint_states arrive free-running (got %d)" % n)
check(all(b > a for a, b in zip(seqs, seqs[1:])), "seq increases")
gaps = [(t1 - t0) / (s1 - s0) for t0, t1, s0, s1 in zip(stamps, stamps[1:], seqs, seqs[1:])]
check(all(abs(g - 0.01) < 1e-6 for g in gaps),
      "100 /joint_states per simulated second (stamps 10 ms apart per seq; %.6f..%.6f s)"
      % (min(gaps), max(gaps)))
check(len(last["name"]) == 21 and len(last["position"]) == 21 and len(last["effort"]) == 21, "21 names, positions, efforts")
check(len(desc) == 1 and desc[0] == urdf, "latched /robot_description arrives once on subscribe")

# lockstep: the last stamp received equals values.sim_time after every step
r = call("/sim/set_mode", {"mode": "lockstep"})
check(r["success"], "set_mode lockstep")
r = call("/sim/reset")
check(r["success"], "reset")
time.sleep(0.2)
for k in range(5):
    r = call("/sim/step", {"steps": 10})
    with lock:
        st = msgs[-1]["header"]["stamp"]
    check(st == r["sim_time"], "step %d: last stamp %s == sim_time %s" % (k, st, r["sim_time"]))
check(r["step"] == 50 and r["sim_time"] == {"secs": 0, "nsecs": 50000000}, "50 steps = 0.05 s")


def elbow_after(command, steps=400):
    call("/sim/reset")
    if command:
        pub = roslibpy.Topic(ros, "/joint_command", "humanoid_sim/JointCommand")
        pub.publish(roslibpy.Message({"name": ["r_elbow_y"], "position": [1.2], "velocity": [0.0],
                                      "effort": [0.0], "kp": [60.0], "kd": [2.0]}))
    for _ in range(steps // 100):
        r = call("/sim/step", {"steps": 100})
    with lock:
        m = msgs[-1]
    return m["position"][m["name"].index("r_elbow_y")], r


base, _ = elbow_after(False)
moved, _ = elbow_after(True)
print("r_elbow_y after 0.4 s: no command %.3f, command 1.2: %.3f" % (base, moved))
check(abs(moved - 1.2) < 0.3 and abs(moved - 1.2) < abs(base - 1.2) - 0.3, "a joint command drives the elbow toward its target")

# a bad command is refused as a whole and changes nothing
roslibpy.Topic(ros, "/joint_command", "humanoid_sim/JointCommand").publish(
    roslibpy.Message({"name": ["no_such_joint"], "position": [1.0]}))
st = call("/sim/get_state")
check(st["bad_messages"] >= 1 and st["mode"] == "lockstep", "get_state counts the bad command")


def pelvis_x(push):
    call("/sim/reset")
    if push:
        r = call("/sim/apply_push", {"link": "torso", "force": [-400.0, 0.0, 0.0], "duration": 0.1})
        check(r["success"], "apply_push accepted")
    tf = []
    sub = roslibpy.Topic(ros, "/tf", "tf2_msgs/TFMessage")
    sub.subscribe(lambda m: tf.append(m))
    time.sleep(0.2)
    call("/sim/step", {"steps": 300})
    sub.unsubscribe()
    check(tf and tf[-1]["transforms"][0]["header"]["frame_id"] == "world", "tf starts at world")
    links = set(re.findall(r'<link name="([^"]+)"', urdf))
    children = [tr["child_frame_id"] for tr in tf[-1]["transforms"]]
    parents = {tr["header"]["frame_id"] for tr in tf[-1]["transforms"]} - {"world"}
    check(set(children) == links and len(children) == len(links) and parents <= links,
          "tf frames are exactly the URDF links (%d), each with one parent" % len(links))
    for tr in tf[-1]["transforms"]:
        r = tr["transform"]["rotation"]
        check(abs(r["x"] ** 2 + r["y"] ** 2 + r["z"] ** 2 + r["w"] ** 2 - 1) < 1e-9, "unit quaternion") if tr is tf[-1]["transforms"][-1] else None
    return tf[-1]["transforms"][0]["transform"]["translation"]["x"]


x0, x1 = pelvis_x(False), pelvis_x(True)
print("pelvis x after 0.3 s: no push %.4f, pushed %.4f" % (x0, x1))
check(x1 < x0 - 0.01, "a backward push moves the pelvis backward")

try:
    call("/sim/apply_push", {"link": "nope", "force": [1, 0, 0], "duration": 0.1})
    check(False, "apply_push to an unknown link fails")
except roslibpy.core.ServiceException as e:
    check("unknown link" in str(e), "apply_push to an unknown link fails with a reason")

# load_model: YAML text works and republishes the description; junk fails
r = call("/sim/load_model", {"yaml": BODY}, timeout=10)
check(r["success"] and r["dofs"] == 21, "load_model with the body YAML text")
time.sleep(0.3)
check(len(desc) == 2, "load_model republishes /robot_description")
try:
    call("/sim/load_model", {"yaml": "links: [unterminated"})
    check(False, "load_model with bad YAML fails")
except roslibpy.core.ServiceException as e:
    check("load_model" in str(e), "load_model with bad YAML fails with a reason")
try:
    call("/sim/step", {"steps": -3})
    check(False, "a negative step count fails")
except roslibpy.core.ServiceException:
    check(True, "a negative step count fails")

# free-running under a real-time factor: simulated time never runs ahead of rtf x the wall clock
# (plus the one catch-up round, at most 0.1 s simulated), measured over the wall time from before
# the first request to after the second reply, so these upper bounds hold however busy the
# machine; at rtf 0.5 that also shows the factor slows the simulation (at 1 it would not fit).
# That it runs at all is waited for with a generous deadline rather than timed.
def sim_progress(rtf, seconds):
    check(call("/sim/set_mode", {"mode": "free", "real_time_factor": rtf})["success"], "set_mode free x%g" % rtf)
    w0 = time.monotonic()
    a = stamp_s(call("/sim/get_state")["sim_time"])
    time.sleep(seconds)
    b = stamp_s(call("/sim/get_state")["sim_time"])
    wall = time.monotonic() - w0
    check(b - a <= rtf * wall + 0.11, "rtf %g: %.3f s simulated in %.3f s, within rtf x wall" % (rtf, b - a, wall))
    deadline = time.monotonic() + 30
    while stamp_s(call("/sim/get_state")["sim_time"]) < b + 0.05 and time.monotonic() < deadline:
        time.sleep(0.05)
    check(stamp_s(call("/sim/get_state")["sim_time"]) >= b + 0.05, "rtf %g: the simulation runs on" % rtf)


sim_progress(0.5, 1.0)
sim_progress(2.0, 0.5)
try:
    call("/sim/step", {"steps": 1})
    check(False, "step outside lockstep fails")
except roslibpy.core.ServiceException as e:
    check("lockstep" in str(e), "step outside lockstep fails with a reason")

js.unsubscribe()
ros.terminate()
print("roslibpy: %d checks passed" % checks.passed)
