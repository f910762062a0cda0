// catsim-view's page: the scene, the plots and the controls of a live run or a bag,
// all through the Foxglove WebSocket protocol of the server it came from.
// window.catsimView exposes its state (the browser tests read it).
import { Connection } from "./connection.js";
import { Plot } from "./plots.js";
import { Scene, carColor, ringOf } from "./scene.js";
import "./style.css";

const $ = (id) => document.getElementById(id);
const CONTROL = { topic: "/catsim/control", type: "catsim_msgs/Control" };
const CONTROL_DEF = "uint8 PAUSE=1\nuint8 RESUME=2\nuint8 STEP=3\nuint8 RTF=4\nuint8 command\nuint32 steps\nfloat64 rtf\n";

const state = {
  connected: false,
  ended: false,
  mode: null,
  simTime: null, // s
  rtf: null,
  paused: false, // as last asked
  vehicles: {}, // name -> {x, y, z, yaw, speed}
  stateTime: null, // ns of the /world/state drawn
  stateFrames: 0,
  world: null, // {name, objects, ring}
  selected: null,
  laserRays: 0,
  cloudPoints: 0,
  frames: 0,
  fps: 0,
  renderScale: 1, // of the device's pixels: lowered (to 0.6) while frames come slower than 30/s

  bag: null, // {start, end}
  statuses: [],
};

