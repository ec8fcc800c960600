// Entry of the viewer page: reads the data block `morphplan view` inlined, lays out the page
// (3-D view, legend, current values, timeline, metrics, charts) and keeps them on one time.
import 'uplot/dist/uPlot.min.css';
import './style.css';

import { Charts } from './charts.js';
import { FlyLayer } from './fly3d.js';
import { buildEvents, buildFlySummary } from './flypanel.js';
import { MovingObstacles } from './obstacles.js';
import { logColour, planColour, radiusGradientCss } from './colors.js';
import { logStateAt, planStateAt } from './samples.js';
import { View3D } from './view3d.js';

const METRICS = [
  ['pce', 'PCE'],
  ['rce', 'RCE'],
  ['sorr', 'SORR'],
  ['time_cost', 'time cost'],
  ['total_cost', 'total cost'],
  ['energy_kj', 'energy [kJ]'],
  ['duration_s', 'duration [s]'],
  ['min_clearance_m', 'min clearance [m]'],
  ['max_speed', 'max speed [m/s]'],
  ['max_acc', 'max acc [m/s\u00b2]'],
  ['frontend_time_s', 'front-end time [s]'],
  ['optimizer_time_s', 'optimizer time [s]'],
  ['verify_time_s', 'verify time [s]'],
];

function el(tag, attrs = {}, children = []) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k === 'text') e.textContent = v;
    else if (k === 'style') e.style.cssText = v;
    else e.setAttribute(k, v);
  }
  for (const c of children) e.appendChild(typeof c === 'string' ? document.createTextNode(c) : c);
  return e;
}

function fmt(v, digits = 3) {
  if (v == null || Number.isNaN(v)) return '\u2013';
  if (typeof v !== 'number') return String(v);
  if (Number.isInteger(v) && Math.abs(v) >= 1000) return v.toLocaleString('en');
  return Math.abs(v) >= 1000 ? v.toFixed(0) : v.toFixed(digits);
}

function readData() {
  const block = document.getElementById('morphplan-data');
  if (!block) throw new Error('no #morphplan-data block: this page was not made by `morphplan view`');
  return JSON.parse(block.textContent);
}

function buildLayout(data) {
  const app = document.getElementById('app') || document.body.appendChild(el('div', { id: 'app' }));
  const map = data.scene.map;
  const header = el('header', {}, [
    el('h1', { text: data.title }),
    el('span', {
      class: 'sub',
      text:
        `${data.scene.path} \u00b7 ${fmt(map.occupied_leaves, 0)} occupied leaves \u2192 ` +
        `${fmt(map.box_count, 0)} boxes (cell ${map.cell} m)`,
    }),
  ]);
  const viewBox = el('div', { class: 'view3d', id: 'view3d' });
  const side = el('aside', { class: 'side' });
  const timeline = el('div', { class: 'timeline' });
  const metrics = el('section', { class: 'metrics' });
  const charts = el('section', { class: 'charts', id: 'charts' });
  app.append(header, el('div', { class: 'main' }, [viewBox, side]), timeline, metrics, charts);
  return { viewBox, side, timeline, metrics, charts };
}

function buildLegend(side, data, onToggle) {
  const list = el('ul', { class: 'legend', id: 'legend' });
  data.plans.forEach((plan, i) => {
    const box = el('input', { type: 'checkbox' });
    box.checked = true;
    box.disabled = !plan.samples;
    box.addEventListener('change', () => onToggle(i, box.checked));
    const status = plan.status === 'success' ? '' : ` [${plan.status}]`;
    const li = el('li', { 'data-plan': String(i), title: plan.file }, [
      el('label', {}, [
        box,
        el('span', { class: 'swatch', style: `background:${planColour(i)}` }),
        el('span', { class: 'name', text: plan.label + status }),
      ]),
      el('span', { class: 'file', text: plan.file }),
    ]);
    list.appendChild(li);
  });
  data.logs.forEach((log) =>
    log.controllers.forEach((c) => {
      const i = list.querySelectorAll('li.log').length;
      list.appendChild(
        el('li', { class: 'log', title: log.file }, [
          el('label', {}, [
            el('span', { class: 'swatch line', style: `background:${logColour(i)}` }),
            el('span', { class: 'name', text: `flown: ${c.name}` }),
          ]),
          el('span', { class: 'file', text: log.file }),
        ]),
      );
    }),
  );
  (data.scene.moving_obstacles || []).forEach((o) =>
    list.appendChild(
      el('li', { class: 'obstacle', title: 'moving obstacle (scene dynamic_obstacles)' }, [
        el('label', {}, [el('span', { class: 'swatch', style: 'background:#8e44ad' }), el('span', { class: 'name', text: `moving: ${o.name}` })]),
        el('span', { class: 'file', text: o.shape }),
      ]),
    ),
  );
  const { r_min: rMin, r_max: rMax } = data.robot;
  const bar = el('div', { class: 'colourbar' }, [
    el('span', { text: `r ${rMin.toFixed(3)}` }),
    el('span', { class: 'bar', style: `background:${radiusGradientCss()}` }),
    el('span', { text: `${rMax.toFixed(3)} m` }),
  ]);
  side.append(el('h2', { text: 'Trajectories' }), list, bar);
}

