// The 3-D side of a `morphplan fly` log (page data `fly`): the obstacle voxels as the sensor
// revealed them up to the timeline's time, every committed trajectory committed so far (the
// active one as a tube coloured by radius, the earlier ones faded), and the robot along the
// flown path with the path flown so far.
import {
  BoxGeometry,
  BufferGeometry,
  Color,
  Float32BufferAttribute,
  InstancedMesh,
  Line,
  LineBasicMaterial,
  LineSegments,
  Matrix4,
  Mesh,
  MeshLambertMaterial,
  MeshPhongMaterial,
  Quaternion,
  Vector3,
} from 'three';

import { bracket } from './samples.js';
import { radiusTube } from './tube.js';

const FLOWN = '#d95f02';
const KIND_COLOURS = { plan: '#7d8da1', safe_stop: '#d62728' };

/** Index of the last entry of ascending `times` that is <= time, or -1. */
export function lastAtOrBefore(times, time) {
  if (!times.length || time < times[0] - 1e-9) return -1;
  const i = bracket(times, time + 1e-9);
  return times[i] <= time + 1e-9 ? i : i - 1;
}

export class FlyLayer {
  /**
   * @param view the View3D to draw into (its scene, robot factory and sizes)
   * @param data the page data (with `fly` and the flight's log, `logs[].fly`)
   */
  constructor(view, data) {
    this.view = view;
    this.fly = data.fly;
    this.robotData = data.robot;
    this.voxel = data.scene.map.resolution;
    this.addReveals();
    this.addTrajectories();
    const log = data.logs.find((l) => l.fly);
    this.flown = log ? log.controllers[0] : null;
    if (this.flown && this.flown.t.length) this.addFlown();
    this.active = -2;
    this.tubes = new Map();
  }

  addReveals() {
    const rev = this.fly.reveals;
    const n = rev.p.length / 3;
    this.revealTimes = rev.t;
    this.revealCounts = rev.count;
    const material = new MeshLambertMaterial({ color: '#c8742c', clippingPlanes: [this.view.clipPlane] });
    this.revealMesh = new InstancedMesh(new BoxGeometry(1, 1, 1), material, Math.max(1, n));
    const m = new Matrix4();
    const s = this.voxel * 0.98;
    const scale = new Vector3(s, s, s);
    const rot = new Quaternion();
    const pos = new Vector3();
    for (let i = 0; i < n; ++i) {
      pos.set(rev.p[3 * i], rev.p[3 * i + 1], rev.p[3 * i + 2]);
      m.compose(pos, rot, scale);
      this.revealMesh.setMatrixAt(i, m);
    }
    this.revealMesh.instanceMatrix.needsUpdate = true;
    this.revealMesh.count = 0;
    this.revealMesh.frustumCulled = false;
    this.view.scene.add(this.revealMesh);
  }

