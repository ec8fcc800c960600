// The `viewer_moving` case of viewer_test.mjs: moving obstacles drawn at slider time t against the
// C++ motion model (the `viewer_obstacle_positions` oracle, tests/viewer/obstacle_positions.cpp).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { existsSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';

import { changedPixels, launchBrowser, openPage } from './browser.mjs';

/** The C++ model's centres (name@t -> [x, y, z]) of the scene's obstacles at `times`. */
function modelCentres(oracle, scene, times) {
  const r = spawnSync(oracle, [scene, ...times.map(String)], { encoding: 'utf8' });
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
async function compareDrawn(p, oracle, scene, times) {
  const model = modelCentres(oracle, scene, times);
  let worst = 0;
  let first = null;
  const moved = new Set();
  for (const t of times) {
    await p.evaluate((x) => window.morphplanViewer.setTime(x), t);
    const drawn = await p.evaluate(() => window.morphplanViewer.obstacles());
    assert.deepEqual(drawn.map((o) => o.name), ['drifter', 'shuttle', 'bouncer']);
    first = first || drawn;
    for (const [i, o] of drawn.entries()) {
      const want = model[`${o.name}@${t}`];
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
export async function movingCase({ morphplan, view, work, repo, fixtures, oracle }) {
  assert.ok(existsSync(oracle), `${oracle}: not built (target viewer_obstacle_positions)`);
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
      const { worst, moved } = await compareDrawn(p, oracle, scene, times);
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
      const want = modelCentres(oracle, scene, [4.44]);
      for (const o of await p.evaluate(() => window.morphplanViewer.obstacles()))
        assert.ok(Math.hypot(...o.p.map((v, k) => v - want[`${o.name}@4.44`][k])) < 1e-3, o.name);
      await p.screenshot({ path: join(work, 'moving.png'), fullPage: true });
      for (const [kind, file] of others)
        await t.test(`and on the ${kind} page of the scene`, async () => {
          const { page: q, problems: qp } = await openPage(browser, file);
          assert.deepEqual(qp, []);
          const d = await q.evaluate(() => window.morphplanViewer.duration);
          const r = await compareDrawn(q, oracle, scene, times.filter((x) => x <= d).concat([d]));
          console.log(`# ${kind} page (${d.toFixed(2)} s): worst ${(r.worst * 1000).toFixed(3)} mm`);
          assert.ok(r.moved.size >= 1);
          await q.close();
        });
    } finally {
      await browser.close();
    }
  });
}