function buildControls(side, view, mapMode) {
  const select = (label, options, onChange) => {
    const s = el('select', {}, options.map(([v, t]) => el('option', { value: v, text: t })));
    s.addEventListener('change', () => onChange(s.value));
    return el('label', { class: 'control' }, [label, s]);
  };
  const mapSelect = select('Map', [['solid', 'solid'], ['translucent', 'translucent'], ['ghost', 'ghost'], ['hidden', 'hidden']], (v) => view.setMapMode(v));
  mapSelect.querySelector('select').id = 'map-mode';
  mapSelect.querySelector('select').value = mapMode;
  view.setMapMode(mapMode);
  const zMin = view.boundsMin.z;
  const zMax = view.boundsMax.z;
  const clip = el('input', { type: 'range', id: 'clip', min: String(zMin), max: String(zMax), step: '0.05', value: String(zMax) });
  clip.addEventListener('input', () => {
    const z = Number(clip.value);
    view.setClipHeight(z >= zMax - 1e-9 ? null : z);
  });
  const views = el(
    'div',
    { class: 'buttons' },
    ['fit', 'top', 'side', 'follow'].map((v) => {
      const b = el('button', { type: 'button', text: v, title: v === 'follow' ? 'keep the first shown robot in the centre' : `${v} view` });
      b.addEventListener('click', () => view.setView(v));
      return b;
    }),
  );
  side.append(
    el('h2', { text: 'View' }),
    select('Tube colour', [['radius', 'radius'], ['plan', 'trajectory']], (v) => view.setColourMode(v)),
    mapSelect,
    el('label', { class: 'control' }, ['Map below z', clip]),
    el('div', { class: 'control' }, ['Camera', views]),
  );
}

function buildMetrics(section, data) {
  const plans = data.plans;
  if (!plans.length && !data.logs.length) return;
  const table = el('table', { id: 'metrics-table' });
  const head = el('tr', {}, [el('th', { text: '' })]);
  plans.forEach((p, i) =>
    head.appendChild(el('th', {}, [el('span', { class: 'swatch', style: `background:${planColour(i)}` }), p.label])),
  );
  table.appendChild(el('thead', {}, [head]));
  const body = el('tbody');
  table.appendChild(body);
  const row = (label, values, cls) => body.appendChild(el('tr', cls ? { class: cls } : {}, [el('th', { text: label }), ...values.map((v) => el('td', { text: v }))]));
  row('status', plans.map((p) => p.status + (p.message ? `: ${p.message}` : '')), 'status');
  row('radius mode', plans.map((p) => p.radius_mode || '\u2013'));
  row('front-end', plans.map((p) => p.frontend.name || '\u2013'));
  row('expanded nodes', plans.map((p) => fmt(p.frontend.expanded_nodes, 0)));
  row('seed', plans.map((p) => String(p.seed)));
  const known = new Set(METRICS.map(([k]) => k));
  const extra = [...new Set(plans.flatMap((p) => Object.keys(p.metrics)))].filter((k) => !known.has(k));
  for (const [key, label] of METRICS.concat(extra.map((k) => [k, k]))) {
    if (!plans.some((p) => key in p.metrics)) continue;
    row(label, plans.map((p) => fmt(p.metrics[key])));
  }
  const logs = [];
  data.logs.forEach((log) => log.controllers.forEach((c) => logs.push(c)));
  const parts = plans.length ? [el('h2', { text: 'Metrics' }), table] : [];
  if (logs.length) {
    const lt = el('table', { id: 'tracking-table' }, [
      el('thead', {}, [el('tr', {}, [el('th', { text: 'controller' }), el('th', { text: 'rows' }), el('th', { text: 'position RMSE [mm]' })])]),
      el('tbody', {}, logs.map((c) => el('tr', {}, [el('th', { text: c.name }), el('td', { text: String(c.rows) }), el('td', { text: (c.rmse_m * 1000).toPrecision(3) })]))),
    ]);
    parts.push(el('h2', { text: 'Tracking' }), lt);
  }
  section.append(...parts);
}