  addTrajectories() {
    const commits = this.fly.trajectories || [];
    this.commitTimes = commits.map((c) => c.t0);
    // Every commit's polyline as segments of one geometry, in commit order, so "all commits
    // before the active one" is a prefix (a draw range).
    const positions = [];
    const colours = [];
    this.commitStart = [];
    const colour = new Color();
    for (const c of commits) {
      this.commitStart.push(positions.length / 3);
      colour.set(KIND_COLOURS[c.kind] || KIND_COLOURS.plan);
      for (let i = 0; i + 1 < c.t.length; ++i)
        for (const j of [i, i + 1]) {
          positions.push(c.p[3 * j], c.p[3 * j + 1], c.p[3 * j + 2]);
          colours.push(colour.r, colour.g, colour.b);
        }
    }
    this.commitStart.push(positions.length / 3);
    const g = new BufferGeometry();
    g.setAttribute('position', new Float32BufferAttribute(positions, 3));
    g.setAttribute('color', new Float32BufferAttribute(colours, 3));
    this.faded = new LineSegments(g, new LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.35, depthWrite: false }));
    this.faded.frustumCulled = false;
    g.setDrawRange(0, 0);
    this.view.scene.add(this.faded);
  }

  addFlown() {
    const c = this.flown;
    const pts = [];
    for (let i = 0; i < c.t.length; ++i) pts.push(new Vector3(c.act[3 * i], c.act[3 * i + 1], c.act[3 * i + 2]));
    this.path = new Line(new BufferGeometry().setFromPoints(pts), new LineBasicMaterial({ color: FLOWN }));
    this.path.frustumCulled = false;
    this.view.scene.add(this.path);
    this.robot = this.view.makeRobot({}, new Color(FLOWN));
    this.view.scene.add(this.robot.group);
  }

  /** The tube of commit i (made once, when it first becomes active). */
  tube(i) {
    if (this.tubes.has(i)) return this.tubes.get(i);
    const c = this.fly.trajectories[i];
    const pts = [];
    const radii = [];
    for (let k = 0; k < c.t.length; ++k) {
      const v = new Vector3(c.p[3 * k], c.p[3 * k + 1], c.p[3 * k + 2]);
      if (pts.length && v.distanceTo(pts[pts.length - 1]) < 1e-3) continue;
      pts.push(v);
      radii.push(c.r[k]);
    }
    let mesh = null;
    if (pts.length >= 2) {
      const radius = Math.min(0.05, Math.max(0.015, this.view.diag * 0.0012));
      const { geometry } = radiusTube(pts, radii, radius, this.robotData.r_min, this.robotData.r_max, new Color(KIND_COLOURS.plan));
      mesh = new Mesh(geometry, new MeshPhongMaterial({ vertexColors: true, shininess: 30 }));
      mesh.visible = false;
      this.view.scene.add(mesh);
    }
    this.tubes.set(i, mesh);
    return mesh;
  }

  setTime(time) {
    const k = lastAtOrBefore(this.revealTimes, time);
    this.revealMesh.count = k < 0 ? 0 : this.revealCounts[k];
    const active = lastAtOrBefore(this.commitTimes, time);
    if (active !== this.active) {
      const old = this.active >= 0 ? this.tube(this.active) : null;
      if (old) old.visible = false;
      this.active = active;
      const now = active >= 0 ? this.tube(active) : null;
      if (now) now.visible = true;
      this.faded.geometry.setDrawRange(0, active >= 0 ? this.commitStart[active] : 0);
    }
    if (this.flown && this.robot) {
      const c = this.flown;
      const i = bracket(c.t, time);
      const j = Math.min(i + 1, c.t.length - 1);
      const w = j > i ? Math.min(1, Math.max(0, (time - c.t[i]) / (c.t[j] - c.t[i]))) : 0;
      const lerp = (arr, n, d) => arr[n * i + d] + w * (arr[n * j + d] - arr[n * i + d]);
      const p = [0, 1, 2].map((d) => lerp(c.act, 3, d));
      let q = c.q && c.q.length ? [0, 1, 2, 3].map((d) => lerp(c.q, 4, d)) : [1, 0, 0, 0];
      const n = Math.hypot(...q) || 1;
      q = q.map((v) => v / n);
      const r = c.r_act && c.r_act.length ? c.r_act[i] + w * (c.r_act[j] - c.r_act[i]) : this.robotData.r_max;
      this.view.poseRobot(this.robot, p, q, r);
      this.path.geometry.setDrawRange(0, time >= c.t[0] ? i + 2 : 0);
      this.robotState = { t: time, p, r };
    }
  }

  /** Centres [x, y, z] of the revealed voxels drawn now, read back from the instances. */
  revealedCentres() {
    const m = new Matrix4();
    const p = new Vector3();
    const out = [];
    for (let i = 0; i < this.revealMesh.count; ++i) {
      this.revealMesh.getMatrixAt(i, m);
      p.setFromMatrixPosition(m);
      out.push([p.x, p.y, p.z]);
    }
    return out;
  }

  /** What is drawn now (tests): revealed voxel count, active commit, faded vertices, robot. */
  state() {
    const c = this.active >= 0 ? this.fly.trajectories[this.active] : null;
    return {
      revealed: this.revealMesh.count,
      active: c ? c.index : -1,
      activeLabel: c ? c.label : null,
      activeTube: !!(this.active >= 0 && this.tube(this.active) && this.tube(this.active).visible),
      fadedVertices: this.faded.geometry.drawRange.count,
      robot: this.robotState || null,
    };
  }
}
