// The 3-D view: map boxes (one instanced mesh), scene bounds, start/goal, each plan's
// trajectory tube (coloured by radius or by plan), front-end path and the ring robot.
import {
  AmbientLight,
  BoxGeometry,
  BufferGeometry,
  Color,
  CylinderGeometry,
  DirectionalLight,
  DoubleSide,
  EdgesGeometry,
  Group,
  HemisphereLight,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  LineDashedMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshBasicMaterial,
  MeshLambertMaterial,
  MeshPhongMaterial,
  PerspectiveCamera,
  Plane,
  Quaternion,
  Scene,
  SphereGeometry,
  TorusGeometry,
  Vector3,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

import { logColour, planColour } from './colors.js';
import { planStateAt } from './samples.js';
import { radiusTube } from './tube.js';

function v3(a) {
  return new Vector3(a[0], a[1], a[2]);
}

/** Rotor positions at radius r, interpolated from the robot model's table (body frame). */
export function rotorPositions(robot, r) {
  const table = robot.rotors;
  if (!table || !table.length) {
    // Schematic: on the ring's diagonals (warned about when the page was made).
    return [0, 1, 2, 3].map((k) => {
      const a = Math.PI / 4 + (k * Math.PI) / 2;
      return [r * Math.cos(a), r * Math.sin(a), 0];
    });
  }
  let i = 0;
  while (i + 2 < table.length && table[i + 1].r < r) ++i;
  const a = table[i];
  const b = table[Math.min(i + 1, table.length - 1)];
  const w = b.r > a.r ? Math.min(1, Math.max(0, (r - a.r) / (b.r - a.r))) : 0;
  return a.positions.map((pa, k) => pa.map((v, d) => v + w * (b.positions[k][d] - v)));
}

export class View3D {
  /**
   * @param container element the canvas fills
   * @param data the page data (scene, robot, plans, logs)
   * @param onRender called after each frame is drawn (for tests)
   */
  constructor(container, data, onRender) {
    this.container = container;
    this.data = data;
    this.onRender = onRender || (() => {});
    this.dirty = true;
    this.renderer = new WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.localClippingEnabled = true;
    container.appendChild(this.renderer.domElement);

    this.scene = new Scene();
    this.scene.background = new Color('#f3f4f6');
    this.camera = new PerspectiveCamera(45, 1, 0.02, 1000);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new HemisphereLight(0xffffff, 0x8090a0, 1.6));
    this.scene.add(new AmbientLight(0xffffff, 0.4));
    const sun = new DirectionalLight(0xffffff, 1.4);
    sun.position.set(-0.5, -0.8, 1.5);
    this.scene.add(sun);

    const bmin = v3(data.scene.bounds.min);
    const bmax = v3(data.scene.bounds.max);
    this.boundsMin = bmin;
    this.boundsMax = bmax;
    this.diag = bmax.clone().sub(bmin).length() || 1;
    this.clipPlane = new Plane(new Vector3(0, 0, -1), 1e6);

    this.addMap();
    this.addBounds();
    this.addEndpoints();
    this.plans = data.plans.map((plan, i) => this.addPlan(plan, i));
    this.logs = [];
    // A flight's own log is drawn by the fly layer (the path up to the timeline's time).
    data.logs.filter((log) => !log.fly).forEach((log) => log.controllers.forEach((c) => this.addLogPath(c, this.logs.length)));
    /** Things that follow the timeline besides the plans (flight, moving obstacles): setTime(t). */
    this.layers = [];

    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enableDamping = false;
    this.controls.screenSpacePanning = true;
    this.controls.addEventListener('change', () => this.requestRender());
    this.setView('fit');

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    const loop = () => {
      if (this.dirty) {
        this.dirty = false;
        this.renderer.render(this.scene, this.camera);
        this.onRender();
      }
      requestAnimationFrame(loop);
    };
    requestAnimationFrame(loop);
  }

  requestRender() {
    this.dirty = true;
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = `${w}px`;
    this.renderer.domElement.style.height = `${h}px`;
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.requestRender();
  }

  addMap() {
    const map = this.data.scene.map;
    const n = map.boxes.length / 6;
    this.mapMaterial = new MeshLambertMaterial({ clippingPlanes: [this.clipPlane] });
    this.mapMesh = null;
    if (!n) return;
    const mesh = new InstancedMesh(new BoxGeometry(1, 1, 1), this.mapMaterial, n);
    const m = new Matrix4();
    const c = map.cell;
    const zMin = this.boundsMin.z;
    const zSpan = Math.max(1e-6, this.boundsMax.z - zMin);
    const low = new Color('#c9ced3');
    const high = new Color('#5f7186');
    const colour = new Color();
    const pos = new Vector3();
    const scale = new Vector3();
    const rot = new Quaternion();
    for (let i = 0; i < n; ++i) {
      const b = map.boxes.slice(6 * i, 6 * i + 6);
      scale.set(b[3] * c, b[4] * c, b[5] * c);
      pos.set(b[0] * c + scale.x / 2, b[1] * c + scale.y / 2, b[2] * c + scale.z / 2);
      m.compose(pos, rot, scale);
      mesh.setMatrixAt(i, m);
      colour.copy(low).lerp(high, Math.min(1, Math.max(0, (pos.z - zMin) / zSpan)));
      mesh.setColorAt(i, colour);
    }
    mesh.instanceMatrix.needsUpdate = true;
    mesh.computeBoundingSphere();
    this.mapMesh = mesh;
    this.scene.add(mesh);
  }

  addBounds() {
    const size = this.boundsMax.clone().sub(this.boundsMin);
    const centre = this.boundsMin.clone().add(this.boundsMax).multiplyScalar(0.5);
    const box = new LineSegments(
      new EdgesGeometry(new BoxGeometry(size.x, size.y, size.z)),
      new LineBasicMaterial({ color: '#8a94a0' }),
    );
    box.position.copy(centre);
    this.scene.add(box);
    // A 1 m floor grid over the bounds (0.5 m for small scenes).
    const step = Math.max(size.x, size.y) > 12 ? 1 : 0.5;
    const z = this.boundsMin.z - 0.001;
    const pts = [];
    const x0 = Math.ceil(this.boundsMin.x / step) * step;
    const y0 = Math.ceil(this.boundsMin.y / step) * step;
    for (let x = x0; x <= this.boundsMax.x + 1e-9; x += step)
      pts.push(new Vector3(x, this.boundsMin.y, z), new Vector3(x, this.boundsMax.y, z));
    for (let y = y0; y <= this.boundsMax.y + 1e-9; y += step)
      pts.push(new Vector3(this.boundsMin.x, y, z), new Vector3(this.boundsMax.x, y, z));
    if (pts.length < 20000)
      this.scene.add(new LineSegments(new BufferGeometry().setFromPoints(pts), new LineBasicMaterial({ color: '#d3d8de' })));
  }

  addEndpoints() {
    const s = this.data.scene;
    const first = this.data.plans.find((p) => p.samples);
    const start = s.start || (first && first.samples.p.slice(0, 3));
    const goal = s.goal || (first && first.samples.p.slice(-3));
    const radius = Math.min(0.12, Math.max(0.05, this.diag * 0.003));
    const add = (p, colour) => {
      if (!p) return;
      const m = new Mesh(new SphereGeometry(radius, 20, 14), new MeshPhongMaterial({ color: colour }));
      m.position.copy(v3(p));
      this.scene.add(m);
    };
    add(start, '#2ca02c');
    add(goal, '#d62728');
  }

  addPlan(plan, index) {
    const colour = new Color(planColour(index));
    const group = new Group();
    const entry = { plan, group, robot: null, tube: null, colour };
    this.scene.add(group);
    const { r_min: rMin, r_max: rMax } = this.data.robot;

    // Front-end path: a dashed line in the plan's colour.
    const wp = plan.frontend.waypoints;
    if (wp.length >= 2) {
      const g = new BufferGeometry().setFromPoints(wp.map((w) => new Vector3(w[1], w[2], w[3])));
      const line = new Line(g, new LineDashedMaterial({ color: colour, dashSize: 0.15, gapSize: 0.08 }));
      line.computeLineDistances();
      group.add(line);
    }

    const s = plan.samples;
    if (s && s.t.length >= 2) {
      // Tube along the samples; one colour per ring of vertices, from the radius at that point.
      // Every few samples, skipping points closer than 1 mm to the last one (a hover start or
      // end repeats the same position; coincident points give the tube NaN frames).
      const stride = Math.max(1, Math.floor(s.t.length / 600));
      const pts = [];
      const radii = [];
      const take = (i) => {
        const v = new Vector3(s.p[3 * i], s.p[3 * i + 1], s.p[3 * i + 2]);
        if (pts.length && v.distanceTo(pts[pts.length - 1]) < 1e-3) return;
        pts.push(v);
        radii.push(s.r[i]);
      };
      for (let i = 0; i < s.t.length; i += stride) take(i);
      take(s.t.length - 1);
      if (pts.length >= 2) {
        const tubeRadius = Math.min(0.06, Math.max(0.018, this.diag * 0.0016));
        const tube = radiusTube(pts, radii, tubeRadius, rMin, rMax, colour);
        const geometry = tube.geometry;
        entry.radiusColours = tube.radiusColours;
        entry.planColours = tube.planColours;
        geometry.setAttribute('color', entry.radiusColours);
        entry.tube = new Mesh(geometry, new MeshPhongMaterial({ vertexColors: true, shininess: 30 }));
        group.add(entry.tube);
      }
      entry.robot = this.makeRobot(plan, colour);
      group.add(entry.robot.group);
    }
    return entry;
  }

  makeRobot(plan, colour) {
    const robotData = this.data.robot;
    const group = new Group();
    const ringMat = new MeshPhongMaterial({ color: colour, shininess: 60 });
    // Unit ring (major radius 1), scaled by r each frame; the tube scales too but stays thin.
    const ring = new Mesh(new TorusGeometry(1, 0.07, 10, 48), ringMat);
    group.add(ring);
    // The collision cylinder (radius r, height h), translucent.
    const cylGeom = new CylinderGeometry(1, 1, robotData.height, 40, 1, true);
    cylGeom.rotateX(Math.PI / 2);
    const cylinder = new Mesh(
      cylGeom,
      new MeshBasicMaterial({ color: colour, transparent: true, opacity: 0.18, side: DoubleSide, depthWrite: false }),
    );
    group.add(cylinder);
    const rotorGeom = new CylinderGeometry(0.045, 0.045, 0.006, 24);
    rotorGeom.rotateX(Math.PI / 2);
    const rotorMat = new MeshPhongMaterial({ color: '#333a44', transparent: true, opacity: 0.85 });
    const hubGeom = new CylinderGeometry(0.012, 0.012, 0.03, 10);
    hubGeom.rotateX(Math.PI / 2);
    const rotors = [0, 1, 2, 3].map(() => {
      const g = new Group();
      g.add(new Mesh(rotorGeom, rotorMat));
      g.add(new Mesh(hubGeom, ringMat));
      group.add(g);
      return g;
    });
    let payload = null;
    if (plan.payload) {
      const size = plan.payload.size;
      const geom =
        plan.payload.shape === 'cylinder'
          ? new CylinderGeometry(size[0] / 2, size[0] / 2, size[2], 24).rotateX(Math.PI / 2)
          : new BoxGeometry(size[0], size[1], size[2]);
      const box = new Mesh(geom, new MeshPhongMaterial({ color: '#b07d48', transparent: true, opacity: 0.9 }));
      box.position.copy(v3(plan.payload.offset));
      group.add(box);
      payload = box;
    }
    return { group, ring, cylinder, rotors, payload };
  }

  addLogPath(controller, index) {
    const pts = [];
    for (let i = 0; i < controller.t.length; ++i)
      pts.push(new Vector3(controller.act[3 * i], controller.act[3 * i + 1], controller.act[3 * i + 2]));
    if (pts.length < 2) return;
    const line = new Line(new BufferGeometry().setFromPoints(pts), new LineBasicMaterial({ color: logColour(index) }));
    this.scene.add(line);
    this.logs.push(line);
  }

  /** Places every robot at its plan's state at time t. */
  setTime(time) {
    const followed = this.followed();
    const before = followed ? followed.group.position.clone() : null;
    for (const entry of this.plans) {
      if (!entry.robot) continue;
      const st = planStateAt(entry.plan.samples, time);
      this.poseRobot(entry.robot, st.p, st.q, st.r);
    }
    for (const layer of this.layers) layer.setTime(time);
    if (followed) {
      const delta = followed.group.position.clone().sub(before);
      this.camera.position.add(delta);
      this.controls.target.add(delta);
      this.controls.update();
    }
    this.requestRender();
  }

  /** Poses a robot of makeRobot: position p, attitude q (w, x, y, z), ring radius r. */
  poseRobot(robot, p, q, r) {
    robot.group.position.set(p[0], p[1], p[2]);
    robot.group.quaternion.set(q[1], q[2], q[3], q[0]);
    robot.ring.scale.set(r, r, r);
    robot.cylinder.scale.set(r, r, 1);
    rotorPositions(this.data.robot, r).forEach((l, k) => robot.rotors[k].position.set(l[0], l[1], l[2]));
  }

  /** Adds something that follows the timeline (an object with setTime(t)). */
  addLayer(layer) {
    this.layers.push(layer);
  }

  /** The robot the camera follows: the first shown plan's (else the flight's), in 'follow' mode. */
  followed() {
    if (!this.following) return null;
    const entry = this.plans.find((e) => e.robot && e.group.visible);
    if (entry) return entry.robot;
    const layer = this.layers.find((l) => l.robot);
    return layer ? layer.robot : null;
  }

  setPlanVisible(index, visible) {
    this.plans[index].group.visible = visible;
    this.requestRender();
  }

  /** 'radius' or 'plan'. */
  setColourMode(mode) {
    for (const entry of this.plans) {
      if (!entry.tube) continue;
      entry.tube.geometry.setAttribute('color', mode === 'plan' ? entry.planColours : entry.radiusColours);
    }
    this.requestRender();
  }

  /** 'solid', 'translucent', 'ghost' (faint: the true map behind a flight's revealed one) or
   *  'hidden'. */
  setMapMode(mode) {
    if (!this.mapMesh) return;
    const see = mode === 'translucent' || mode === 'ghost';
    this.mapMesh.visible = mode !== 'hidden';
    this.mapMaterial.transparent = see;
    this.mapMaterial.opacity = mode === 'ghost' ? 0.1 : see ? 0.3 : 1;
    this.mapMaterial.depthWrite = !see;
    this.mapMaterial.needsUpdate = true;
    this.requestRender();
  }

  /** Hides map boxes above height z (null or Infinity: show all). */
  setClipHeight(z) {
    this.clipPlane.constant = z == null || !Number.isFinite(z) ? 1e6 : z;
    this.requestRender();
  }

  /** Camera presets: 'fit' (oblique), 'top', 'side', 'follow' (close behind the robot). */
  setView(name) {
    this.following = name === 'follow';
    const robot = this.followed();
    if (robot) {
      const p = robot.group.position;
      this.lookAt([p.x, p.y, p.z], [-1.2, -1.6, 0.9], 2.2);
      return;
    }
    const centre = this.boundsMin.clone().add(this.boundsMax).multiplyScalar(0.5);
    const size = this.boundsMax.clone().sub(this.boundsMin);
    const fov = (this.camera.fov * Math.PI) / 180;
    let dir;
    let dist;
    if (name === 'top') {
      dir = new Vector3(0, -0.001, 1);
      dist = (0.55 * Math.max(size.y, size.x / Math.max(this.camera.aspect, 0.1))) / Math.tan(fov / 2);
    } else if (name === 'side') {
      dir = new Vector3(0, -1, 0.05);
      dist = (0.55 * Math.max(size.z, size.x / Math.max(this.camera.aspect, 0.1))) / Math.tan(fov / 2);
    } else {
      dir = new Vector3(-0.45, -1, 1.25);
      dist = (0.38 * Math.max(size.x, size.y / Math.max(this.camera.aspect, 0.1))) / Math.tan(fov / 2);
    }
    this.camera.position.copy(centre).add(dir.normalize().multiplyScalar(dist));
    this.camera.near = Math.max(0.01, dist / 1000);
    this.camera.far = dist * 20;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(centre);
    this.controls.update();
    this.requestRender();
  }

  /** Mean wall time of `n` full renders, ms (measurement hook for docs/benchmarks). */
  benchRender(n) {
    // Reading one pixel back after each frame waits for the GPU (or SwiftShader) to finish it.
    const gl = this.renderer.getContext();
    const pixel = new Uint8Array(4);
    const t0 = performance.now();
    for (let i = 0; i < n; ++i) {
      this.renderer.render(this.scene, this.camera);
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    }
    return (performance.now() - t0) / n;
  }

  /** Points the camera at a world point from a direction and distance (screenshot tooling). */
  lookAt(target, direction, distance) {
    const t = v3(target);
    this.camera.near = Math.max(0.01, distance / 500);
    this.camera.updateProjectionMatrix();
    this.camera.position.copy(t).add(v3(direction).normalize().multiplyScalar(distance));
    this.controls.target.copy(t);
    this.controls.update();
    this.requestRender();
  }
}
