// The page side of a `morphplan fly` log: the fly.json summary, the events (marks on the
// timeline and a list; a click moves the timeline to the event) and the flight's rows of the
// "At time t" panel.

/** Events worth a mark; the frequent ones (replan, commit) are only counted. */
export function isNotable(name) {
  return !(name === 'replan' || name === 'commit');
}

const EVENT_CLASS = [
  [/^collision/, 'collision'],
  [/^goal/, 'goal'],
  [/^safe_stop|^stop_/, 'stop'],
  [/^replan_failed|^unsafe/, 'failed'],
];

export function eventClass(name) {
  const hit = EVENT_CLASS.find(([re]) => re.test(name));
  return hit ? hit[1] : 'other';
}

function get(obj, path) {
  return path.split('.').reduce((o, k) => (o != null && typeof o === 'object' ? o[k] : undefined), obj);
}

/** [label, key path in fly.json, unit scale, digits]: what the summary table shows. */
const SUMMARY = [
  ['status', 'status'],
  ['message', 'message'],
  ['time to goal [s]', 'time_to_goal_s', 1, 2],
  ['path length [m]', 'path_length_m', 1, 2],
  ['replans', 'replans'],
  ['failed replans', 'failed_replans'],
  ['unsafe replans', 'unsafe_replans'],
  ['safe stops', 'safe_stops'],
  ['collisions', 'collisions'],
  ['replan latency p50 [ms]', 'replan_latency_s.p50', 1000, 1],
  ['replan latency p99 [ms]', 'replan_latency_s.p99', 1000, 1],
  ['map update p50 [ms]', 'map_update_s.p50', 1000, 1],
  ['map update p99 [ms]', 'map_update_s.p99', 1000, 1],
  ['known fraction', 'known_fraction', 1, 3],
  ['min true clearance [m]', 'min_true_clearance_m', 1, 3],
  ['max stitch discontinuity', 'max_stitch_discontinuity', 1, 4],
  ['scans', 'scans'],
  ['pipeline', 'pipeline'],
  ['controller', 'controller'],
  ['sensor', 'sensor'],
  ['prior', 'prior'],
  ['seed', 'seed'],
];

function text(v, scale = 1, digits = 3) {
  if (v == null) return '\u2013';
  if (typeof v === 'number') return Number.isInteger(v) && scale === 1 ? String(v) : (v * scale).toFixed(digits);
  if (typeof v === 'string') return v;
  return JSON.stringify(v);
}

/** The summary table (#fly-summary); keys the page does not know (e.g. a `sensed` block) are
 *  simply not shown. */
export function buildFlySummary(el, fly) {
  const s = fly.summary || {};
  const rows = SUMMARY.filter(([, key]) => get(s, key) !== undefined && get(s, key) !== '').map(([label, key, scale, digits]) =>
    el('tr', { 'data-key': key }, [el('th', { text: label }), el('td', { text: text(get(s, key), scale, digits) })]),
  );
  const fc = s.first_collision;
  if (fc && typeof fc === 'object' && Array.isArray(fc.position))
    rows.push(el('tr', { 'data-key': 'first_collision' }, [el('th', { text: 'first collision' }),
      el('td', { text: `t ${text(fc.t, 1, 2)} s at (${fc.position.map((v) => text(v, 1, 2)).join(', ')})` })]));
  const rev = fly.reveals;
  const shown = rev.p.length / 3;
  rows.push(el('tr', {}, [el('th', { text: 'revealed voxels' }),
    el('td', { text: shown < fly.reveals_total ? `${shown} of ${fly.reveals_total} shown` : String(fly.reveals_total) })]));
  rows.push(el('tr', {}, [el('th', { text: 'committed trajectories' }), el('td', { text: String((fly.trajectories || []).length) })]));
  return el('table', { id: 'fly-summary' }, [el('tbody', {}, rows)]);
}

/** Event marks over the slider (#event-marks) and the clickable list (#event-list). */
export function buildEvents(el, fly, duration, onPick) {
  const notable = fly.events.filter((e) => isNotable(e.name));
  const marks = el('div', { class: 'event-marks', id: 'event-marks' });
  // One mark per event time: events of one step (e.g. `unsafe` and the stop it causes) would
  // otherwise stack on one spot, and the top one would hide the others from the pointer.
  const groups = [];
  for (const e of notable) {
    const g = groups[groups.length - 1];
    if (g && g.t === e.t) g.names.push(e.name);
    else groups.push({ t: e.t, names: [e.name] });
  }
  const severity = (c) => ['collision', 'goal', 'stop', 'failed', 'other'].indexOf(c);
  for (const g of groups) {
    const f = duration > 0 ? Math.min(1, Math.max(0, g.t / duration)) : 0;
    const cls = g.names.map(eventClass).reduce((a, b) => (severity(b) < severity(a) ? b : a));
    const mark = el('span', { class: `mark ${cls}`, 'data-t': String(g.t), title: `${g.t.toFixed(3)} s ${g.names.join(', ')}`,
      style: `left: calc(8px + (100% - 16px) * ${f})` });
    mark.addEventListener('click', () => onPick(g.t));
    marks.appendChild(mark);
  }
  const counts = {};
  for (const e of fly.events) counts[e.name] = (counts[e.name] || 0) + 1;
  const frequent = Object.entries(counts).filter(([n]) => !isNotable(n)).map(([n, k]) => `${n} \u00d7${k}`);
  const list = el('ol', { class: 'event-list', id: 'event-list' });
  notable.forEach((e) => {
    const b = el('button', { type: 'button', 'data-t': String(e.t), class: eventClass(e.name) }, [
      el('span', { class: 'et', text: `${e.t.toFixed(2)} s` }),
      el('span', { class: 'en', text: e.name }),
    ]);
    b.addEventListener('click', () => onPick(e.t));
    list.appendChild(el('li', {}, [b]));
  });
  const note = el('p', { class: 'event-note', text: notable.length ? frequent.join(', ') : `no notable events; ${frequent.join(', ')}` });
  return { marks, list, note };
}
