// Tests of `morphplan view`: bad input (exit 2, naming the file) and the page in a real
// headless Chromium (loads from file:// without console errors, draws a non-blank 3-D view,
// the slider moves the robot, the legend lists every trajectory, a screenshot is written).
//   node tests/viewer/viewer_test.mjs --cli build/bin/morphplan --repo . --work /tmp/v --case browser
// Cases: bad_input, browser, geb079; without --case all of them (`npm test` in viewer/).
// A browser case exits 77 (ctest: skipped) when Chromium is absent.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { cpSync, existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test } from 'node:test';

import { CHROMIUM, launchBrowser, openPage, pixelStats, changedPixels } from './browser.mjs';

const CASES = ['bad_input', 'browser', 'geb079', 'fly', 'moving'];

function args() {
  const here = dirname(fileURLToPath(import.meta.url));
  const out = {};
  const argv = process.argv.slice(2);
  for (let i = 0; i < argv.length; i += 2) out[argv[i].replace(/^--/, '')] = argv[i + 1];
  out.repo = out.repo || join(here, '..', '..');
  out.cli = out.cli || process.env.MORPHPLAN_CLI || join(out.repo, 'build', 'bin', 'morphplan');
  out.work = out.work || join(tmpdir(), 'morphplan-viewer-test');
  // The C++ motion model's obstacle positions (tests/viewer/obstacle_positions.cpp).
  out.oracle = out.oracle || join(dirname(out.cli), '..', 'tests', 'viewer', 'viewer_obstacle_positions');
  if (!out.case) {
    // `npm test`: every case in turn, each in its own process (as ctest runs them).
    let failed = 0;
    for (const c of CASES) {
      const extra = out.oracle ? ['--oracle', out.oracle] : [];
      const r = spawnSync(process.execPath, [fileURLToPath(import.meta.url), '--cli', out.cli, '--repo', out.repo,
        '--work', join(out.work, c), '--case', c, ...extra], { stdio: 'inherit' });
      if (r.status !== 0 && r.status !== 77) failed += 1;
    }
    process.exit(failed ? 1 : 0);
  }
  if (!existsSync(out.cli)) {
    console.error(`error: ${out.cli}: morphplan not built (pass --cli BIN or set MORPHPLAN_CLI)`);
    process.exit(2);
  }
  return out;
}

const opt = args();
const repo = resolve(opt.repo);
const work = resolve(opt.work);
mkdirSync(work, { recursive: true });
const fixtures = join(repo, 'tests/viewer/fixtures');

function morphplan(argv, env = {}) {
  const r = spawnSync(opt.cli, argv, { encoding: 'utf8', env: { ...process.env, ...env }, timeout: 240000 });
  return { code: r.status, stdout: r.stdout || '', stderr: r.stderr || '' };
}

/** Runs `morphplan view`, asserting success; returns the page path. */
function view(argv, name) {
  const out = join(work, name);
  const r = morphplan(['view', ...argv, '--out', out]);
  assert.equal(r.code, 0, `morphplan view failed (${r.code}): ${r.stderr}`);
  assert.ok(existsSync(out), `${out} not written`);
  return out;
}

/** A tracking log in the column layout of `morphplan track`, from a plan's samples: the
 *  "actual" path is the reference shifted by a known offset, so the error is known. */
function writeLog(planPath, path, offsets) {
  const plan = JSON.parse(readFileSync(planPath, 'utf8'));
  const s = plan.trajectory.samples;
  const rows = ['t,controller,p_ref_x,p_ref_y,p_ref_z,p_x,p_y,p_z,r_ref,r'];
  for (const [name, d] of Object.entries(offsets))
    s.t.forEach((t, i) => {
      const p = s.p[i];
      rows.push([t, name, ...p, p[0] + d, p[1], p[2] - d, s.r[i], s.r[i]].join(','));
    });
  writeFileSync(path, `${rows.join('\n')}\n`);
}

/** Tracking logs of two controllers along a plan: real `morphplan track` outputs when that
 *  works, else one log made by writeLog. */
