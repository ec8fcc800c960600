// A trajectory tube: a TubeGeometry along points whose vertex colours follow the radius (or
// one colour), shared by the plans and a flight's active committed trajectory.
import { CatmullRomCurve3, Float32BufferAttribute, TubeGeometry } from 'three';

import { radiusRgb } from './colors.js';

/**
 * @param pts Vector3 points (no two consecutive closer than ~1 mm: coincident points give NaN frames)
 * @param radii robot radius at each point
 * @param tubeRadius drawn tube radius, m
 * @param colour the one-colour alternative (a THREE.Color)
 * @returns {geometry, radiusColours, planColours} (the colour attributes to swap in)
 */
export function radiusTube(pts, radii, tubeRadius, rMin, rMax, colour) {
  const curve = new CatmullRomCurve3(pts, false, 'centripetal');
  const segments = Math.min(2000, pts.length * 2);
  const radial = 10;
  const geometry = new TubeGeometry(curve, segments, tubeRadius, radial, false);
  // TubeGeometry walks the curve by arc length: find the radius at each ring the same way.
  const cum = [0];
  for (let i = 1; i < pts.length; ++i) cum.push(cum[i - 1] + pts[i].distanceTo(pts[i - 1]));
  const total = cum[cum.length - 1] || 1;
  const radiusColours = [];
  const planColours = [];
  let k = 0;
  for (let i = 0; i <= segments; ++i) {
    const d = (i / segments) * total;
    while (k + 2 < cum.length && cum[k + 1] < d) ++k;
    const w = cum[k + 1] > cum[k] ? Math.min(1, (d - cum[k]) / (cum[k + 1] - cum[k])) : 0;
    const r = radii[k] + w * (radii[Math.min(k + 1, radii.length - 1)] - radii[k]);
    const rgb = radiusRgb(r, rMin, rMax);
    for (let j = 0; j <= radial; ++j) {
      radiusColours.push(rgb[0], rgb[1], rgb[2]);
      planColours.push(colour.r, colour.g, colour.b);
    }
  }
  const radiusAttr = new Float32BufferAttribute(radiusColours, 3);
  geometry.setAttribute('color', radiusAttr);
  return { geometry, radiusColours: radiusAttr, planColours: new Float32BufferAttribute(planColours, 3) };
}
