// The README's commands, as a new user runs them: `catsim-view SCENARIO` starts the
// paper's experiment (and the ring road) at real time with the page on the printed
// address; the screenshots the README shows are taken here (CATSIM_BUILD/test-output/docs).
import assert from "node:assert/strict";
import { mkdirSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { BIN, SRC, browser, openPage, run, sleep, tempDir, until } from "./lib.mjs";

const dir = tempDir();
const docs = join(process.env.CATSIM_BUILD ?? dir, "test-output", "docs");
mkdirSync(docs, { recursive: true });
const b = await browser();

async function shoot(scenario, file, seconds, check) {
  // the README's command (with a free port and a private output folder)
  const v = run(join(BIN, "catsim-view"), [join(SRC, scenario), "--port", "0", `out:=${join(dir, file.replace(".png", ""))}`], {
    env: { ...process.env },
  });
  const m = await v.waitFor(/catsim-view: (http:\/\/127\.0\.0\.1:\d+\/) \(Foxglove, Lichtblick: ws:\/\/127\.0\.0\.1:\d+\)/, 30000, "out");
  const { page, errors, st } = await openPage(b, m[1], { width: 1440, height: 810 });
  await until("the run on the page", async () => (await st()).simTime > 1, 30000);
  const t0 = (await st()).simTime, w0 = Date.now();
  await until("the run on the page", async () => (await st()).simTime > seconds, (seconds + 20) * 1000);
  const s = await st();
  // over the whole watch, not the page's last second: a host delayed by a busy machine catches up
  const rtf = (s.simTime - t0) / ((Date.now() - w0) / 1000);
  assert.ok(rtf > 0.8 && rtf < 1.2, `${scenario}: it runs at real time (${rtf.toFixed(2)}x over ${s.simTime - t0} s)`);
  check(s);
  await sleep(400);
  writeFileSync(join(docs, file), await page.screenshot());
  assert.deepEqual(errors, []);
  await page.close();
  v.kill("SIGINT"); // Ctrl-C: the viewer stops its host
  const r = await v.done;
  assert.equal(r.code, 0, v.out + v.err);
  assert.ok(!/catsim-view: the host has ended/.test(v.out), "the viewer ended the host, not the reverse");
  return s;
}

const paper = await shoot("configs/paper_velocity_control.yaml", "viewer-paper.png", 9, (s) => {
  assert.deepEqual(Object.keys(s.vehicles).sort(), ["ego", "leader"]);
  assert.equal(s.selected, "ego");
  assert.ok(s.laserRays >= 3, `the ego's laser rays: ${s.laserRays}`);
});
const ring = await shoot("configs/ring_road.yaml", "viewer-ring.png", 6, (s) => {
  assert.equal(Object.keys(s.vehicles).length, 22);
  assert.ok(s.world.ring, "the ring is drawn");
});
await b.close();
// nothing left running
const ps = run("pgrep", ["-f", `catsim-host ${SRC}/configs/`]);
await ps.done;
assert.equal(ps.out.trim(), "", "a host outlived its viewer");
console.log(`docs: the paper (${paper.laserRays} laser rays) and the ring road (22 cars) at real time; screenshots in ${docs}`);