function tracked(planPath) {
  if (hasCommand('track')) {
    const logs = [];
    for (const controller of ['nmpc', 'nmpc_enhanced']) {
      const out = join(work, `track_${controller}.csv`);
      const r = morphplan(['track', '--trajectory', planPath, '--controller', controller, '--out', out]);
      if (r.code === 0 && existsSync(out)) logs.push(out);
      else console.log(`# track --controller ${controller} failed (${r.code}): ${r.stderr.trim().split('\n').pop()}`);
    }
    if (logs.length === 2) {
      console.log('# viewing real tracking logs');
      return logs;
    }
  }
  const log = join(work, 'track.csv');
  writeLog(planPath, log, { nmpc: 0.05, nmpc_enhanced: 0.02 });
  return [log];
}

const hasCommand = (name) => {
  const r = morphplan(['--help']);
  return r.code === 0 && new RegExp(`^\\s+${name}\\b`, 'm').test(r.stdout);
};

/** Plans `modes` on `scene` with the real planner; null unless both succeed. */
function planBoth(scene, dir, modes) {
  const plans = [];
  for (const mode of modes) {
    const out = join(dir, `${mode}.json`);
    const r = morphplan(['plan', '--scene', scene, '--pipeline', join(repo, `configs/pipelines/${mode}.yaml`), '--seed', '1', '--out', out]);
    if (r.code !== 0 || !existsSync(out)) {
      console.log(`# plan ${mode} on ${scene}: exit ${r.code}`);
      return null;
    }
    plans.push(out);
  }
  return plans;
}

/** Plans to view, in order of preference: real `plan` outputs (shape_adaptive and max_size) on
 *  the generated narrow-gap scene, real outputs on the fixture scene, the fixture plans. */
function plansToView() {
  const modes = ['shape_adaptive', 'max_size'];
  if (hasCommand('plan') && modes.every((m) => existsSync(join(repo, `configs/pipelines/${m}.yaml`)))) {
    const dir = join(work, 'real');
    mkdirSync(dir, { recursive: true });
    const gen = morphplan(['scene', 'generate', '--preset', 'narrow_gaps', '--seed', '1', '--out', dir]);
    const generated = join(dir, 'narrow_gaps.yaml');
    if (gen.code === 0 && existsSync(generated)) {
      const plans = planBoth(generated, dir, modes);
      if (plans) {
        console.log('# viewing real planner outputs on the narrow_gaps scene');
        return { scene: generated, plans };
      }
    }
    const fixtureScene = join(fixtures, 'viewer_gaps.yaml');
    const plans = planBoth(fixtureScene, dir, modes);
    if (plans) {
      console.log('# viewing real planner outputs on the fixture scene');
      return { scene: fixtureScene, plans };
    }
  }
  console.log('# viewing the fixture plans');
  return {
    scene: join(fixtures, 'viewer_gaps.yaml'),
    plans: [join(fixtures, 'plan_adaptive.json'), join(fixtures, 'plan_max_size.json')],
  };
}

