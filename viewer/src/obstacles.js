// Moving obstacles (scene `dynamic_obstacles:`) drawn at their place at the timeline's time.
// The page data holds each centre sampled by the C++ motion model at every bend (waypoint
// times, bounces) plus a fixed step (app/view_obstacles.cpp), so linear interpolation here is
// the model itself: the page never re-implements the motion laws.
import {
  BoxGeometry,
  BufferGeometry,
  CylinderGeometry,
  EdgesGeometry,
  Float32BufferAttribute,
  Group,
  Line,
  LineBasicMaterial,
  LineSegments,
  Mesh,
  MeshPhongMaterial,
  SphereGeometry,
} from 'three';

import { bracket } from './samples.js';

const COLOUR = '#8e44ad';

/** Centre [x, y, z] of an obstacle of the page data at scene time `time` (held at the ends). */
export function obstacleCentreAt(obstacle, time) {
  const { t, c } = obstacle;
  const i = bracket(t, time);
  const j = Math.min(i + 1, t.length - 1);
  const w = j > i ? Math.min(1, Math.max(0, (time - t[i]) / (t[j] - t[i]))) : 0;
  return [0, 1, 2].map((k) => c[3 * i + k] + w * (c[3 * j + k] - c[3 * i + k]));
}

function shapeGeometry(o) {
  if (o.shape === 'box') return new BoxGeometry(o.size[0], o.size[1], o.size[2]);
  if (o.shape === 'cylinder') return new CylinderGeometry(o.radius, o.radius, o.height, 32).rotateX(Math.PI / 2);
  return new SphereGeometry(o.radius, 28, 18);
}

export class MovingObstacles {
  /**
   * @param scene the three.js scene to add the shapes to
   * @param obstacles `scene.moving_obstacles` of the page data
   */
  constructor(scene, obstacles) {
    this.obstacles = obstacles || [];
    this.meshes = this.obstacles.map((o) => {
      const group = new Group();
      const geometry = shapeGeometry(o);
      group.add(new Mesh(geometry, new MeshPhongMaterial({ color: COLOUR, transparent: true, opacity: 0.72, shininess: 40 })));
      group.add(new LineSegments(new EdgesGeometry(geometry, 30), new LineBasicMaterial({ color: '#4a235a' })));
      scene.add(group);
      // Its whole path, faint, so where it is going shows at every time.
      const trail = new BufferGeometry();
      trail.setAttribute('position', new Float32BufferAttribute(o.c, 3));
      scene.add(new Line(trail, new LineBasicMaterial({ color: COLOUR, transparent: true, opacity: 0.35 })));
      return group;
    });
    this.time = 0;
  }

  setTime(time) {
    this.time = time;
    this.obstacles.forEach((o, i) => {
      const p = obstacleCentreAt(o, time);
      this.meshes[i].position.set(p[0], p[1], p[2]);
    });
  }

  /** Per obstacle: name, shape and the drawn centre (the mesh's position, not a recomputation). */
  drawn() {
    return this.obstacles.map((o, i) => {
      const m = this.meshes[i].position;
      return { name: o.name, shape: o.shape, p: [m.x, m.y, m.z] };
    });
  }
}
