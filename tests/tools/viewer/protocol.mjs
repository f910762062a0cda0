// A Foxglove protocol client (@foxglove/ws-protocol's own, in node) subscribes to
// /ego/odom through catsim-view and decodes the same values `catsim-topic echo`
// prints for the same messages; the server's info, channels and time are the protocol's.
import assert from "node:assert/strict";
import { join } from "node:path";
import { BIN, SRC, echoDocs, foxglove, host, run, tempDir, viewer } from "./lib.mjs";

const dir = tempDir();
const h = await host(join(SRC, "configs/paper_velocity_control.yaml"), ["--rtf", "1", "--duration", "4", `out:=${dir}`]);
const echo = run(join(BIN, "catsim-topic"), ["--host", h.pid_, "echo", "/ego/odom"]);
const v = await viewer(["--host", h.pid_]);
const c = await foxglove(v.ws);

assert.equal(c.info.name, "catsim-view");
assert.deepEqual(c.info.supportedEncodings, ["ros1"]);
for (const cap of ["clientPublish", "time"]) assert.ok(c.info.capabilities.includes(cap), cap);
assert.equal(c.info.metadata.mode, "live");
const odom = c.channels.get("/ego/odom");
assert.equal(odom.encoding, "ros1");
assert.equal(odom.schemaName, "nav_msgs/Odometry");
// the schema is the full ROS definition (what genmsg gives ROS nodes and rosbag)
assert.ok(/^Header header$/m.test(odom.schema) && /^MSG: geometry_msgs\/PoseWithCovariance$/m.test(odom.schema), "schema");
for (const t of ["/ego/vel", "/leader/odom", "/world/state", "/world/description", "/clock", "/catsim/control"])
  assert.ok(c.channels.has(t), `${t} advertised`);
c.sub("/ego/odom");

const hr = await h.done;
assert.equal(hr.code, 0, h.err);
await echo.done;
const vr = await v.done;
assert.equal(vr.code, 0, v.err);
assert.match(v.out, /the host has ended/);
assert.ok(c.time > 3.5e9, `time ${c.time}`);

const key = (s) => `${s.secs ?? s.sec}.${s.nsecs ?? s.nsec}`;
const fromEcho = new Map(echoDocs(echo.out).map((d) => [key(d.header.stamp), d]));
const got = c.got.get("/ego/odom");
let matched = 0;
for (const { t, msg } of got) {
  assert.equal(t, msg.header.stamp.sec * 1e9 + msg.header.stamp.nsec, "message time = its stamp (sim time)");
  const e = fromEcho.get(key(msg.header.stamp));
  if (!e) continue;
  matched += 1;
  assert.equal(msg.header.seq, e.header.seq);
  assert.equal(msg.header.frame_id, e.header.frame_id);
  assert.equal(msg.child_frame_id, e.child_frame_id);
  assert.deepEqual({ ...msg.pose.pose.position }, e.pose.pose.position);
  assert.deepEqual({ ...msg.pose.pose.orientation }, e.pose.pose.orientation);
  assert.deepEqual({ ...msg.twist.twist.linear }, e.twist.twist.linear);
  assert.deepEqual({ ...msg.twist.twist.angular }, e.twist.twist.angular);
  assert.deepEqual(Array.from(msg.pose.covariance), e.pose.covariance);
}
// 20 Hz for the ~3 s both watched; a tool's queue may drop a few under load
assert.ok(matched >= 40, `only ${matched} of ${got.length} messages matched catsim-topic's ${fromEcho.size}`);
const moving = got.filter((g) => g.msg.twist.twist.linear.x > 1).length;
assert.ok(moving > 10, "the ego drives");
console.log(`protocol: ${matched} /ego/odom messages decoded as catsim-topic echo shows them`);

// what the viewer asks of the host: at most --max-rate messages per second of wall time of a
// channel, unless another tool wants every one (then all come)
{
  const dir2 = tempDir();
  const h2 = await host(join(SRC, "configs/paper_velocity_control.yaml"), ["--rtf", "4", "--duration", "40", `out:=${dir2}`]);
  const v2 = await viewer(["--host", h2.pid_, "--max-rate", "10"]);
  const c2 = await foxglove(v2.ws);
  c2.sub("/world/state"); // 100 Hz of sim time, 400 Hz of wall time at --rtf 4
  await new Promise((r) => setTimeout(r, 500));
  const n0 = c2.got.get("/world/state").length;
  await new Promise((r) => setTimeout(r, 2000));
  const capped = c2.got.get("/world/state").length - n0;
  assert.ok(capped >= 10 && capped <= 24, `--max-rate 10: ${capped} messages in 2 s`);
  const all = run(join(BIN, "catsim-topic"), ["--host", h2.pid_, "hz", "/world/state"]);
  await new Promise((r) => setTimeout(r, 1000));
  const n1 = c2.got.get("/world/state").length;
  await new Promise((r) => setTimeout(r, 1000));
  const uncapped = c2.got.get("/world/state").length - n1;
  assert.ok(uncapped > 150, `with catsim-topic taking every message: ${uncapped} in 1 s`);
  all.kill("SIGINT");
  h2.kill("SIGTERM");
  assert.equal((await h2.done).code, 0, h2.err);
  await v2.done;
  console.log(`protocol: --max-rate 10 gave ${capped} messages in 2 s; with a tool taking all, ${uncapped} in 1 s`);
}