if (opt.case === 'bad_input') {
  const scene = join(fixtures, 'viewer_gaps.yaml');
  const plan = join(fixtures, 'plan_adaptive.json');
  const expectInputError = (r, file) => {
    assert.equal(r.code, 2, `expected exit 2, got ${r.code}: ${r.stderr}`);
    const line = r.stderr.trim().split('\n').pop();
    assert.match(line, /^error: /);
    assert.ok(line.includes(file), `message should name ${file}: ${line}`);
  };

  test('a missing plan file is an error naming it', () => {
    const missing = join(work, 'no_such_plan.json');
    expectInputError(morphplan(['view', missing, '--scene', scene, '--out', join(work, 'x.html')]), missing);
    assert.ok(!existsSync(join(work, 'x.html')));
  });

  test('a malformed plan JSON is an error naming it', () => {
    const bad = join(work, 'malformed.json');
    writeFileSync(bad, '{"status": "success", "pipeline": {');
    expectInputError(morphplan(['view', bad, '--scene', scene, '--out', join(work, 'x.html')]), bad);
    const wrong = join(work, 'wrong_type.json');
    const p = JSON.parse(readFileSync(plan, 'utf8'));
    p.trajectory.pieces[0].coefficients = 'none';
    writeFileSync(wrong, JSON.stringify(p));
    expectInputError(morphplan(['view', wrong, '--scene', scene, '--out', join(work, 'x.html')]), wrong);
  });

  test('a plan from another scene than the map given is an error naming the plan', () => {
    const other = join(work, 'other_scene.json');
    const p = JSON.parse(readFileSync(plan, 'utf8'));
    p.scene = { path: 'elsewhere.yaml', name: 'elsewhere', bounds: { min: [0, 0, 0], max: [40, 10, 4] } };
    writeFileSync(other, JSON.stringify(p));
    expectInputError(morphplan(['view', plan, other, '--scene', scene, '--out', join(work, 'x.html')]), other);
    // Same name, other bounds: still another scene.
    p.scene = { path: 'viewer_gaps.yaml', name: 'viewer_gaps', bounds: { min: [0, -2, 0], max: [9, 2.5, 4] } };
    writeFileSync(other, JSON.stringify(p));
    expectInputError(morphplan(['view', other, '--scene', scene, '--out', join(work, 'x.html')]), other);
  });

  test('a missing or malformed scene is an error naming it', () => {
    const missing = join(work, 'no_such_scene.yaml');
    expectInputError(morphplan(['view', plan, '--scene', missing, '--out', join(work, 'x.html')]), missing);
    const bad = join(work, 'bad_scene.yaml');
    writeFileSync(bad, 'name: [unclosed\n');
    expectInputError(morphplan(['view', plan, '--scene', bad, '--out', join(work, 'x.html')]), bad);
  });

  test('a tracking log without position columns is an error naming it', () => {
    const log = join(work, 'bad_log.csv');
    writeFileSync(log, 't,controller,thrust_1\n0,nmpc,1.0\n');
    expectInputError(morphplan(['view', plan, '--scene', scene, '--log', log, '--out', join(work, 'x.html')]), log);
    const text = join(work, 'text_log.csv');
    writeFileSync(text, 't,ref_x,ref_y,ref_z,x,y,z\n0,1,2,3,1,2,abc\n');
    expectInputError(morphplan(['view', plan, '--scene', scene, '--log', text, '--out', join(work, 'x.html')]), text);
  });

  test('a fly folder without fly.json (or no folder) is an error naming it', () => {
    const folder = join(work, 'not_a_flight');
    mkdirSync(folder, { recursive: true });
    writeFileSync(join(folder, 'log.csv'), 't\n');
    const r = morphplan(['view', '--fly', folder, '--scene', scene, '--out', join(work, 'x.html')]);
    expectInputError(r, join(folder, 'fly.json'));
    assert.equal(r.stderr.trim().split('\n').length, 1, r.stderr);
    assert.ok(!existsSync(join(work, 'x.html')));
    const missing = join(work, 'no_such_flight');
    expectInputError(morphplan(['view', '--fly', missing, '--scene', scene, '--out', join(work, 'x.html')]), missing);
    writeFileSync(join(folder, 'fly.json'), '[1, 2]');
    expectInputError(morphplan(['view', '--fly', folder, '--scene', scene, '--out', join(work, 'x.html')]), join(folder, 'fly.json'));
    expectInputError(morphplan(['view', plan, '--fly', folder, '--scene', scene, '--out', join(work, 'x.html')]), '--fly');
  });

  test('an unbuilt viewer bundle says how to build it', () => {
    const empty = join(work, 'empty_dist');
    mkdirSync(empty, { recursive: true });
    const r = morphplan(['view', plan, '--scene', scene, '--out', join(work, 'x.html')], { MORPHPLAN_VIEWER_DIST: empty });
    assert.equal(r.code, 2);
    assert.equal(
      r.stderr.trim().split('\n').pop(),
      'error: viewer/dist/viewer.js: not built; run: (cd viewer && npm ci && npm run build)',
    );
  });
} else {
  if (!existsSync(CHROMIUM)) {
    console.log(`SKIP: ${CHROMIUM} not found (apt-get install -y chromium); the viewer browser tests need it`);
    process.exit(77);
  }
  try {
    createRequire(join(repo, 'viewer/package.json')).resolve('playwright-core');
  } catch {
    console.error('error: playwright-core is not installed: run (cd viewer && npm ci && npm run build)');
    process.exit(1);
  }

  if (opt.case === 'browser') {
    const { scene, plans } = plansToView();
    const logs = tracked(plans[0]);
    // A third plan: the first one carrying the paper's payload box (post-grasp), same pipeline.
    const withPayload = join(work, 'with_payload.json');
    const first = JSON.parse(readFileSync(plans[0], 'utf8'));
    first.payload = { shape: 'box', size: [0.2, 0.2, 0.4], mass: 0.16, offset: [0, 0, -0.1] };
    writeFileSync(withPayload, JSON.stringify(first));
    plans.push(withPayload);
    const page = view([...plans, '--scene', scene, ...logs.flatMap((l) => ['--log', l])], 'view.html');
    const labels = plans.map((p) => JSON.parse(readFileSync(p, 'utf8')).radius_mode);

    test('the page works in headless Chromium', async (t) => {
      const browser = await launchBrowser();
      try {
        const { page: p, problems } = await openPage(browser, page);
        await t.test('loads from file:// with no console errors', () => {
          assert.deepEqual(problems, []);
        });
        await t.test('the 3-D view is not blank', async () => {
          const stats = await pixelStats(p);
          console.log(`# canvas grey stddev ${stats.stddev.toFixed(1)}, non-background ${(stats.foreground * 100).toFixed(1)}%`);
          assert.ok(stats.stddev > 12, `canvas looks blank: stddev ${stats.stddev}`);
          assert.ok(stats.foreground > 0.03, `too few drawn pixels: ${stats.foreground}`);
        });
        await t.test('every trajectory has a drawable tube', async () => {
          // Regression: a plan starting at rest repeats its first position; through coincident
          // points the tube's frames collapsed to zero width and it vanished without an error.
          const tubes = await p.evaluate(() => window.morphplanViewer.tubes());
          assert.equal(tubes.length, plans.length);
          tubes.forEach((tube, i) => {
            assert.ok(tube.tube && tube.finite, `plan ${i}: ${JSON.stringify(tube)}`);
            assert.ok(tube.ring > 0.9 && tube.ring < 1.1, `plan ${i}: ring diameter ratio ${tube.ring}`);
          });
        });
        await t.test('the legend lists every trajectory', async () => {
          const legend = await p.evaluate(() => window.morphplanViewer.legend());
          assert.equal(legend.length, plans.length);
          labels.forEach((label, i) => assert.ok(legend[i].includes(label), `legend '${legend[i]}' lacks '${label}'`));
          assert.equal(new Set(legend).size, legend.length, `legend names repeat: ${legend}`);
          assert.ok(legend[2].includes('with_payload.json'), legend[2]);
          const logs = await p.locator('#legend li.log').allTextContents();
          assert.equal(logs.length, 2);
        });
        await t.test('each robot is drawn, with the payload box only where the plan has one', async () => {
          const robots = await p.evaluate(() => window.morphplanViewer.robots());
          assert.deepEqual(robots, [
            { robot: true, payload: false },
            { robot: true, payload: false },
            { robot: true, payload: true },
          ]);
        });
        await t.test('moving the slider moves the robot', async () => {
          await p.evaluate(() => window.morphplanViewer.setView('top'));
          await p.waitForTimeout(300);
          const before = await p.locator('#view3d canvas').screenshot();
          const duration = await p.evaluate(() => window.morphplanViewer.duration);
          await p.locator('#time').fill(String(duration * 0.45));
          await p.waitForTimeout(300);
          const after = await p.locator('#view3d canvas').screenshot();
          const time = await p.evaluate(() => window.morphplanViewer.time());
          assert.ok(Math.abs(time - duration * 0.45) < 0.02, `timeline at ${time}`);
          // The readout shows the time it moved to (to its own precision, not a fixed format).
          const shown = /t = ([0-9.]+)/.exec(await p.locator('#readout').textContent());
          assert.ok(shown && Math.abs(Number(shown[1]) - duration * 0.45) < 0.06, `readout ${shown && shown[0]}`);
          const changed = await changedPixels(p, before, after);
          console.log(`# ${changed} pixels changed`);
          assert.ok(changed > 100, `only ${changed} pixels changed`);
          // Back at the start the picture is the first one again: what moved was the robot.
          await p.locator('#time').fill('0');
          await p.waitForTimeout(300);
          const again = await p.locator('#view3d canvas').screenshot();
          assert.ok((await changedPixels(p, before, again)) < changed / 10);
        });
        await t.test('metrics and charts are shown', async () => {
          assert.ok((await p.locator('#metrics-table tbody tr').count()) >= 5);
          assert.ok((await p.locator('.chart-card').count()) >= 5);
          assert.equal(await p.locator('#tracking-table tbody tr').count(), 2);
        });
        await t.test('a screenshot is written', async () => {
          await p.evaluate(() => window.morphplanViewer.setView('fit'));
          await p.locator('#time').fill(String((await p.evaluate(() => window.morphplanViewer.duration)) * 0.3));
          await p.waitForTimeout(300);
          const shot = join(work, 'viewer.png');
          await p.screenshot({ path: shot, fullPage: true });
          assert.ok(readFileSync(shot).length > 20000);
          console.log(`# screenshot: ${shot}`);
        });
      } finally {
        await browser.close();
      }
    });
  } else if (opt.case === 'geb079') {
    const map = join(repo, 'configs/maps/geb079.bt');
    const page = view(['--scene', map], 'geb079.html');

    test('the 144k-leaf geb079 map draws as one instanced mesh', async () => {
      const html = readFileSync(page, 'utf8');
      const data = JSON.parse(
        html.slice(html.indexOf('>', html.indexOf('id="morphplan-data"')) + 1, html.indexOf('</script>', html.indexOf('id="morphplan-data"'))),
      );
      const m = data.scene.map;
      console.log(`# ${m.occupied_leaves} leaves -> ${m.box_count} boxes (cell ${m.cell} m), page ${(html.length / 1048576).toFixed(1)} MiB`);
      assert.ok(m.occupied_leaves > 140000);
      assert.ok(m.box_count <= 60000 && m.box_count > 1000);
      assert.equal(m.cell, 0.08, 'the full-resolution map fits the box budget');
      const browser = await launchBrowser();
      try {
        const { page: p, problems } = await openPage(browser, page);
        assert.deepEqual(problems, []);
        const stats = await pixelStats(p);
        console.log(`# canvas grey stddev ${stats.stddev.toFixed(1)}`);
        assert.ok(stats.stddev > 12);
        const meshes = await p.evaluate(() => window.morphplanViewer.mapInstances());
        assert.equal(meshes, m.box_count);
        await p.screenshot({ path: join(work, 'geb079.png') });
      } finally {
        await browser.close();
      }
    });
  } else if (opt.case === 'fly') {
    await flyCase();
  } else if (opt.case === 'moving') {
    await movingCase();
  } else {
    console.error(`unknown case ${opt.case}`);
    process.exit(2);
  }
}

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
async function flyCase() {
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
        await at(0);
        await p.locator('#event-marks .mark').first().click();
        assert.ok(Math.abs((await p.evaluate(() => window.morphplanViewer.time())) - events[0].t) < 1e-9);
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

/** The C++ model's centres (name@t -> [x, y, z]) of the scene's obstacles at `times`. */
function modelCentres(scene, times) {
  const r = spawnSync(opt.oracle, [scene, ...times.map(String)], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  const out = {};
  for (const line of r.stdout.trim().split('\n')) {
    const [name, t, ...c] = line.split(' ');
    out[`${name}@${Number(t)}`] = c.map(Number);
  }
  return out;
}

/** Sets each time on the page and compares every drawn centre with the model; returns the worst
 *  distance and the names of the obstacles that moved over the times. */
async function compareDrawn(p, scene, times) {
  const oracle = modelCentres(scene, times);
  let worst = 0;
  let first = null;
  const moved = new Set();
  for (const t of times) {
    await p.evaluate((x) => window.morphplanViewer.setTime(x), t);
    const drawn = await p.evaluate(() => window.morphplanViewer.obstacles());
    assert.deepEqual(drawn.map((o) => o.name), ['drifter', 'shuttle', 'bouncer']);
    first = first || drawn;
    for (const [i, o] of drawn.entries()) {
      const want = oracle[`${o.name}@${t}`];
      const d = Math.hypot(...o.p.map((v, k) => v - want[k]));
      worst = Math.max(worst, d);
      assert.ok(d < 1e-3, `${o.name} at t = ${t}: drawn ${o.p}, model ${want} (${d} m)`);
      if (Math.hypot(...o.p.map((v, k) => v - first[i].p[k])) > 0.1) moved.add(o.name);
    }
  }
  return { worst, moved };
}

/** Moving obstacles of every motion law: the drawn centre at time t against the C++ model, on a
 *  scene-only page, a plan page and a fly page of the same scene. */
async function movingCase() {
  assert.ok(existsSync(opt.oracle), `${opt.oracle}: not built (target viewer_obstacle_positions)`);
  const scene = join(fixtures, 'moving.yaml');
  const page = view(['--scene', scene], 'moving.html');
  // Waypoint times, times near bounces and arbitrary ones (a fixed pseudo-random sequence).
  const times = [0, 0.25, 0.5, 1.1, 2.3, 2.31, 3.1, 4.0, 6.7, 8.0, 9.99];
  let x = 12345;
  for (let i = 0; i < 25; ++i) {
    x = (x * 1103515245 + 12345) % 2147483648;
    times.push(Math.round((x / 2147483648) * 10 * 1e4) / 1e4);
  }
  const others = [];
  const planFile = join(work, 'moving_plan.json');
  const planned = morphplan(['plan', '--scene', scene, '--pipeline', join(repo, 'configs/pipelines/shape_adaptive.yaml'), '--seed', '1', '--out', planFile]);
  if (planned.code === 0) others.push(['plan', view([planFile, '--scene', scene], 'moving_plan.html')]);
  else console.log(`# plan on ${scene}: exit ${planned.code}; no plan page`);
  const flight = join(work, 'moving_flight');
  const flown = morphplan(['fly', '--scene', scene, '--pipeline', join(repo, 'configs/pipelines/shape_adaptive.yaml'),
    '--controller', 'geometric', '--sensor', join(repo, 'configs/sensors/depth_camera.yaml'), '--horizon', '6',
    '--max-time', '3', '--seed', '1', '--out', flight]);
  assert.ok(existsSync(join(flight, 'fly.json')), `fly exit ${flown.code}: ${flown.stderr}`);
  others.push(['fly', view(['--fly', flight, '--scene', scene], 'moving_fly.html')]);

  test('moving obstacles are drawn where the C++ motion model puts them', async (t) => {
    const browser = await launchBrowser();
    try {
      const { page: p, problems } = await openPage(browser, page);
      assert.deepEqual(problems, []);
      const duration = await p.evaluate(() => window.morphplanViewer.duration);
      assert.ok(duration >= 9.99, `page duration ${duration}`);
      const { worst, moved } = await compareDrawn(p, scene, times);
      console.log(`# worst drawn-vs-model distance ${(worst * 1000).toFixed(3)} mm over ${times.length} times`);
      assert.equal(moved.size, 3, `not every obstacle moved: ${[...moved]}`);
      // Through the slider too, and the picture changes with the obstacles.
      await p.evaluate(() => window.morphplanViewer.setView('top'));
      await p.locator('#time').fill('0');
      await p.waitForTimeout(300);
      const before = await p.locator('#view3d canvas').screenshot();
      await p.locator('#time').fill('4.44');
      await p.waitForTimeout(300);
      const after = await p.locator('#view3d canvas').screenshot();
      assert.ok((await changedPixels(p, before, after)) > 100);
      const want = modelCentres(scene, [4.44]);
      for (const o of await p.evaluate(() => window.morphplanViewer.obstacles()))
        assert.ok(Math.hypot(...o.p.map((v, k) => v - want[`${o.name}@4.44`][k])) < 1e-3, o.name);
      await p.screenshot({ path: join(work, 'moving.png'), fullPage: true });
      for (const [kind, file] of others)
        await t.test(`and on the ${kind} page of the scene`, async () => {
          const { page: q, problems: qp } = await openPage(browser, file);
          assert.deepEqual(qp, []);
          const d = await q.evaluate(() => window.morphplanViewer.duration);
          const r = await compareDrawn(q, scene, times.filter((x) => x <= d).concat([d]));
          console.log(`# ${kind} page (${d.toFixed(2)} s): worst ${(r.worst * 1000).toFixed(3)} mm`);
          assert.ok(r.moved.size >= 1);
          await q.close();
        });
    } finally {
      await browser.close();
    }
  });
}
