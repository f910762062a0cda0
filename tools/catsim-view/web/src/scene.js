// The 3-D view (three.js, z up as in ROS): the world of /world/description, every
// car of /world/state with its trail, the selected car's laser rays and point
// clouds; an orbit camera and a top-down camera that follows the selected car.
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { mergeGeometries } from "three/addons/utils/BufferGeometryUtils.js";

const CAR_COLORS = [0xd62728, 0x1f77b4, 0x2ca02c, 0xff7f0e, 0x9467bd, 0x8c564b, 0xe377c2, 0x17becf, 0xbcbd22];
const TRAIL_POINTS = 4000;
const RING = 1; // catsim_msgs/Road's kind of a ring
// a car the world does not describe (a bag of odometry alone): a plain box of a car's size
const UNDESCRIBED = {
  body_min: { x: -2, y: -0.9, z: 0.4 },
  body_max: { x: 2, y: 0.9, z: 1.5 },
  wheel_radius: 0.35,
  wheelbase: 2.5,
  mounts: [],
};

export function carColor(i) {
  return CAR_COLORS[i % CAR_COLORS.length];
}

export class Scene {
  constructor(el) {
    this.el = el;
    // an opaque context without MSAA or stencil: cheaper for the compositor and software GL
    const canvas = document.createElement("canvas");
    const attrs = { alpha: false, antialias: false, stencil: false, depth: true, powerPreference: "high-performance" };
    const context = canvas.getContext("webgl2", attrs);
    this.renderer = new THREE.WebGLRenderer({ canvas, context, antialias: false });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    el.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xbfd8ee);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667755, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(-40, -60, 100);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(50, 1, 0.5, 5000);
    this.camera.up.set(0, 0, 1);
    this.camera.position.set(-25, -35, 28);
    this.top = new THREE.PerspectiveCamera(50, 1, 1, 5000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(10, 0, 0);
    this.controls.enableDamping = true;
    this.world = new THREE.Group();
    this.scene.add(this.world);
    this.cars = new Map(); // name -> {group, trail, trailPos, n, last}
    this.models = new Map(); // robot -> its catsim_msgs/VehicleModel
    this.follow = false;
    this.dirty = true;
    this.chase = true;
    this.selected = null;
    this.laser = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: 0xff2020 }));
    this.laser.frustumCulled = false;
    this.cloud = new THREE.Points(new THREE.BufferGeometry(), new THREE.PointsMaterial({ color: 0x202080, size: 0.08 }));
    this.cloud.frustumCulled = false;
    this.scene.add(this.laser, this.cloud);
    this.ground(400);
    new ResizeObserver(() => this.resize()).observe(el);
    this.resize();
  }

  /// draws at `s` times the device's pixels (the canvas keeps its size)
  setScale(s) {
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2) * s);
    this.resize();
  }

  resize() {
    this.dirty = true;
    const w = this.el.clientWidth || 1, h = this.el.clientHeight || 1;
    this.renderer.setSize(w, h);
    for (const c of [this.camera, this.top]) {
      c.aspect = w / h;
      c.updateProjectionMatrix();
    }
  }

  ground(size) {
    this.world.clear();
    // flat and evenly lit: unlit materials for what covers most pixels (software GL is fill-bound)
    const g = new THREE.Mesh(new THREE.PlaneGeometry(size, size), new THREE.MeshBasicMaterial({ color: 0x86a872 }));
    this.world.add(g);
    const grid = new THREE.GridHelper(size, Math.min(200, Math.round(size / 10)), 0x6d8a5c, 0x7e9c6b);
    grid.rotation.x = Math.PI / 2;
    grid.position.z = 0.005;
    this.world.add(grid);
  }

  /// a catsim_msgs/WorldDescription (/world/description, decoded by its ROS 1 definition)
  setWorld(d) {
    this.dirty = true;
    const ring = ringOf(d);
    this.chase = !ring; // a ring is watched whole
    this.ground(Math.min(d.ground_size || 400, 4000));
    for (const o of d.objects ?? []) this.world.add(objectMesh(o));
    if (ring) {
      const m = new THREE.Mesh(new THREE.RingGeometry(ring.radius - ring.width / 2, ring.radius + ring.width / 2, 256),
        asphalt());
      m.position.z = 0.02;
      this.world.add(m);
    }
    for (const v of d.vehicles ?? []) {
      const model = d.models?.[v.model];
      if (!model) continue;
      this.models.set(v.robot, model);
      const c = this.cars.get(v.robot);
      if (c) c.group.remove(...c.group.children), carBody(c.group, model, c.color);
    }
  }

  car(name, index) {
    let c = this.cars.get(name);
    if (c) return c;
    const color = carColor(index);
    const group = new THREE.Group();
    carBody(group, this.models.get(name) ?? UNDESCRIBED, color);
    const trailPos = new Float32Array(TRAIL_POINTS * 3);
    const geo = new THREE.BufferGeometry();
    geo.setAttribute("position", new THREE.BufferAttribute(trailPos, 3));
    geo.setDrawRange(0, 0);
    const trail = new THREE.Line(geo, new THREE.LineBasicMaterial({ color }));
    trail.frustumCulled = false;
    this.scene.add(group, trail);
    c = { group, trail, trailPos, n: 0, last: null, color };
    this.cars.set(name, c);
    return c;
  }

  /// one car's pose (ROS position and quaternion)
  setPose(name, index, p, q) {
    this.dirty = true;
    const c = this.car(name, index);
    c.group.position.set(p.x, p.y, p.z);
    c.group.quaternion.set(q.x, q.y, q.z, q.w);
    if (!c.last || Math.hypot(p.x - c.last.x, p.y - c.last.y) > 0.25) {
      if (c.n === TRAIL_POINTS) {
        c.trailPos.copyWithin(0, 3 * (TRAIL_POINTS / 2));
        c.n = TRAIL_POINTS / 2;
      }
      c.trailPos.set([p.x, p.y, 0.05], 3 * c.n);
      c.n += 1;
      c.trail.geometry.setDrawRange(0, c.n);
      c.trail.geometry.attributes.position.needsUpdate = true;
      c.last = { x: p.x, y: p.y };
    }
  }

  clearTrails() {
    this.dirty = true;
    for (const c of this.cars.values()) {
      c.n = 0;
      c.last = null;
      c.trail.geometry.setDrawRange(0, 0);
    }
  }

  removeCarsExcept(names) {
    this.dirty = true;
    for (const [name, c] of this.cars)
      if (!names.has(name)) {
        this.scene.remove(c.group, c.trail);
        this.cars.delete(name);
      }
  }

  sensorPose(name, frameId) {
    const c = this.cars.get(name);
    if (!c) return null;
    // the frame's mount on the car's model (as /world/description states it), else 1 m above base_link
    const frame = frameId.split("/").pop();
    const m = (this.models.get(name) ?? UNDESCRIBED).mounts.find((x) => x.name === frame);
    const o = new THREE.Object3D();
    if (m) {
      o.position.set(m.pose.position.x, m.pose.position.y, m.pose.position.z);
      const q = m.pose.orientation;
      o.quaternion.set(q.x, q.y, q.z, q.w);
    } else {
      o.position.set(0, 0, 1);
    }
    c.group.add(o);
    c.group.updateMatrixWorld(true);
    const mat = o.matrixWorld.clone();
    c.group.remove(o);
    return mat;
  }

  /// the selected car's LaserScan: a ray from the sensor to each return
  setLaser(name, scan) {
    this.dirty = true;
    const mat = this.sensorPose(name, scan.header.frame_id);
    if (!mat) return 0;
    const pts = [];
    const o = new THREE.Vector3().applyMatrix4(mat);
    for (let i = 0; i < scan.ranges.length; i++) {
      const r = scan.ranges[i];
      if (!Number.isFinite(r) || r < scan.range_min || r > scan.range_max) continue;
      const a = scan.angle_min + i * scan.angle_increment;
      const v = new THREE.Vector3(r * Math.cos(a), r * Math.sin(a), 0).applyMatrix4(mat);
      pts.push(o.x, o.y, o.z, v.x, v.y, v.z);
    }
    replacePositions(this.laser, new THREE.Float32BufferAttribute(pts, 3));
    return pts.length / 6;
  }

  /// the selected car's PointCloud2 (x, y, z float32 fields): the points in the sensor's
  /// frame, the sensor's pose on the object (the GPU transforms them)
  setCloud(name, cloud) {
    this.dirty = true;
    const mat = this.sensorPose(name, cloud.header.frame_id);
    if (!mat) return 0;
    const f = Object.fromEntries(cloud.fields.map((x) => [x.name, x.offset]));
    if (f.x === undefined || f.y === undefined || f.z === undefined) return 0;
    const dv = new DataView(cloud.data.buffer, cloud.data.byteOffset, cloud.data.byteLength);
    const n = Math.min(cloud.width * cloud.height, Math.floor(dv.byteLength / cloud.point_step));
    const le = !cloud.is_bigendian, step = cloud.point_step;
    const out = new Float32Array(n * 3);
    let k = 0;
    for (let b = 0, i = 0; i < n; i++, b += step) {
      const x = dv.getFloat32(b + f.x, le);
      if (x !== x) continue; // NaN: no return
      out[k++] = x;
      out[k++] = dv.getFloat32(b + f.y, le);
      out[k++] = dv.getFloat32(b + f.z, le);
    }
    replacePositions(this.cloud, new THREE.BufferAttribute(out.subarray(0, k), 3));
    this.cloud.matrixAutoUpdate = false;
    this.cloud.matrix.copy(mat);
    this.cloud.matrixWorldNeedsUpdate = true;
    return k / 3;
  }

  clearSensors() {
    this.dirty = true;
    replacePositions(this.laser, new THREE.Float32BufferAttribute([], 3));
    replacePositions(this.cloud, new THREE.Float32BufferAttribute([], 3));
  }

  activeCamera() {
    const c = this.selected && this.cars.get(this.selected);
    if (!this.follow || !c) return this.camera;
    const p = c.group.position;
    const fwd = new THREE.Vector3(1, 0, 0).applyQuaternion(c.group.quaternion);
    this.top.position.set(p.x, p.y, p.z + 60);
    this.top.up.set(fwd.x, fwd.y, 0).normalize();
    this.top.lookAt(p.x, p.y, p.z);
    return this.top;
  }

  /// points the orbit camera at every car (true once there are cars)
  frameCars() {
    this.dirty = true;
    if (!this.cars.size) return false;
    const box = new THREE.Box3();
    for (const c of this.cars.values()) box.expandByPoint(c.group.position);
    const centre = box.getCenter(new THREE.Vector3()), size = box.getSize(new THREE.Vector3());
    const d = Math.max(25, Math.max(size.x, size.y) * 0.9);
    this.controls.target.copy(centre);
    this.camera.position.set(centre.x - 0.55 * d, centre.y - 0.75 * d, centre.z + 0.6 * d);
    return true;
  }

  /// draws when something changed (a message, the camera, the size); true when it drew
  render() {
    this.controls.enabled = !this.follow;
    const moved = this.controls.update();
    if (!this.dirty && !moved) return false;
    this.dirty = false;
    // the orbit camera travels with the selected car (the user still orbits around it)
    const c = this.selected && this.cars.get(this.selected);
    if (c && this.chase) {
      const p = c.group.position;
      if (this.chased) {
        const dx = p.x - this.chased.x, dy = p.y - this.chased.y;
        if (Math.hypot(dx, dy) < 50) {
          this.camera.position.x += dx;
          this.camera.position.y += dy;
          this.controls.target.x += dx;
          this.controls.target.y += dy;
        }
      }
      this.chased = { x: p.x, y: p.y };
    }
    this.renderer.render(this.scene, this.activeCamera());
    return true;
  }

  /// where each car's centre is drawn, in CSS pixels of the canvas
  screenPositions() {
    const cam = this.activeCamera();
    const rect = this.renderer.domElement.getBoundingClientRect();
    const out = {};
    for (const [name, c] of this.cars) {
      const v = c.group.position.clone();
      v.z += 0.9;
      v.project(cam);
      out[name] = [rect.left + ((v.x + 1) / 2) * rect.width, rect.top + ((1 - v.y) / 2) * rect.height];
    }
    return out;
  }
}

