// Tests of `morphplan view`: bad input (exit 2, naming the file) and the page in a real
// headless Chromium (loads from file:// without console errors, draws a non-blank 3-D view,
// the slider moves the robot, the legend lists every trajectory, a screenshot is written).
//   node tests/viewer/viewer_test.mjs --cli build/bin/morphplan --repo . --work /tmp/v --case browser
// Cases: bad_input, browser, geb079, fly (fly_case.mjs), moving (moving_case.mjs); without --case
// all of them (`npm test` in viewer/).
// A browser case exits 77 (ctest: skipped) when Chromium is absent.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { test } from 'node:test';

import { CHROMIUM, launchBrowser, openPage, pixelStats, changedPixels } from './browser.mjs';
import { flyCase } from './fly_case.mjs';
import { movingCase } from './moving_case.mjs';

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
    await flyCase({ morphplan, view, work, repo, fixtures });
  } else if (opt.case === 'moving') {
    await movingCase({ morphplan, view, work, repo, fixtures, oracle: opt.oracle });
  } else {
    console.error(`unknown case ${opt.case}`);
    process.exit(2);
  }
}
