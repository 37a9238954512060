// The bridge seen by roslibjs (Node, the `ws` WebSocket): names without the leading slash,
// a CBOR subscription, rosapi helpers, lockstep stamps, a command, and service failures.
// Usage: node roslibjs_client.js PORT NODE_MODULES. Exits non-zero on the first failed check.
// roslib 2 is an ES module only, so it is imported from the given node_modules folder.
"use strict";
const path = require("path");
const { pathToFileURL } = require("url");
let ROSLIB;

const port = process.argv[2];
let checks = 0;
function check(cond, what) {
  if (!cond) {
    console.log("FAIL: " + what);
    process.exit(1);
  }
  checks++;
  console.log("ok: " + what);
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const watchdog = setTimeout(() => { console.log("FAIL: timed out"); process.exit(1); }, 60000);

function call(ros, name, args) {
  return new Promise((resolve, reject) => {
    const s = new ROSLIB.Service({ ros, name, serviceType: "any" });
    s.callService(args || {}, resolve, (e) => reject(new Error(String(e))));
  });
}

async function main() {
  const mod = await import(pathToFileURL(path.resolve(process.argv[3], "roslib/dist/RosLib.js")).href);
  ROSLIB = mod.default && mod.default.Ros ? mod.default : mod;
  const ros = new ROSLIB.Ros({ url: "ws://127.0.0.1:" + port });
  await new Promise((resolve, reject) => {
    ros.on("connection", resolve);
    ros.on("error", (e) => reject(new Error("connection error " + e)));
  });
  check(true, "connected");

  const topics = await new Promise((res, rej) => ros.getTopics(res, rej));
  check(topics.topics.includes("/joint_states") && topics.types.includes("tf2_msgs/TFMessage"), "getTopics (rosapi/topics without a slash)");
  const services = await new Promise((res, rej) => ros.getServices(res, rej));
  check(services.includes("/sim/step"), "getServices");
  const type = await new Promise((res, rej) => ros.getTopicType("joint_states", res, rej));
  check(type === "sensor_msgs/JointState", "getTopicType");
  const defs = await new Promise((res, rej) => ros.getMessageDetails("tf2_msgs/TFMessage", res, rej));
  const tf = ros.decodeTypeDefs(defs);
  check(tf.transforms[0].header.stamp === "time" && tf.transforms[0].transform.rotation.w === "float64" &&
        tf.transforms[0].child_frame_id === "string", "getMessageDetails, decoded by decodeTypeDefs");
  const nodes = await new Promise((res, rej) => ros.getNodes(res, rej));
  check(nodes.includes("/tentou_sim"), "getNodes");
  const urdf = await new Promise((res) => new ROSLIB.Param({ ros, name: "robot_description" }).get(res));
  check(typeof urdf === "string" && urdf.includes("<robot"), "Param robot_description");

  // a subscription spelled without the slash gets that spelling back; one in CBOR as well
  const js = [], cb = [];
  new ROSLIB.Topic({ ros, name: "joint_states", messageType: "sensor_msgs/JointState" }).subscribe((m) => js.push(m));
  new ROSLIB.Topic({ ros, name: "/clock", messageType: "rosgraph_msgs/Clock", compression: "cbor" }).subscribe((m) => cb.push(m));
  // free-running at 100 Hz of simulated time: consecutive stamps 10 ms apart per seq, however
  // busy the machine (no wall-clock count)
  for (let waited = 0; (js.length < 50 || cb.length < 50) && waited < 30000; waited += 50) await sleep(50);
  const secs = (st) => st.secs + st.nsecs * 1e-9;
  check(js.length >= 50 && cb.length >= 50, "joint_states and /clock arrive free-running (" + js.length + ", " + cb.length + ")");
  let even = true;
  for (let i = 1; i < js.length; i++) {
    const ds = js[i].header.seq - js[i - 1].header.seq, dt = secs(js[i].header.stamp) - secs(js[i - 1].header.stamp);
    even = even && ds > 0 && Math.abs(dt / ds - 0.01) < 1e-6;
  }
  check(even, "100 joint_states per simulated second (stamps 10 ms apart per seq)");
  check(js[js.length - 1].name.length === 21, "21 joint names");
  let clockEven = true;
  for (let i = 1; i < cb.length; i++) {
    const dt = secs(cb[i].clock) - secs(cb[i - 1].clock);
    clockEven = clockEven && dt > 0 && Math.abs(dt / 0.01 - Math.round(dt / 0.01)) < 1e-4;
  }
  check(typeof cb[cb.length - 1].clock.secs === "number" && clockEven, "CBOR /clock decoded, 10 ms steps of simulated time");

  // lockstep
  let r = await call(ros, "sim/set_mode", { mode: "lockstep" });
  check(r.success === true, "set_mode lockstep");
  await call(ros, "sim/reset", {});
  for (let k = 0; k < 5; k++) {
    r = await call(ros, "sim/step", { steps: 20 });
    const st = js[js.length - 1].header.stamp;
    check(st.secs === r.sim_time.secs && st.nsecs === r.sim_time.nsecs,
      "step " + k + ": last stamp equals sim_time " + JSON.stringify(r.sim_time));
  }
  // a command with JS integers for float fields
  const cmd = new ROSLIB.Topic({ ros, name: "joint_command", messageType: "humanoid_sim/JointCommand" });
  await call(ros, "sim/reset", {});
  cmd.publish({ name: ["waist_z"], position: [1], velocity: [0], effort: [0], kp: [300], kd: [20] });
  for (let k = 0; k < 4; k++) r = await call(ros, "sim/step", { steps: 100 });
  const last = js[js.length - 1];
  const q = last.position[last.name.indexOf("waist_z")];
  console.log("waist_z after 0.4 s with target 1: " + q.toFixed(3));
  check(q > 0.3, "the command turns the waist toward its target");

  // failures reach the failure callback with the reason
  let failed = null;
  try { await call(ros, "sim/apply_push", { link: "nope", force: [1, 0, 0], duration: 0.1 }); } catch (e) { failed = e.message; }
  check(failed && failed.includes("unknown link"), "a failed service call carries its reason");
  failed = null;
  try { await call(ros, "no/such/service", {}); } catch (e) { failed = e.message; }
  check(failed && failed.includes("service not found"), "an unknown service fails");
  const gs = await call(ros, "sim/get_state", {});
  check(gs.mode === "lockstep" && gs.step === 400, "get_state");
  await call(ros, "sim/set_mode", { mode: "free", real_time_factor: 1 });
  ros.close();
  clearTimeout(watchdog);
  console.log("roslibjs: " + checks + " checks passed");
}

main().catch((e) => { console.log("FAIL: " + e.stack); process.exit(1); });
