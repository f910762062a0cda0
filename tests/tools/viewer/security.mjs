// What catsim-view refuses, none of it disturbing the host: paths outside its page
// (plain, encoded, doubled, backslashes, NUL), methods but GET/HEAD, oversized
// headers, a missing or wrong subprotocol, oversized and malformed frames, more
// clients than its limit, and a client that stops reading. It binds to loopback
// unless --bind says otherwise, and refuses a bad address or a port in use in one line.
import assert from "node:assert/strict";
import net from "node:net";
import { join } from "node:path";
import { BIN, FoxgloveClient, SRC, WebSocket, clockNow, foxglove, host, run, sleep, tempDir, until, viewer } from "./lib.mjs";

const dir = tempDir();
const h = await host(join(SRC, "configs/paper_velocity_control.yaml"), ["--rtf", "1", "--duration", "40", `out:=${dir}`]);
const v = await viewer(["--host", h.pid_, "--max-clients", "3"]);
const t0 = await clockNow(h.pid_);
const w0 = Date.now();

/// one raw HTTP exchange: status and body
function raw(port, text, addr = "127.0.0.1") {
  return new Promise((resolve, reject) => {
    const s = net.connect(port, addr);
    let data = "";
    s.on("connect", () => s.write(text));
    s.on("data", (d) => (data += d));
    s.on("end", () => resolve({ status: Number(data.split(" ")[1]), data }));
    s.on("error", reject);
    s.setTimeout(5000, () => (s.destroy(), resolve({ status: 0, data })));
  });
}
const get = (path) => raw(v.port, `GET ${path} HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n`);

// the page itself
const index = await get("/");
assert.equal(index.status, 200);
assert.match(index.data, /<title>catsim-view<\/title>/);
assert.equal((await get("/main.js")).status, 200);
assert.equal((await raw(v.port, "HEAD /main.js HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n")).status, 200);
// nothing outside it
for (const p of ["/../../../../etc/passwd", "/%2e%2e/%2e%2e/%2e%2e/etc/passwd", "/..%2f..%2f..%2fetc%2fpasswd",
  "/%2E%2E/%2E%2E/etc/passwd", "/.%2e/.%2e/etc/passwd", "/..\\..\\etc\\passwd", "/main.js%00.html", "/%zz",
  "//etc/passwd", "/.hidden", "/./index.html", "etc/passwd", "/%c0%ae%c0%ae/etc/passwd"]) {
  const r = await get(p);
  assert.ok(r.status === 400 || r.status === 404, `${p}: ${r.status}`);
  assert.ok(!/root:/.test(r.data), `${p} leaked /etc/passwd`);
}
assert.equal((await get("/%252e%252e/etc/passwd")).status, 404, "a doubly encoded path is a (missing) file name");
assert.equal((await get("/no-such-file.js")).status, 404);
assert.equal((await raw(v.port, "POST / HTTP/1.1\r\nHost: x\r\nContent-Length: 2\r\nConnection: close\r\n\r\nhi")).status, 405);
const big = await raw(v.port, `GET / HTTP/1.1\r\nHost: x\r\nX-Big: ${"a".repeat(64 * 1024)}\r\n\r\n`);
assert.ok(big.status === 400 || big.status === 0, `64 KiB header: ${big.status}`);
assert.equal((await raw(v.port, "BREW /pot HTCPCP/1.0\r\n\r\n")).status, 400);

// WebSocket: the subprotocol is required
const refused = (protocols) =>
  new Promise((resolve) => {
    const ws = new WebSocket(v.ws, protocols);
    ws.on("unexpected-response", (_req, res) => resolve(res.statusCode));
    ws.on("open", () => (ws.close(), resolve(101)));
    ws.on("error", () => resolve(-1));
  });
assert.equal(await refused([]), 400, "no subprotocol");
assert.equal(await refused(["foxglove.websocket.v2", "json"]), 400, "a wrong subprotocol");

