// Load time of `morphplan view` pages in headless Chromium (SwiftShader): from navigation to
// the first drawn frame, median of N fresh pages; and the page size. For docs/bench_notes.
//   node tests/viewer/load_time.mjs PAGE.html [PAGE.html ...] [--runs N]
import { statSync } from 'node:fs';

import { launchBrowser, openPage } from './browser.mjs';

const args = process.argv.slice(2);
const at = args.indexOf('--runs');
const runs = at >= 0 ? Number(args.splice(at, 2)[1]) : 5;
const browser = await launchBrowser();
try {
  for (const file of args) {
    const times = [];
    for (let i = 0; i < runs; ++i) {
      const t0 = performance.now();
      const { page, problems } = await openPage(browser, file);
      times.push(performance.now() - t0);
      if (problems.length) console.error(`${file}: ${problems.join('; ')}`);
      await page.close();
    }
    times.sort((a, b) => a - b);
    const kib = statSync(file).size / 1024;
    console.log(`${file}: ${kib.toFixed(0)} KiB, load to first frame median ${times[Math.floor(runs / 2)].toFixed(0)} ms (min ${times[0].toFixed(0)}, max ${times[runs - 1].toFixed(0)}, ${runs} runs)`);
  }
} finally {
  await browser.close();
}
