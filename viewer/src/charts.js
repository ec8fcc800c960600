// Charts against time (uPlot): radius, speed and acceleration of every plan; with tracking
// logs, reference vs actual position per controller and the tracking error. A vertical marker
// follows the timeline; clicking a chart moves the timeline there.
import uPlot from 'uplot';

import { AXIS_COLOURS, logColour, planColour } from './colors.js';
import { eventClass, isNotable } from './flypanel.js';
import { column } from './samples.js';

const HEIGHT = 190;
/** Event line colours (the timeline marks' colours, translucent). */
const EVENT_STROKE = {
  failed: 'rgba(230, 171, 2, 0.35)',
  stop: 'rgba(214, 39, 40, 0.6)',
  collision: 'rgba(0, 0, 0, 0.8)',
  goal: 'rgba(44, 160, 44, 0.7)',
  other: 'rgba(117, 112, 179, 0.4)',
};

function chartWidth(el) {
  return Math.max(240, Math.floor(el.clientWidth) - 4);
}

export class Charts {
  /**
   * @param container element the chart cards are added to
   * @param data the page data
   * @param onPick called with a time when a chart is clicked
   */
  constructor(container, data, onPick) {
    this.container = container;
    this.onPick = onPick;
    this.charts = [];
    this.time = 0;
    // A flight's notable events as thin vertical lines on every chart.
    this.events = data.fly ? data.fly.events.filter((e) => isNotable(e.name)) : [];
    const plans = data.plans.map((p, i) => ({ plan: p, colour: planColour(i) })).filter((x) => x.plan.samples);
    if (plans.length) {
      const joined = (key) => uPlot.join(plans.map(({ plan }) => [plan.samples.t, plan.samples[key].map((v) => v)]));
      const planSeries = plans.map(({ plan, colour }) => ({ label: plan.label, stroke: colour, width: 1.6 }));
      const radius = joined('r');
      const { r_min: rMin, r_max: rMax } = data.robot;
      radius.push(radius[0].map(() => rMin), radius[0].map(() => rMax));
      this.add('radius', 'Radius r [m]', radius, [
        ...planSeries,
        { label: 'r_min', stroke: '#9aa3ad', dash: [4, 4], width: 1 },
        { label: 'r_max', stroke: '#9aa3ad', dash: [4, 4], width: 1 },
      ]);
      this.add('speed', 'Speed |v| [m/s]', joined('speed'), planSeries);
      if (plans.some(({ plan }) => plan.samples.acc.some((v) => v != null)))
        this.add('acc', 'Acceleration |a| [m/s\u00b2]', joined('acc'), planSeries);
    }
    const controllers = [];
    data.logs.forEach((log) => log.controllers.forEach((c) => controllers.push({ c, file: log.file })));
    controllers.forEach(({ c }, i) => {
      const series = [];
      const values = [c.t];
      ['x', 'y', 'z'].forEach((axis, k) => {
        values.push(column(c.ref, 3, k));
        series.push({ label: `${axis} ref`, stroke: AXIS_COLOURS[k], dash: [5, 4], width: 1.2 });
        values.push(column(c.act, 3, k));
        series.push({ label: `${axis}`, stroke: AXIS_COLOURS[k], width: 1.6 });
      });
      this.add(`track-${i}`, `Position: reference vs actual [m] (${c.name})`, values, series);
    });
    // A flight changes its size: its reference and flown radius.
    data.logs.filter((log) => log.fly).forEach((log) =>
      log.controllers.filter((c) => c.r_ref.length && c.r_act.length).forEach((c) =>
        this.add('fly-radius', 'Radius: reference vs flown [m]', [c.t, c.r_ref, c.r_act], [
          { label: 'r ref', stroke: '#7d8da1', dash: [5, 4], width: 1.2 },
          { label: 'r', stroke: logColour(0), width: 1.6 },
        ]),
      ),
    );
    if (controllers.length) {
      const err = uPlot.join(controllers.map(({ c }) => [c.t, c.err]));
      this.add(
        'error',
        'Tracking error |p - p_ref| [m]',
        err,
        controllers.map(({ c }, i) => ({ label: `${c.name} (RMSE ${(c.rmse_m * 1000).toPrecision(3)} mm)`, stroke: logColour(i), width: 1.6 })),
      );
    }
    new ResizeObserver(() => this.resize()).observe(container);
  }

  add(id, title, values, series) {
    const card = document.createElement('div');
    card.className = 'chart-card';
    card.dataset.chart = id;
    this.container.appendChild(card);
    const marker = document.createElement('div');
    marker.className = 'chart-marker';
    const opts = {
      title,
      width: chartWidth(card),
      height: HEIGHT,
      scales: { x: { time: false } },
      series: [{ label: 't [s]', value: (u, v) => (v == null ? '-' : v.toFixed(2)) }].concat(
        series.map((s) => ({ spanGaps: true, points: { show: false }, value: (u, v) => (v == null ? '-' : v.toFixed(3)), ...s })),
      ),
      axes: [{ label: 't [s]', size: 36, labelSize: 18 }, { size: 52 }],
      legend: { live: true },
      cursor: { drag: { x: true, y: false } },
      hooks: {
        ready: [
          (u) => {
            u.over.appendChild(marker);
            u.over.addEventListener('click', (e) => {
              const t = u.posToVal(e.offsetX, 'x');
              if (Number.isFinite(t)) this.onPick(t);
            });
          },
        ],
        setScale: [(u) => this.placeMarker(u, marker)],
        draw: [(u) => this.drawEvents(u)],
      },
    };
    const chart = new uPlot(opts, values, card);
    this.charts.push({ chart, card, marker });
    this.placeMarker(chart, marker);
  }

  drawEvents(u) {
    if (!this.events.length) return;
    const { ctx } = u;
    const { top, height } = u.bbox;
    ctx.save();
    ctx.lineWidth = 1;
    for (const e of this.events) {
      const x = Math.round(u.valToPos(e.t, 'x', true)) + 0.5;
      if (!Number.isFinite(x) || x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
      ctx.strokeStyle = EVENT_STROKE[eventClass(e.name)] || EVENT_STROKE.other;
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
    }
    ctx.restore();
  }

  placeMarker(u, marker) {
    const x = u.valToPos(this.time, 'x');
    marker.style.display = Number.isFinite(x) && x >= 0 && x <= u.over.clientWidth ? 'block' : 'none';
    marker.style.left = `${x}px`;
  }

  setTime(time) {
    this.time = time;
    for (const { chart, marker } of this.charts) this.placeMarker(chart, marker);
  }

  resize() {
    for (const { chart, card, marker } of this.charts) {
      const w = chartWidth(card);
      if (Math.abs(w - chart.width) > 2) chart.setSize({ width: w, height: HEIGHT });
      this.placeMarker(chart, marker);
    }
  }
}