const scene = new Scene($("scene"));
const plots = {
  speed: new Plot($("plot-speed")),
  lead: new Plot($("plot-lead"), [{ name: "lead_dist", color: "#1f77b4" }]),
  rel: new Plot($("plot-rel"), [{ name: "rel_vel", color: "#d62728" }]),
  field: new Plot($("plot-field")),
};
const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/`;
const conn = new Connection(url);
// point clouds (up to a megabyte each) on a connection of their own: on one socket the cars'
// states would wait behind each cloud and arrive in bursts
let bulkConn = null;
function bulk() {
  if (!bulkConn) bulkConn = new Connection(url);
  return bulkConn;
}
const carIndex = new Map();
let lastSpeedSample = -Infinity;
let framed = false;

conn.onState = (s) => {
  state.connected = s === "connected";
  if (s === "closed" && state.mode === "live") {
    state.ended = true;
    $("ended").hidden = false;
  }
  $("conn").textContent = s === "connected" ? state.mode ?? "connected" : s === "closed" ? "disconnected" : s;
  $("conn").className = "pill " + (state.connected ? "ok" : "bad");
};
conn.onStatus = (s) => {
  state.statuses.push(s.message);
  if (state.statuses.length > 50) state.statuses.shift();
  if (s.level >= 1) console.warn("catsim-view:", s.message);
};
conn.onInfo = (info) => {
  state.mode = info.metadata?.mode ?? "live";
  $("conn").textContent = state.mode;
  if (state.mode === "bag") {
    state.bag = { start: Number(info.metadata.start), end: Number(info.metadata.end) };
    $("timeline").hidden = false;
    $("tl-slider").min = state.bag.start;
    $("tl-slider").max = state.bag.end;
    document.title = `catsim-view: ${info.metadata.bag}`;
    // the player's own state (it pauses at the end, another client may have paused it)
    const ask = () => conn.getParameters(["catsim.playback.paused"]);
    ask();
    setInterval(ask, 1000);
  }
};
conn.onParameters = (params) => {
  for (const p of params)
    if (p.name === "catsim.playback.paused" && !controlPending) {
      state.paused = !!p.value;
      $("tl-play").textContent = state.paused ? "Play" : "Pause";
    }
};

// sim time; the real-time factor over the last second of wall time (0 while nothing moves)
const timeSamples = [];
conn.onTime = (ns) => {
  const t = ns * 1e-9;
  if (state.simTime !== null && t < state.simTime - 1e-9) onRewind();
  state.simTime = t;
  timeSamples.push([performance.now(), t]);
};
// the bar's text four times a second, not per message: each change repaints part of the page
function showTime() {
  const t = state.simTime;
  if (t === null) return;
  $("simtime").textContent = `${t.toFixed(2)} s`;
  if (state.bag && !sliding) {
    $("tl-slider").value = t;
    $("tl-label").textContent = `${t.toFixed(1)} / ${state.bag.end.toFixed(1)} s`;
  }
}
setInterval(() => {
  const now = performance.now();
  while (timeSamples.length > 1 && timeSamples[1][0] < now - 1000) timeSamples.shift();
  if (!timeSamples.length || state.simTime === null) return;
  const [w0, t0] = timeSamples[0];
  const wall = (now - Math.max(w0, now - 1000)) / 1000;
  // the oldest sample may be older than the window: count from where time stood then
  state.rtf = wall > 0.2 ? (state.simTime - t0) / ((now - w0) / 1000) : state.rtf;
  showTime();
  $("rtf").textContent = state.rtf === null ? "–" : `${state.rtf.toFixed(2)}×`;
}, 250);

function onRewind() {
  scene.clearTrails();
  for (const p of Object.values(plots)) p.clear();
  lastSpeedSample = -Infinity;
}

conn.subscribe("/world/description", "scene", (d) => {
  scene.setWorld(d);
  state.world = { name: d.world, objects: (d.objects ?? []).length, ring: !!ringOf(d) };
});

// the cars: every pose of /world/state; without it (a bag that kept only odometry), each
// /<robot>/odom, a car per topic
function showCars(names, poses, twists, t) {
  const vehicles = {};
  const speeds = {};
  names.forEach((name, i) => {
    if (!carIndex.has(name)) {
      carIndex.set(name, carIndex.size);
      addCarOption(name);
    }
    const p = poses[i].position, q = poses[i].orientation, v = twists[i].linear;
    scene.setPose(name, carIndex.get(name), p, q);
    const yaw = Math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
    const speed = Math.hypot(v.x, v.y, v.z);
    vehicles[name] = { x: p.x, y: p.y, z: p.z, yaw, speed };
    speeds[name] = speed;
  });
  state.stateTime = t;
  state.stateFrames += 1;
  const ts = t * 1e-9;
  if (ts < lastSpeedSample) lastSpeedSample = -Infinity;
  if (ts - lastSpeedSample >= 0.1) {
    for (const name of names) plots.speed.series(name, "#" + carColor(carIndex.get(name)).toString(16).padStart(6, "0"));
    plots.speed.add(ts, speeds);
    lastSpeedSample = ts;
  }
  return vehicles;
}

conn.subscribe("/world/state", "scene", (m, t) => {
  state.vehicles = showCars(m.name, m.pose, m.twist, t);
  scene.removeCarsExcept(new Set(m.name));
  if (!framed) framed = scene.frameCars();
});

const odomTopics = new Set();
function followOdometry() {
  if (conn.channels.has("/world/state")) return;
  for (const [topic, c] of conn.channels) {
    const robot = topic.match(/^\/([^/]+)\/odom$/)?.[1];
    if (!robot || c.schemaName !== "nav_msgs/Odometry" || odomTopics.has(topic)) continue;
    odomTopics.add(topic);
    conn.subscribe(topic, "scene", (m, t) => {
      const one = showCars([robot], [m.pose.pose], [m.twist.twist], t);
      state.vehicles = { ...state.vehicles, ...one };
      if (!framed && Object.keys(state.vehicles).length === odomTopics.size) framed = scene.frameCars();
    });
  }
}

function addCarOption(name) {
  const o = document.createElement("option");
  o.value = o.textContent = name;
  $("car").appendChild(o);
  // the first car, or the ego (the car a controller drives) once it appears
  if (!state.selected || (name === "ego" && !userSelected)) select(name);
}

// the selected car: its lead distance, relative speed, laser rays and point clouds
let selectedTopics = [];
function select(name) {
  for (const t of selectedTopics) {
    conn.unsubscribe(t, "selected");
    bulkConn?.unsubscribe(t, "selected");
  }
  selectedTopics = [];
  scene.clearSensors();
  plots.lead.clear();
  plots.rel.clear();
  state.selected = scene.selected = name;
  scene.dirty = true;
  state.laserRays = state.cloudPoints = 0;
  $("car").value = name;
  for (const el of document.querySelectorAll(".selname")) el.textContent = name;
  const sub = (topic, fn) => {
    selectedTopics.push(topic);
    conn.subscribe(topic, "selected", fn);
  };
  sub(`/${name}/lead_dist`, (m, t) => plots.lead.add(t * 1e-9, { lead_dist: m.data }));
  // the estimator's rel_vel is linear.z: d(lead_dist)/dt, > 0 opening
  sub(`/${name}/rel_vel`, (m, t) => plots.rel.add(t * 1e-9, { rel_vel: m.linear.z }));
  subscribeSensors();
}

function subscribeSensors() {
  const name = state.selected;
  if (!name) return;
  for (const [topic, c] of conn.channels) {
    if (!topic.startsWith(`/${name}/`) || selectedTopics.includes(topic)) continue;
    if (c.schemaName === "sensor_msgs/LaserScan") {
      selectedTopics.push(topic);
      conn.subscribe(topic, "selected", (m) => (state.laserRays = scene.setLaser(name, m)));
    } else if (c.schemaName === "sensor_msgs/PointCloud2") {
      selectedTopics.push(topic);
      bulk().subscribe(topic, "selected", (m) => (state.cloudPoints = scene.setCloud(name, m)));
    }
  }
}

// any topic's numeric field
let fieldTopic = null;
function fieldValue(m, path) {
  let v = m;
  for (const k of path.split(".").filter(Boolean)) v = v?.[k];
  return typeof v === "number" ? v : typeof v === "bigint" ? Number(v) : typeof v === "boolean" ? Number(v) : null;
}
function pickField() {
  if (fieldTopic) conn.unsubscribe(fieldTopic, "field");
  plots.field.reset();
  fieldTopic = $("field-topic").value || null;
  const path = $("field-path").value.trim();
  if (!fieldTopic || !path) return;
  plots.field.series(path, "#2ca02c");
  conn.subscribe(fieldTopic, "field", (m, t) => {
    const v = fieldValue(m, path);
    if (v !== null) plots.field.add(t * 1e-9, { [path]: v });
  });
}
conn.onChannels = () => {
  const sel = $("field-topic"), keep = sel.value;
  sel.replaceChildren(new Option("topic…", ""));
  for (const topic of [...conn.channels.keys()].sort()) sel.appendChild(new Option(topic, topic));
  sel.value = keep;
  subscribeSensors();
  followOdometry();
};
$("field-topic").onchange = pickField;
$("field-path").onchange = pickField;
let userSelected = false;
$("car").onchange = () => {
  userSelected = true;
  select($("car").value);
};
$("camera").onchange = () => {
  scene.follow = $("camera").value === "follow";
  scene.dirty = true;
};

// pause / resume / step / speed: /catsim/control (the host, or the bag's player)
let controlPending = null; // a control just sent: the player's answer may predate it
function control(command, extra = {}) {
  conn.publish(CONTROL.topic, CONTROL.type, { command, steps: 0, rtf: 0, ...extra }, CONTROL_DEF);
  clearTimeout(controlPending);
  controlPending = setTimeout(() => (controlPending = null), 1500);
  if (command === 1 || command === 3) state.paused = true;
  if (command === 2) state.paused = false;
  $("tl-play").textContent = state.paused ? "Play" : "Pause";
}
$("pause").onclick = () => control(1);
$("resume").onclick = () => control(2);
$("step").onclick = () => control(3, { steps: 1 });
$("speed").onchange = () => control(4, { rtf: Number($("speed").value) });
$("tl-play").onclick = () => control(state.paused ? 2 : 1);
let sliding = false;
$("tl-slider").oninput = () => {
  sliding = true;
  seek(Number($("tl-slider").value));
};
$("tl-slider").onchange = () => (sliding = false);
function seek(t) {
  conn.setParameters([{ name: "catsim.playback.time", value: t, type: "float64" }]);
}
document.addEventListener("keydown", (e) => {
  if (e.target.tagName === "INPUT" || e.target.tagName === "SELECT") return;
  if (e.key === " ") control(state.paused ? 2 : 1), e.preventDefault();
  if (e.key === ".") control(3, { steps: 1 });
});

// software GL (a machine without a GPU) is bound by pixels: below 30 fps the scene is drawn
// at fewer pixels (down to 60 %), and back up when there is room; ?scale=1 pins it
const pinned = new URLSearchParams(location.search).get("scale");
if (pinned) state.renderScale = Math.min(1, Math.max(0.25, Number(pinned) || 1));
scene.setScale(state.renderScale);
let slowSeconds = 0, fastSeconds = 0;
function adaptResolution() {
  if (pinned || document.hidden) return;
  slowSeconds = state.fps < 30 ? slowSeconds + 1 : 0;
  fastSeconds = state.fps > 50 ? fastSeconds + 1 : 0;
  let s = state.renderScale;
  if (slowSeconds >= 2 && s > 0.6) (s = Math.max(0.6, s - 0.1)), (slowSeconds = 0);
  if (fastSeconds >= 3 && s < 1) (s = Math.min(1, s + 0.1)), (fastSeconds = 0);
  if (s !== state.renderScale) scene.setScale((state.renderScale = Math.round(s * 10) / 10));
}

// drawing: every animation frame; plots four times a second
let fpsFrames = 0, fpsSince = performance.now();
function frame() {
  if (scene.render()) {
    state.frames += 1;
    fpsFrames += 1;
  }
  const now = performance.now();
  if (now - fpsSince >= 1000) {
    state.fps = (fpsFrames * 1000) / (now - fpsSince);
    fpsFrames = 0;
    fpsSince = now;
    adaptResolution();
    $("fps").textContent = `${state.fps.toFixed(0)} fps` + (state.renderScale < 1 ? ` at ${Math.round(state.renderScale * 100)} %` : "");
  }
  requestAnimationFrame(frame);
}
requestAnimationFrame(frame);
setInterval(() => Object.values(plots).forEach((p) => p.draw()), 250);

window.catsimView = { state, select, control, seek, screenPositions: () => scene.screenPositions(), scene, conn, bulk: () => bulkConn };
