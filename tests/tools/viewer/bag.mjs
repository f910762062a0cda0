// A bag opened in catsim-view shows the same frames as the live run that recorded
// it: /world/state through the Foxglove protocol, byte for byte, live and played;
// the page in bag mode seeks (the timeline), pauses and steps, and draws the frame
// of the time it shows.
import assert from "node:assert/strict";
import { join } from "node:path";
import { BIN, SRC, browser, foxglove, host, openPage, run, sleep, tempDir, until, viewer } from "./lib.mjs";

const dir = tempDir();
const h = await host(join(SRC, "configs/paper_velocity_control.yaml"), ["--rtf", "2", "--duration", "5", `out:=${dir}`]);
const odomBag = join(dir, "odom.bag");
const rec = run(join(BIN, "catsim-bag"), ["--host", h.pid_, "record", "/leader/odom", "/ego/odom", "-O", odomBag]);
const live = await viewer(["--host", h.pid_]);
const lc = await foxglove(live.ws);
lc.sub("/world/state");
assert.equal((await h.done).code, 0, h.err);
assert.equal((await live.done).code, 0, live.err);
await rec.done;
const liveFrames = new Map(lc.got.get("/world/state").map((f) => [f.t, f]));
assert.ok(liveFrames.size > 300, `live: ${liveFrames.size} frames`);

// the bag, played at 20x through the protocol
const bag = join(dir, "paper.bag");
const pv = await viewer([bag]);
assert.match(pv.out, /paper\.bag: \d+ messages/);
const bc = await foxglove(pv.ws);
assert.equal(bc.info.metadata.mode, "bag");
assert.ok(Number(bc.info.metadata.end) > 4.9, `bag end ${bc.info.metadata.end}`);
bc.control(1); // pause, then start over at 20x from the beginning
bc.setParameters([{ name: "catsim.playback.time", value: 0, type: "float64" }]);
await sleep(200);
bc.sub("/world/state");
bc.control(4, { rtf: 20 });
bc.control(2);
await until("the bag played to its end", () => bc.time !== null && bc.time >= Number(bc.info.metadata.end) * 1e9 - 1, 20000);
await sleep(300);
const played = bc.got.get("/world/state");
let same = 0;
for (const f of played) {
  const l = liveFrames.get(f.t);
  if (!l) continue;
  assert.ok(l.bytes.equals(f.bytes), `frame at ${f.t} ns differs between the live run and its bag`);
  same += 1;
}
assert.ok(same >= 0.95 * liveFrames.size, `only ${same} of ${liveFrames.size} live frames were played from the bag`);

// the page on the bag: pause, seek to 2.5 s, the cars of that frame; a step
const b = await browser();
const { page, errors, st } = await openPage(b, pv.http);
await until("the page on the bag", async () => (await st()).mode === "bag" && (await st()).stateFrames > 0);
assert.ok(await page.isVisible("#timeline"), "a bag has a timeline");
// it is paused at the end (the page knows: its button says Play): Play starts over
await until("the page knows the player is paused", async () => (await st()).simTime !== null && (await st()).paused);
assert.equal(await page.textContent("#tl-play"), "Play");
await page.click("#tl-play");
await until("playing from the start", async () => (await st()).simTime < 4 || !(await st()).paused);
await page.click("#tl-play"); // pause
assert.ok((await st()).paused);
await page.$eval("#tl-slider", (el) => {
  el.value = "2.5";
  el.dispatchEvent(new Event("input"));
  el.dispatchEvent(new Event("change"));
});
const at = Math.max(...[...liveFrames.keys()].filter((t) => t <= 2.5e9));
await until(`the frame at ${at} ns`, async () => (await st()).stateTime === at, 10000);
const s = await st();
const want = liveFrames.get(at).msg;
want.name.forEach((name, i) => {
  assert.equal(s.vehicles[name].x, want.pose[i].position.x, `${name} x at 2.5 s`);
  assert.equal(s.vehicles[name].y, want.pose[i].position.y, `${name} y at 2.5 s`);
});
assert.ok(Math.abs(s.simTime - 2.5) < 1e-9, `time ${s.simTime}`);
await page.click("#step");
await until("a step of the bag", async () => Math.abs((await st()).simTime - 2.51) < 1e-6, 5000);
await sleep(300);
assert.ok(Math.abs((await st()).simTime - 2.51) < 1e-6, "a step moves to the next tick and stays");
pv.kill("SIGINT");
assert.equal((await pv.done).code, 0, pv.err);

// a bag of odometry only (no /world/state): a car per /<robot>/odom, at the same poses
const ov = await viewer([odomBag]);
await page.goto(ov.http);
await until("the cars of the odometry", async () => Object.keys((await st()).vehicles).length === 2);
await page.click("#tl-play");
await page.$eval("#tl-slider", (el) => {
  el.value = "2.5";
  el.dispatchEvent(new Event("input"));
  el.dispatchEvent(new Event("change"));
});
// the two cars' odometry at 2.5 s come as two messages (and the bag plays on from there):
// a look between them sees one car at 2.5 s and the other not yet
const atSeek = (s) =>
  s.stateTime === 2.5e9 && want.name.every((name, i) => Math.abs(s.vehicles[name]?.x - want.pose[i].position.x) < 1e-9);
let so = null;
await until("the odometry at 2.5 s", async () => atSeek((so = await st())), 10000);
want.name.forEach((name, i) => {
  assert.ok(Math.abs(so.vehicles[name].x - want.pose[i].position.x) < 1e-9, `${name} x from its odometry`);
});
ov.kill("SIGINT");
assert.equal((await ov.done).code, 0, ov.err);

// a bag recorded before catsim_msgs/WorldDescription (its world as YAML text in a
// std_msgs/String): offered as the message, the page draws that world
const legacy = await viewer([join(SRC, "tests/data/legacy_text_world.bag")]);
const gc = await foxglove(legacy.ws);
assert.equal(gc.channels.get("/world/description").schemaName, "catsim_msgs/WorldDescription");
gc.sub("/world/description");
await until("the old bag's world", () => gc.got.get("/world/description").length > 0, 10000);
const world = gc.got.get("/world/description")[0].msg;
assert.equal(world.world, "neighborhood");
assert.equal(world.objects.length, 10);
const house = world.objects.find((o) => o.name === "house_2");
assert.deepEqual([house.shape, house.size.x, house.size.y, house.pose.position.x], ["box", 10, 8, 48]);
assert.ok(Math.abs(2 * Math.atan2(house.pose.orientation.z, house.pose.orientation.w) - 0.3) < 1e-9, "house_2's yaw");
assert.deepEqual(world.vehicles.map((v) => [v.robot, world.models[v.model].name]), [["ego", "catvehicle"], ["lead", "catvehicle"]]);
await page.goto(legacy.http);
await until("the page draws the old bag's world", async () => (await st()).world?.name === "neighborhood");
assert.equal((await st()).world.objects, 10);
assert.deepEqual(errors, []);
await b.close();
legacy.kill("SIGINT");
assert.equal((await legacy.done).code, 0, legacy.err);
console.log(`bag: ${same} of ${liveFrames.size} live frames played byte-identical; the page seeks to 2.5 s and steps; a bag of odometry only draws both cars; an old bag's text world is drawn`);
