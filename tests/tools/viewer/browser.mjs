// End to end in headless Chromium: a host with two cars, the page on catsim-view.
// The page draws both cars at the poses the host publishes (its state against
// catsim-topic's echo of /world/state, and the saved screenshot's pixels where the
// page says each car is); Pause stops the host's sim time, Step runs one tick,
// Resume lets it go on; the page says when the run has ended.
import assert from "node:assert/strict";
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { BIN, PNG, SRC, browser, clockNow, host, openPage, run, sleep, tempDir, until, viewer } from "./lib.mjs";

const dir = tempDir();
const out = join(process.env.CATSIM_BUILD ?? dir, "test-output");
mkdirSync(out, { recursive: true });
const h = await host(join(SRC, "configs/paper_velocity_control.yaml"), ["--rtf", "1", "--duration", "120", `out:=${dir}`]);
const echo = run(join(BIN, "catsim-topic"), ["--host", h.pid_, "echo", "/world/state", "--csv"]);
const v = await viewer(["--host", h.pid_]);
const b = await browser();
const { page, errors, st } = await openPage(b, v.http);

await until("both cars on the page", async () => {
  const s = await st();
  return s.connected && s.vehicles.leader && s.vehicles.ego && s.simTime > 1.5 && s.frames > 5;
}, 30000);
assert.equal((await st()).mode, "live");
assert.equal((await st()).selected, "ego", "the controlled car is selected");
// the ego's laser (30 scans a second) is drawn without a GPU buffer left behind per scan
await until("laser rays", async () => (await st()).laserRays > 0);
const gpu = await page.evaluate(() => window.catsimView.scene.renderer.info.memory);
assert.ok(gpu.geometries < 30, `${gpu.geometries} geometries on the GPU`);

// Pause: the host's sim time stops
await page.click("#pause");
await sleep(600);
const c1 = await clockNow(h.pid_);
await sleep(1200);
const c2 = await clockNow(h.pid_);
assert.equal(c2, c1, `sim time went on while paused: ${c1} -> ${c2}`);
await until("the page at the paused time", async () => Math.abs((await st()).simTime - c1) < 1e-9);

// the page's cars are where the host put them: the /world/state of the same time
echo.kill("SIGINT");
await echo.done;
const s = await st();
const rows = echo.out.trim().split("\n");
const head = rows[0].split(",");
const row = rows.map((r) => r.split(",")).find((r) => Math.abs(Number(r[0]) * 1e9 - s.stateTime) < 1);
assert.ok(row, `catsim-topic saw no /world/state at ${s.stateTime} ns (${rows.length - 1} rows)`);
const col = (name) => Number(row[head.indexOf(name)]);
for (let i = 0; row[head.indexOf(`name_${i}`)] !== undefined && head.indexOf(`name_${i}`) >= 0; i++) {
  const name = row[head.indexOf(`name_${i}`)];
  const car = s.vehicles[name];
  assert.ok(car, `${name} is on the page`);
  assert.equal(car.x, col(`pose_${i}.position.x`), `${name} x`);
  assert.equal(car.y, col(`pose_${i}.position.y`), `${name} y`);
  assert.equal(car.z, col(`pose_${i}.position.z`), `${name} z`);
  const qz = col(`pose_${i}.orientation.z`), qw = col(`pose_${i}.orientation.w`);
  const qx = col(`pose_${i}.orientation.x`), qy = col(`pose_${i}.orientation.y`);
  assert.ok(Math.abs(car.yaw - Math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))) < 1e-12, `${name} yaw`);
}
assert.ok(s.vehicles.leader.x - s.vehicles.ego.x > 10, "the leader drives ahead of the ego");

// the screenshot: each car's colour where the page says it draws the car, once the view is at
// rest (the orbit camera's damping goes on for frames after the pause; software GL on a loaded
// machine draws few a second): the page's positions the same before and after the shot
await sleep(300);
const positions = () => page.evaluate(() => window.catsimView.screenPositions());
let shot, where;
for (let tries = 0; ; tries++) {
  const before = await positions();
  shot = await page.screenshot();
  where = await positions();
  const still = ["leader", "ego"].every((k) => Math.hypot(before[k][0] - where[k][0], before[k][1] - where[k][1]) < 0.5);
  if (still) break;
  assert.ok(tries < 50, `the view never came to rest: ${JSON.stringify(before)} -> ${JSON.stringify(where)}`);
  await sleep(200);
}
writeFileSync(join(out, "viewer-two-cars.png"), shot);
const png = PNG.sync.read(shot);
const near = (x0, y0, test) => {
  for (let dy = -6; dy <= 6; dy++)
    for (let dx = -6; dx <= 6; dx++) {
      const x = Math.round(x0 + dx), y = Math.round(y0 + dy);
      if (x < 0 || y < 0 || x >= png.width || y >= png.height) continue;
      const k = 4 * (y * png.width + x);
      if (test(png.data[k], png.data[k + 1], png.data[k + 2])) return true;
    }
  return false;
};
assert.ok(near(...where.leader, (r, g, bl) => r > g + 50 && r > bl + 50), `no red leader at ${where.leader}`);
assert.ok(near(...where.ego, (r, g, bl) => bl > r + 40 && bl > g), `no blue ego at ${where.ego}`);
// and not somewhere else: the ground between them is not a car's colour
const mid = [(where.leader[0] + where.ego[0]) / 2, (where.leader[1] + where.ego[1]) / 2 + 60];
assert.ok(!near(...mid, (r, g, bl) => r > g + 50 && r > bl + 50), "red drawn away from the leader");

// Step: one tick (the scenario's 10 ms), still paused
await page.click("#step");
await until("one tick", async () => Math.abs((await clockNow(h.pid_)) - (c2 + 0.01)) < 1e-9, 5000);
await sleep(500);
assert.ok(Math.abs((await clockNow(h.pid_)) - (c2 + 0.01)) < 1e-9, "a step runs one tick and pauses");

// Resume: it goes on
await page.click("#resume");
await sleep(1500);
const c3 = await clockNow(h.pid_);
assert.ok(c3 > c2 + 0.8, `sim time did not go on after resume: ${c2} -> ${c3}`);

// the run ends: the page says so and keeps its last frame
h.kill("SIGTERM");
assert.equal((await h.done).code, 0, h.err);
await until("the page says the run ended", async () => (await st()).ended, 10000);
assert.ok(Object.keys((await st()).vehicles).length === 2);
assert.equal((await v.done).code, 0, v.err);
assert.deepEqual(errors, []);
await b.close();
console.log(`browser: both cars drawn at the host's poses; pause ${c1} s, step +10 ms, resume -> ${c3} s`);