// a client with bad frames: statuses, and it still works after
const a = await foxglove(v.ws);
const statuses = [];
a.on("status", (s) => statuses.push(s));
const sock = new WebSocket(v.ws, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
await new Promise((r) => sock.on("open", r));
const replies = [];
sock.on("message", (d, isBinary) => !isBinary && replies.push(JSON.parse(d.toString())));
for (const bad of ["not json", "[1,2]", '{"op": 7}', '{"op":"subscribe"}', '{"op":"subscribe","subscriptions":[{"id":1,"channelId":99999}]}',
  '{"op":"subscribe","subscriptions":[{"id":"x","channelId":1}]}', '{"op":"explode"}', '{"op":"advertise","channels":[{"id":1,"topic":"/x","encoding":"json","schemaName":"a"}]}'])
  sock.send(bad);
sock.send(Buffer.from([7, 1, 2]));
sock.send(Buffer.from([1, 9, 9, 9, 9, 0]));
await until("an error status for each", () => replies.filter((r) => r.op === "status" && r.level === 2).length >= 10, 5000);
// client publish of a message that is not its type: a status, the host unharmed
sock.send(JSON.stringify({ op: "advertise", channels: [{ id: 5, topic: "/catsim/control", encoding: "ros1", schemaName: "catsim_msgs/Control" }] }));
sock.send(Buffer.from([1, 5, 0, 0, 0, 1, 2]));
await until("a refused publish", () => replies.some((r) => r.op === "status" && /not a catsim_msgs\/Control/.test(r.message)), 5000);
// an oversized frame (2 MiB, the limit is 1 MiB) closes that client: 1009 (message too big)
// when the close frame arrives, 1006 when the unread rest of the frame resets the socket first
const closed = new Promise((r) => sock.on("close", (code) => r(code)));
sock.on("error", () => {});
sock.send("x".repeat(2 << 20));
assert.ok([1009, 1006].includes(await closed), "message too big");
// the well-behaved client still gets messages
a.sub("/clock");
await until("clock messages", () => a.got.get("/clock").length > 5, 5000);

// the client limit: a (1) + b, c = 3; the 4th gets 503 and nothing breaks
const b = await foxglove(v.ws);
const c = await foxglove(v.ws);
const fourth = await new Promise((resolve) => {
  const w = new WebSocket(v.ws, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
  w.on("error", () => {});
  w.on("unexpected-response", (_q, res) => {
    let body = "";
    res.on("data", (d) => (body += d));
    res.on("end", () => resolve({ code: res.statusCode, body }));
  });
  w.on("open", () => resolve({ code: 101 }));
});
assert.equal(fourth.code, 503);
assert.match(fourth.body, /3 clients are connected/);
c.close();
await sleep(300);
const d = await foxglove(v.ws); // room again
d.sub("/world/state");

// a client that stops reading (its socket paused): the server drops for it, the host goes on
a.close();
await sleep(300);
const stuck = new WebSocket(v.ws, [FoxgloveClient.SUPPORTED_SUBPROTOCOL]);
stuck.on("error", () => {});
await new Promise((r) => stuck.on("open", r));
b.sub("/world/state");
b.sub("/ego/front_laser_points");
await sleep(200);
stuck.send(JSON.stringify({ op: "subscribe", subscriptions: [...b.channels.values()].map((ch, i) => ({ id: i, channelId: ch.id })) }));
await sleep(100);
stuck._socket.pause();
await sleep(3000);
const t1 = await clockNow(h.pid_);
const wall = (Date.now() - w0) / 1000;
assert.ok(t1 - t0 > 0.8 * wall - 0.2, `the host's time went from ${t0} to ${t1} s in ${wall} s of wall time (rtf 1)`);
assert.ok(d.got.get("/world/state").length > 100, "other clients are served");

// bind: loopback only by default (127.0.0.2 is loopback too, but not the bound address)
const reach = (port, addr) =>
  new Promise((resolve) => {
    const s = net.connect(port, addr);
    s.on("connect", () => (s.destroy(), resolve(true)));
    s.on("error", () => resolve(false));
  });
assert.equal(await reach(v.port, "127.0.0.2"), false, "the default bind is 127.0.0.1 only");
const any = await viewer(["--host", h.pid_, "--bind", "0.0.0.0"]);
assert.equal(await reach(any.port, "127.0.0.2"), true, "--bind 0.0.0.0 serves every address");
any.kill("SIGINT");
await any.done;
const badBind = run(join(BIN, "catsim-view"), ["--host", h.pid_, "--bind", "999.1.1.1"]);
assert.equal((await badBind.done).code, 1);
assert.match(badBind.err, /^catsim-view: --bind 999\.1\.1\.1: not an IP address\n$/);
const busy = run(join(BIN, "catsim-view"), ["--host", h.pid_, "--port", String(v.port)]);
assert.equal((await busy.done).code, 1);
assert.match(busy.err, /^catsim-view: cannot listen on 127\.0\.0\.1:\d+: .*\n$/);

// bad input on the command line: one line, exit 1
const junk = join(dir, "junk.bag");
const fsm = await import("node:fs");
fsm.writeFileSync(junk, "not a bag\n");
// a scenario its host refuses: the host's one line, nothing of the viewer's
const refusedScenario = join(dir, "refused.yaml");
fsm.writeFileSync(refusedScenario, "plugins:\n  - plugin: warp_drive\n");
const pageFile = join(dir, "page.txt");
fsm.writeFileSync(pageFile, "not a folder\n");
for (const [args, re] of [
  [[join(dir, "missing.bag")], /^catsim-view: .*missing\.bag: cannot open bag \(No such file or directory\)\n$/],
  [[junk], /^catsim-view: .*junk\.bag: not a ROS bag .*\n$/],
  [[join(dir, "nope.yaml")], /^catsim-view: .*nope\.yaml: no such bag or scenario\n$/],
  [["--port", "70000"], /^catsim-view: --port 70000: not a port \(0\.\.65535\)\n$/],
  [["--frobnicate"], /^catsim-view: unknown argument --frobnicate \(catsim-view --help\)\n$/],
  [["--page", pageFile, junk], /^catsim-view: --page .*page\.txt: is not a folder .*\n$/],
]) {
  const p = run(join(BIN, "catsim-view"), args);
  assert.equal((await p.done).code, 1, args.join(" "));
  assert.match(p.err, re);
}

// the host never noticed
stuck.terminate();
v.kill("SIGINT");
assert.equal((await v.done).code, 0, v.err);
h.kill("SIGTERM");
const hr = await h.done;
assert.equal(hr.code, 0, h.err);
assert.ok(!/warning|error/i.test(h.err), `the host said: ${h.err}`);

// with no other host running: a scenario its host refuses gives the host's one line, exit 1
const own = run(join(BIN, "catsim-view"), [refusedScenario]);
assert.equal((await own.done).code, 1);
assert.match(own.err, /^catsim-host: error: .*refused\.yaml:2:13: plugins\[0\]\.plugin: unknown plugin 'warp_drive'.*\n$/);
console.log("security: traversal, methods, headers, subprotocol, frames, client limit, a stuck client and --bind refused or contained");