/// new points for a scan or a cloud; the old geometry's GPU buffer is freed (a new attribute
/// on the same geometry would leave one buffer behind per message)
function replacePositions(obj, attr) {
  const old = obj.geometry;
  obj.geometry = new THREE.BufferGeometry();
  obj.geometry.setAttribute("position", attr);
  old.dispose();
}

function asphalt() {
  // drawn on the ground: pulled towards the camera in depth so the ground never shows through
  return new THREE.MeshBasicMaterial({
    color: 0x55555a,
    side: THREE.DoubleSide,
    polygonOffset: true,
    polygonOffsetFactor: -4,
    polygonOffsetUnits: -4,
  });
}

/// the world's ring road (catsim_msgs/Road of kind RING), or null
export function ringOf(d) {
  return (d.roads ?? []).find((r) => r.kind === RING && r.radius > 0) ?? null;
}

/// at its pose in the world (catsim_msgs/WorldObject's geometry_msgs/Pose)
function place(mesh, o) {
  const p = o.pose.position, q = o.pose.orientation;
  mesh.position.set(p.x, p.y, p.z);
  mesh.quaternion.set(q.x, q.y, q.z, q.w);
  return mesh;
}

function objectMesh(o) {
  const own = o.color && o.color[0] >= 0 ? new THREE.Color(o.color[0], o.color[1], o.color[2]) : null;
  const solid = new THREE.MeshLambertMaterial({ color: own ?? (o.name?.startsWith("barrier") ? 0xcfcfc6 : 0xd8c8a8) });
  const s = o.size;
  if (o.shape === "box") return place(new THREE.Mesh(new THREE.BoxGeometry(s.x, s.y, s.z), solid), o);
  if (o.shape === "cylinder") {
    const m = new THREE.Mesh(new THREE.CylinderGeometry(s.x, s.x, s.z, 32), solid);
    m.geometry.rotateX(Math.PI / 2);
    return place(m, o);
  }
  if (o.shape === "patch") {
    const m = new THREE.Mesh(new THREE.PlaneGeometry(s.x, s.y), asphalt());
    place(m, o);
    m.position.z += 0.01;
    return m;
  }
  if (o.shape === "mesh") {
    const g = new THREE.BufferGeometry();
    g.setAttribute("position", new THREE.Float32BufferAttribute(o.vertices.flatMap((v) => [v.x, v.y, v.z]), 3));
    g.setIndex(Array.from(o.triangles));
    g.computeVertexNormals();
    const color = own ?? 0xcfcfc6;
    return place(new THREE.Mesh(g, new THREE.MeshLambertMaterial({ color, side: THREE.DoubleSide })), o);
  }
  return new THREE.Group();
}

