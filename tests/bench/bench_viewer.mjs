// bench_viewer: the page's frames per second in headless Chromium with the ring
// road's 22 cars and car0's 3-D lidar selected, and the host's real-time factor
// with and without a viewer (and the page) attached, measured in the same run.
//   build/bin/bench_viewer [--quick]      (targets: >= 30 fps; the host slowed by < 5 %)
import { join } from "node:path";
import { SRC, browser, foxglove, host, openPage, sleep, tempDir, until, viewer } from "../tools/viewer/lib.mjs";

const quick = process.argv.includes("--quick");
const dir = tempDir();
const ring = join(SRC, "configs/ring_road.yaml");
const simSeconds = quick ? 400 : 900;

// 1. fps: the ring at real time, car0 (with its lidar) selected
const h = await host(ring, ["lidar:=true", "--rtf", "1", "--duration", "600", `out:=${join(dir, "fps")}`]);
const v = await viewer(["--host", h.pid_]);
const b = await browser();
const { st } = await openPage(b, v.http);
await until("22 cars and a point cloud", async () => {
  const s = await st();
  return Object.keys(s.vehicles).length === 22 && s.cloudPoints > 1000;
}, 30000);
const f0 = await st(), w0 = Date.now();
await sleep(quick ? 3000 : 10000);
const f1 = await st(), wall = (Date.now() - w0) / 1000;
const fps = (f1.frames - f0.frames) / wall;
console.log(`page: ${fps.toFixed(1)} fps over ${wall.toFixed(1)} s (22 cars, car0's lidar: ${f1.cloudPoints} points, ` +
  `${f1.stateFrames - f0.stateFrames} states drawn; target >= 30)`);
await b.close();
v.kill("SIGINT");
await v.done;
h.kill("SIGTERM");
await h.done;

// 2. the host as fast as it goes: alone, then watched (viewer + page), alternating
async function hostRun(watched, threads = []) {
  // the browser starts before the host: at rtf max the run may be over before a slow start ends
  let vv, bb = watched === true ? await browser() : null;
  const hh = await host(ring, ["lidar:=true", "--rtf", "max", "--duration", String(simSeconds), "--stats", ...threads, `out:=${join(dir, "rtf")}`]);
  if (watched === "server") {
    // the viewer's server alone: a protocol client takes what the page takes
    vv = await viewer(["--host", hh.pid_]);
    const c = await foxglove(vv.ws);
    for (const t of ["/world/state", "/world/description", "/car0/velodyne_points", "/car0/lead_dist", "/car0/rel_vel"])
      if (c.channels.has(t)) c.sub(t);
  } else if (watched) {
    vv = await viewer(["--host", hh.pid_]);
    const p = await bb.newPage({ viewport: { width: 1280, height: 720 } });
    await p.goto(vv.http).catch((e) => {
      throw new Error(`${e.message}\nviewer: ${vv.out}${vv.err}\nhost: ${hh.err.slice(-500)}`);
    });
  }
  await hh.done;
  if (bb) await bb.close();
  if (vv) await vv.done;
  return Number((hh.err + hh.out).match(/real-time factor ([\d.]+)x/)[1]);
}
const alone = [], served = [], watched = [];
for (let i = 0; i < (quick ? 1 : 3); i++) {
  alone.push(await hostRun(false));
  served.push(await hostRun("server"));
  watched.push(await hostRun(true));
}
const med = (a) => [...a].sort((x, y) => x - y)[Math.floor(a.length / 2)];
const show = (a) => a.map((x) => x.toFixed(1)).join(" ") + "x";
console.log(`host, rtf max, ${simSeconds} s of the ring with car0's lidar: alone ${show(alone)}; ` +
  `a client through catsim-view ${show(served)} (${(med(served) / med(alone)).toFixed(2)} of alone); ` +
  `the page in Chromium ${show(watched)} (${(med(watched) / med(alone)).toFixed(2)}; it shares the machine's cores)`);
// the host on one thread: a core left for the viewer (the host takes every core by default)
const alone1 = [], served1 = [];
for (let i = 0; i < (quick ? 1 : 3); i++) {
  alone1.push(await hostRun(false, ["--threads", "1"]));
  served1.push(await hostRun("server", ["--threads", "1"]));
}
console.log(`host --threads 1: alone ${show(alone1)}; a client through catsim-view ${show(served1)} ` +
  `(${(med(served1) / med(alone1)).toFixed(2)} of alone; target >= 0.95)`);

// 3. at real time (what a watched run is): the rtf the host holds with the viewer
const hr = await host(ring, ["lidar:=true", "warmup:=0", "--rtf", "1", "--duration", quick ? "5" : "20", "--stats", `out:=${join(dir, "rt")}`]);
const vr = await viewer(["--host", hr.pid_]);
const br = await browser();
const pr = await br.newPage({ viewport: { width: 1280, height: 720 } });
await pr.goto(vr.http);
await hr.done;
await br.close();
await vr.done;
const mr = (hr.err + hr.out).match(/real-time factor ([\d.]+)x/);
console.log(`host, rtf 1, watched: ${mr[1]}x real time (target: 1.0, i.e. not slowed)`);
