// The `viewer_fly` case of viewer_test.mjs: a real `morphplan fly` viewed with `view --fly`, checked
// in headless Chromium against the flight's own files (map_reveals.csv, committed.csv, log.csv,
// fly.json).
import assert from 'node:assert/strict';
import { cpSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';

import { changedPixels, launchBrowser, openPage, pixelStats } from './browser.mjs';

/** Rows of a CSV as objects (header names as keys; numbers where they parse). */
function readCsvRows(path) {
  const [head, ...lines] = readFileSync(path, 'utf8').trim().split('\n');
  const keys = head.split(',');
  return lines.map((l) => {
    const f = l.split(',');
    return Object.fromEntries(keys.map((k, i) => [k, f[i] !== undefined && f[i] !== '' && !Number.isNaN(Number(f[i])) ? Number(f[i]) : f[i]]));
  });
}

/** A real `morphplan fly` in the flight tests' room (a wall the depth camera reveals), viewed. */
export async function flyCase({ morphplan, view, work, repo, fixtures }) {
  const scene = join(fixtures, 'fly_room.yaml');
  const dir = join(work, 'flight');
  const r = morphplan(['fly', '--scene', scene, '--pipeline', join(repo, 'configs/pipelines/shape_adaptive.yaml'),
    '--controller', 'geometric', '--sensor', join(repo, 'configs/sensors/depth_camera.yaml'), '--horizon', '6',
    '--max-time', '20', '--seed', '7', '--out', dir]);
  assert.ok(r.code === 0 || r.code === 1, `fly exit ${r.code}: ${r.stderr}`);
  const summary = JSON.parse(readFileSync(join(dir, 'fly.json'), 'utf8'));
  console.log(`# fly: ${summary.status}, ${summary.replans} replans, ${summary.safe_stops} safe stops`);
  const page = view(['--fly', dir, '--scene', scene], 'fly.html');
  const reveals = readCsvRows(join(dir, 'map_reveals.csv'));
  const scanTimes = [...new Set(reveals.map((x) => x.t))];
  const commits = [];
  for (const row of readCsvRows(join(dir, 'committed.csv')))
    if (!commits.length || commits[commits.length - 1].index !== row.index) commits.push({ index: row.index, t: row.commit_t, kind: row.kind });
  const log = readCsvRows(join(dir, 'log.csv'));
  assert.ok(scanTimes.length >= 3, `the flight revealed voxels in only ${scanTimes.length} scans`);
  assert.ok(commits.length >= 3, `only ${commits.length} commits`);

  test('a fly log in headless Chromium', async (t) => {
    const browser = await launchBrowser();
    try {
      const { page: p, problems } = await openPage(browser, page);
      const fly = () => p.evaluate(() => window.morphplanViewer.fly());
      const at = (time) => p.evaluate((x) => window.morphplanViewer.setTime(x), time);
      await t.test('loads with no console errors and draws a non-blank view', async () => {
        assert.deepEqual(problems, []);
        const stats = await pixelStats(p);
        assert.ok(stats.stddev > 12 && stats.foreground > 0.03, JSON.stringify(stats));
      });
      await t.test('revealed voxels at time t are the map_reveals.csv rows up to t', async () => {
        const probes = [0, ...scanTimes.slice(0, 6), ...scanTimes.map((x, i) => (i + 1 < scanTimes.length ? (x + scanTimes[i + 1]) / 2 : x + 0.5)).filter((_, i) => i % 3 === 0), scanTimes[scanTimes.length - 1] + 1];
        for (const time of probes) {
          await at(time);
          const expected = reveals.filter((x) => x.t <= time + 1e-9).length;
          const got = (await fly()).revealed;
          assert.equal(got, expected, `at t = ${time}: ${got} voxels drawn, map_reveals.csv has ${expected}`);
          assert.equal(await p.locator('#revealed-count').textContent(), `${expected} voxels`);
        }
        // Drawn where map_reveals.csv puts them (the instances' centres, to 0.1 mm).
        const mid = scanTimes[Math.floor(scanTimes.length / 2)];
        await at(mid);
        const centres = await p.evaluate(() => window.morphplanViewer.revealedCentres());
        const key = (c) => c.map((v) => Math.round(v * 1e4)).join(',');
        const want = reveals.filter((x) => x.t <= mid).map((x) => key([x.x, x.y, x.z]));
        assert.deepEqual(centres.map(key), want);
        // And visible: with the true map hidden, across the scan that revealed most voxels (the
        // robot moves under a millimetre) the picture changes.
        const counts = scanTimes.map((t) => (t > 0.01 ? reveals.filter((x) => x.t === t).length : 0));
        const big = scanTimes[counts.indexOf(Math.max(...counts))];
        await p.evaluate(() => window.morphplanViewer.setMapMode('hidden'));
        await at(big - 0.0005);
        await p.waitForTimeout(300);
        const before = await p.locator('#view3d canvas').screenshot();
        await at(big + 0.0005);
        await p.waitForTimeout(300);
        const after = await p.locator('#view3d canvas').screenshot();
        const changed = await changedPixels(p, before, after);
        console.log(`# ${changed} pixels changed by the ${Math.max(...counts)} voxels of the scan at ${big} s`);
        assert.ok(changed > 200, `only ${changed} pixels changed`);
        await p.evaluate(() => window.morphplanViewer.setMapMode('ghost'));
      });
      await t.test('the active committed trajectory changes when the slider crosses a commit time', async () => {
        // Commit times straddled exactly through the page hook, then once through the slider itself.
        for (let k = 1; k < commits.length; k += Math.max(1, Math.floor(commits.length / 8))) {
          const c = commits[k];
          await at(c.t - 0.0005);
          assert.equal((await fly()).active, commits[k - 1].index, `just before commit ${c.index} at ${c.t}`);
          await at(c.t + 0.0005);
          const st = await fly();
          assert.equal(st.active, c.index, `just after commit ${c.index} at ${c.t}`);
          assert.ok(st.activeLabel.startsWith(`commit ${c.index} @`), st.activeLabel);
          assert.equal(await p.locator('#active-commit').textContent(), st.activeLabel);
        }
        const k = commits.findIndex((c, i) => i > 0 && c.t - commits[i - 1].t > 0.05 && i + 1 < commits.length && commits[i + 1].t - c.t > 0.05);
        assert.ok(k > 0, 'no commit with 50 ms either side');
        await p.locator('#time').fill(String(commits[k].t - 0.02));
        const before = await fly();
        await p.locator('#time').fill(String(commits[k].t + 0.02));
        const after = await fly();
        assert.equal(before.active, commits[k - 1].index);
        assert.equal(after.active, commits[k].index);
        assert.ok(after.fadedVertices > before.fadedVertices, 'the replaced trajectory joins the faded ones');
        assert.ok(after.activeTube);
      });
      await t.test('the robot is on the flown path', async () => {
        for (const f of [0.1, 0.5, 0.9]) {
          const row = log[Math.floor(f * (log.length - 1))];
          await at(row.t);
          const st = await fly();
          const d = Math.hypot(st.robot.p[0] - row.x, st.robot.p[1] - row.y, st.robot.p[2] - row.z);
          assert.ok(d < 2e-3, `robot ${d} m off log.csv at t = ${row.t}`);
          assert.ok(Math.abs(st.robot.r - row.r) < 1e-3, `radius ${st.robot.r} vs ${row.r}`);
        }
      });
      await t.test('clicking an event moves the timeline to it', async () => {
        const buttons = p.locator('#event-list button');
        const n = await buttons.count();
        assert.ok(n >= 1, 'no notable event listed');
        const notable = (x) => (typeof x.events === 'string' ? x.events.split(';') : []).filter((e) => e && e !== 'replan' && e !== 'commit');
        const events = log.filter((x) => notable(x).length);
        assert.equal(n, events.reduce((k, x) => k + notable(x).length, 0));
        await at(0);
        const last = buttons.nth(n - 1);
        await last.click();
        const want = Number(await last.getAttribute('data-t'));
        assert.ok(Math.abs((await p.evaluate(() => window.morphplanViewer.time())) - want) < 1e-9);
        assert.ok(Math.abs(want - events[events.length - 1].t) < 1e-9);
        // One mark per event time; the last one is drawn on top of any neighbour it overlaps, so
        // a pointer reaches it (regression: an `unsafe` and its stop at one time hid each other).
        const marks = p.locator('#event-marks .mark');
        assert.equal(await marks.count(), new Set(events.map((x) => x.t)).size);
        await at(0);
        await marks.last().click();
        assert.ok(Math.abs((await p.evaluate(() => window.morphplanViewer.time())) - events[events.length - 1].t) < 1e-9);
      });
      await t.test('the fly.json summary is shown', async () => {
        const cell = (key) => p.locator(`#fly-summary tr[data-key="${key}"] td`).textContent();
        assert.equal(await cell('status'), summary.status);
        assert.equal(await cell('replans'), String(summary.replans));
        assert.equal(await cell('safe_stops'), String(summary.safe_stops));
        assert.equal(await cell('replan_latency_s.p99'), (summary.replan_latency_s.p99 * 1000).toFixed(1));
        assert.equal(await cell('known_fraction'), summary.known_fraction.toFixed(3));
      });
      await t.test('keys of fly.json the page does not know are ignored', async () => {
        // As another helper's `sensed` block would be: objects, arrays, a new scalar.
        const copy = join(work, 'flight_sensed');
        cpSync(dir, copy, { recursive: true });
        writeFileSync(join(copy, 'fly.json'), JSON.stringify({ ...summary, sensed: { tracks: [{ id: 1, err_m: [0.1, 0.2] }], p99: null }, new_scalar_s: 1.5 }));
        const other = view(['--fly', copy, '--scene', scene], 'fly_sensed.html');
        const { page: q, problems: qp } = await openPage(browser, other);
        assert.deepEqual(qp, []);
        assert.equal(await q.locator('#fly-summary tr[data-key="status"] td').textContent(), summary.status);
        await q.close();
      });
      await t.test('a screenshot is written', async () => {
        await at(log[Math.floor(log.length * 0.4)].t);
        await p.waitForTimeout(300);
        await p.screenshot({ path: join(work, 'fly.png'), fullPage: true });
      });
    } finally {
      await browser.close();
    }
  });
}