// one car: body, cabin and wheels merged into one mesh (one draw call), the car's colour
// on the body and dark glass and tyres (vertex colours times the material's colour)
const carGeometries = new Map();
function carGeometry(model) {
  const min = [model.body_min.x, model.body_min.y, model.body_min.z];
  const max = [model.body_max.x, model.body_max.y, model.body_max.z];
  const r = model.wheel_radius, wb = model.wheelbase, w = (max[1] - min[1]) / 2;
  const key = [...min, ...max, r, wb].join(",");
  if (carGeometries.has(key)) return carGeometries.get(key);
  const part = (g, x, y, z, shade) => {
    g.translate(x, y, z);
    const c = new Float32Array(g.attributes.position.count * 3).fill(shade);
    g.setAttribute("color", new THREE.BufferAttribute(c, 3));
    return g.index ? g.toNonIndexed() : g;
  };
  const parts = [
    part(new THREE.BoxGeometry(max[0] - min[0], max[1] - min[1], max[2] - min[2]),
      (max[0] + min[0]) / 2, (max[1] + min[1]) / 2, (max[2] + min[2]) / 2, 1),
    part(new THREE.BoxGeometry((max[0] - min[0]) * 0.5, (max[1] - min[1]) * 0.85, 0.45),
      (max[0] + min[0]) / 2 - 0.2, (max[1] + min[1]) / 2, max[2] + 0.2, 0.12),
  ];
  for (const [x, y] of [[wb / 2, w], [wb / 2, -w], [-wb / 2, w], [-wb / 2, -w]])
    parts.push(part(new THREE.CylinderGeometry(r, r, 0.25, 12), x, y, r, 0.05));
  const g = mergeGeometries(parts);
  carGeometries.set(key, g);
  return g;
}

function carBody(group, model, color) {
  group.add(new THREE.Mesh(carGeometry(model), new THREE.MeshLambertMaterial({ color, vertexColors: true })));
}
