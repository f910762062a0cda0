// What the viewer's tests share: real processes (an isolated catsim-host, catsim-view,
// catsim-topic), a Foxglove protocol client (@foxglove/ws-protocol's, in node) and
// headless Chromium through Playwright. Paths come from the environment ctest sets:
// CATSIM_BIN (build/bin), CATSIM_VIEW_WEB (the page's npm folder), CATSIM_SOURCE.
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

export const BIN = process.env.CATSIM_BIN;
export const SRC = process.env.CATSIM_SOURCE;
const require = createRequire(join(process.env.CATSIM_VIEW_WEB, "package.json"));
const { FoxgloveClient } = require("@foxglove/ws-protocol");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader, MessageWriter } = require("@foxglove/rosmsg-serialization");
export const WebSocket = require("ws");
export const YAML = require("yaml");
export const { PNG } = require("pngjs");
export { FoxgloveClient, parse, MessageReader, MessageWriter };

const procs = new Set();
const dirs = [];
function cleanup() {
  for (const p of procs) if (p.exitCode === null) p.kill("SIGKILL");
  for (const d of dirs) rmSync(d, { recursive: true, force: true });
}
process.on("exit", cleanup);
for (const s of ["SIGINT", "SIGTERM"]) process.on(s, () => process.exit(130));

export function tempDir() {
  const d = mkdtempSync(join(tmpdir(), "catsim-view-test-"));
  dirs.push(d);
  return d;
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/// a child process whose output is kept; `waitFor(re)` resolves with the match
export function run(cmd, args, opts = {}) {
  const p = spawn(cmd, args, { stdio: ["ignore", "pipe", "pipe"], ...opts });
  procs.add(p);
  p.out = "";
  p.err = "";
  p.stdout.on("data", (d) => (p.out += d));
  p.stderr.on("data", (d) => (p.err += d));
  p.done = new Promise((r) => p.on("exit", (code, sig) => r({ code, sig })));
  p.waitFor = (re, ms = 20000, stream = "both") =>
    new Promise((resolve, reject) => {
      const t0 = Date.now();
      const tick = () => {
        const text = stream === "out" ? p.out : stream === "err" ? p.err : p.out + p.err;
        const m = text.match(re);
        if (m) return resolve(m);
        if (p.exitCode !== null || Date.now() - t0 > ms)
          return reject(new Error(`${cmd} ${args.join(" ")}: no ${re} (exit ${p.exitCode})\n${p.out}\n${p.err}`));
        setTimeout(tick, 20);
      };
      tick();
    });
  return p;
}

/// an isolated host (its own broker: tests run side by side); resolves when tools can join
export async function host(scenario, args = []) {
  const h = run(join(BIN, "catsim-host"), [scenario, "--isolated", ...args]);
  const m = await h.waitFor(/tools join with --host (\d+)/);
  h.pid_ = m[1];
  return h;
}

/// catsim-view on a free port; resolves with the process and its address
export async function viewer(args) {
  const v = run(join(BIN, "catsim-view"), ["--port", "0", ...args]);
  const m = await v.waitFor(/catsim-view: http:\/\/([\d.]+):(\d+)\//, 20000, "out");
  v.http = `http://${m[1]}:${m[2]}/`;
  v.ws = `ws://${m[1]}:${m[2]}/`;
  v.port = Number(m[2]);
  return v;
}

/// a Foxglove protocol client: channels by topic, decoded messages per subscribed topic
export function foxglove(url) {
  return new Promise((resolve, reject) => {
    const ws = new WebSocket(url, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
    const c = new FoxgloveClient({ ws });
    c.channels = new Map();
    c.got = new Map(); // topic -> [{t, msg, bytes}]
    c.time = null;
    const subs = new Map();
    let opened = false;
    c.on("error", (e) => !opened && reject(e));
    c.on("serverInfo", (info) => (c.info = info));
    c.on("time", (t) => (c.time = Number(t.timestamp)));
    c.on("advertise", (chans) => {
      for (const ch of chans) c.channels.set(ch.topic, { ...ch, reader: new MessageReader(parse(ch.schema)) });
      if (!opened) {
        opened = true;
        resolve(c);
      }
    });
    c.on("message", ({ subscriptionId, timestamp, data }) => {
      const topic = subs.get(subscriptionId);
      const ch = c.channels.get(topic);
      const bytes = Buffer.from(data.buffer, data.byteOffset, data.byteLength);
      c.got.get(topic).push({ t: Number(timestamp), msg: ch.reader.readMessage(bytes), bytes });
    });
    c.sub = (topic) => {
      const ch = c.channels.get(topic);
      if (!ch) throw new Error(`${topic} is not advertised`);
      c.got.set(topic, []);
      subs.set(c.subscribe(ch.id), topic);
    };
    c.control = (command, extra = {}) => {
      const ch = c.channels.get("/catsim/control");
      if (!c.controlId) {
        c.controlId = c.advertise({ topic: "/catsim/control", encoding: "ros1", schemaName: "catsim_msgs/Control" });
        c.controlWriter = new MessageWriter(parse(ch.schema));
      }
      c.sendMessage(c.controlId, c.controlWriter.writeMessage({ command, steps: 0, rtf: 0, ...extra }));
    };
  });
}

/// messages `catsim-topic echo` prints, parsed
export function echoDocs(text) {
  return text
    .split(/^---$/m)
    .map((d) => d.trim())
    .filter(Boolean)
    .map((d) => YAML.parse(d));
}

/// sim time (s) the host's /clock shows now, through catsim-topic (history 1: also while paused)
export async function clockNow(hostPid) {
  const p = run(join(BIN, "catsim-topic"), ["--host", hostPid, "echo", "/clock", "-n", "1"]);
  await p.done;
  const d = echoDocs(p.out)[0];
  return d.clock.secs + d.clock.nsecs * 1e-9;
}

export async function browser() {
  const { chromium } = require("playwright-core");
  return chromium.launch({
    executablePath: "/usr/bin/chromium",
    // WebGL in software (SwiftShader behind --use-gl=egl: 2-4x the frames of ANGLE's Vulkan path
    // here); no background connections (the machine's network is closed)
    args: [...(process.env.CATSIM_GL_ARGS ?? "--use-gl=egl").split(" "), "--no-sandbox",
      "--disable-background-networking", "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
}

/// the page at `url` in a new tab: its page, the errors it throws, and st() (its state)
export async function openPage(b, url, viewport = { width: 1280, height: 720 }) {
  const page = await b.newPage({ viewport });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(url);
  const st = () => page.evaluate(() => JSON.parse(JSON.stringify(window.catsimView.state)));
  return { page, errors, st };
}

export async function until(what, fn, ms = 15000) {
  const t0 = Date.now();
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() - t0 > ms) throw new Error(`timed out waiting for ${what}`);
    await sleep(50);
  }
}