function main() {
  const data = readData();
  document.title = data.title;
  const ui = buildLayout(data);
  const duration = Math.max(0, data.duration_s || 0, ...data.plans.filter((p) => p.samples).map((p) => p.samples.t[p.samples.t.length - 1]),
    ...data.logs.flatMap((l) => l.controllers.map((c) => (c.t.length ? c.t[c.t.length - 1] : 0))));

  let renders = 0;
  let view = null;
  try {
    view = new View3D(ui.viewBox, data, () => { renders += 1; });
  } catch (err) {
    ui.viewBox.appendChild(el('p', { class: 'error', text: `3-D view unavailable: ${err.message}` }));
  }
  const fly = data.fly && view ? new FlyLayer(view, data) : null;
  if (fly) view.addLayer(fly);
  const movers = view && data.scene.moving_obstacles && data.scene.moving_obstacles.length
    ? new MovingObstacles(view.scene, data.scene.moving_obstacles) : null;
  if (movers) view.addLayer(movers);
  buildLegend(ui.side, data, (i, on) => view && view.setPlanVisible(i, on));
  const current = el('div', { class: 'current', id: 'current' });
  ui.side.append(el('h2', { text: 'At time t' }), current);
  let events = null;
  if (data.fly) {
    events = buildEvents(el, data.fly, duration, (t) => setTime(t));
    ui.side.append(el('h2', { text: 'Events' }), events.list, events.note);
  }
  // A flight's true map is ghosted: what the robot knew is the revealed voxels.
  if (view) buildControls(ui.side, view, data.fly ? 'ghost' : 'solid');
  if (data.fly) ui.metrics.append(el('h2', { text: 'Flight (fly.json)' }), buildFlySummary(el, data.fly));
  buildMetrics(ui.metrics, data);

  // Timeline.
  const play = el('button', { type: 'button', class: 'play', id: 'play', text: '\u25b6' });
  const slider = el('input', { type: 'range', id: 'time', min: '0', max: String(duration), step: '0.01', value: '0' });
  const readout = el('span', { class: 'readout', id: 'readout' });
  const rate = el('select', { id: 'rate' }, ['0.25', '0.5', '1', '2', '4'].map((v) => el('option', { value: v, text: `${v}\u00d7` })));
  rate.value = '1';
  const track = el('div', { class: 'slider-wrap' }, [slider]);
  if (events) track.appendChild(events.marks);
  ui.timeline.append(play, track, readout, rate);

  let charts = null;
  let time = 0;
  const setTime = (t) => {
    time = Math.min(duration, Math.max(0, t));
    slider.value = String(time);
    readout.textContent = `t = ${time.toFixed(2)} / ${duration.toFixed(2)} s`;
    if (view) view.setTime(time);
    if (charts) charts.setTime(time);
    const rows = data.plans.map((plan, i) => {
      if (!plan.samples) return el('tr', {}, [el('th', { text: plan.label }), el('td', { colspan: '3', text: plan.status })]);
      const s = planStateAt(plan.samples, time);
      return el('tr', {}, [
        el('th', {}, [el('span', { class: 'swatch', style: `background:${planColour(i)}` }), plan.label]),
        el('td', { text: `${fmt(s.speed, 2)} m/s` }),
        el('td', { text: `r ${fmt(s.r, 3)} m` }),
        el('td', { text: s.acc == null ? '' : `${fmt(s.acc, 2)} m/s\u00b2` }),
      ]);
    });
    data.logs.forEach((log) =>
      log.controllers.forEach((c) => {
        const s = logStateAt(c, time);
        rows.push(el('tr', {}, [el('th', { text: c.name }), el('td', { colspan: '3', text: s ? `error ${(s.err * 1000).toFixed(2)} mm` : '\u2013' })]));
      }),
    );
    if (fly) {
      const st = fly.state();
      rows.push(el('tr', {}, [el('th', { text: 'committed' }), el('td', { colspan: '3', id: 'active-commit', text: st.activeLabel || '\u2013' })]));
      rows.push(el('tr', {}, [el('th', { text: 'revealed' }), el('td', { colspan: '3', id: 'revealed-count', text: `${st.revealed} voxels` })]));
    }
    current.replaceChildren(el('table', {}, [el('tbody', {}, rows)]));
  };
  charts = new Charts(ui.charts, data, setTime);

  let playing = false;
  let last = 0;
  const tick = (now) => {
    if (!playing) return;
    const dt = Math.min(0.1, (now - last) / 1000);
    last = now;
    const next = time + dt * Number(rate.value);
    setTime(next);
    if (next >= duration) {
      playing = false;
      play.textContent = '\u25b6';
      return;
    }
    requestAnimationFrame(tick);
  };
  play.addEventListener('click', () => {
    playing = !playing;
    play.textContent = playing ? '\u275a\u275a' : '\u25b6';
    if (playing) {
      if (time >= duration) setTime(0);
      last = performance.now();
      requestAnimationFrame(tick);
    }
  });
  slider.addEventListener('input', () => setTime(Number(slider.value)));
  document.addEventListener('keydown', (e) => {
    if (e.target && e.target.tagName === 'SELECT') return;
    if (e.code === 'Space') {
      e.preventDefault();
      play.click();
    }
  });
  setTime(0);

  // Hooks for scripted use (tests, screenshot tooling).
  window.morphplanViewer = {
    ready: true,
    webgl: !!view,
    duration,
    legend: () => [...document.querySelectorAll('#legend li[data-plan] .name')].map((n) => n.textContent),
    time: () => time,
    setTime,
    renders: () => renders,
    setView: (v) => view && view.setView(v),
    lookAt: (target, dir, dist) => view && view.lookAt(target, dir, dist),
    setMapMode: (m) => view && view.setMapMode(m),
    setClipHeight: (z) => {
      const clip = document.getElementById('clip');
      if (clip) clip.value = String(z == null ? clip.max : z);
      if (view) view.setClipHeight(z);
    },
    setColourMode: (m) => view && view.setColourMode(m),
    /** Per plan: whether its tube exists, has finite vertices, and the smallest ring diameter
     *  over twice the tube radius (1 for a sound tube; 0 where frames degenerate). */
    tubes: () =>
      (view ? view.plans : []).map((e) => {
        if (!e.tube) return { tube: false };
        const g = e.tube.geometry;
        g.computeBoundingSphere();
        const { radius, radialSegments } = g.parameters;
        const pos = g.getAttribute('position');
        const ring = radialSegments + 1;
        let ratio = Infinity;
        for (let i = 0; i + ring <= pos.count; i += ring) {
          const a = i;
          const b = i + Math.floor(radialSegments / 2);
          const d = Math.hypot(pos.getX(a) - pos.getX(b), pos.getY(a) - pos.getY(b), pos.getZ(a) - pos.getZ(b));
          ratio = Math.min(ratio, d / (2 * radius));
        }
        return { tube: true, finite: Number.isFinite(g.boundingSphere.radius), ring: Math.round(ratio * 100) / 100 };
      }),
    /** Per plan: whether a robot is drawn and whether it carries a payload box. */
    robots: () => (view ? view.plans : []).map((e) => ({ robot: !!e.robot, payload: !!(e.robot && e.robot.payload) })),
    benchRender: (n) => (view ? view.benchRender(n) : null),
    mapInstances: () => (view && view.mapMesh ? view.mapMesh.count : 0),
    /** A flight's drawn state (null without one): revealed voxel count, active commit, robot. */
    fly: () => (fly ? fly.state() : null),
    /** Centres of the revealed voxels drawn now, in reveal order. */
    revealedCentres: () => (fly ? fly.revealedCentres() : []),
    /** Drawn centre of every moving obstacle. */
    obstacles: () => (movers ? movers.drawn() : []),
  };
}

main();
