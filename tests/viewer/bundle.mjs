// ctest fixture of the viewer tests: viewer/dist must be built from the current viewer/src, or
// the browser tests would run a stale page. Rebuilds it (npm run build) when a source is newer
// than the bundle and esbuild is installed; fails naming the fix when it cannot.
//   node tests/viewer/bundle.mjs --repo .
import { spawnSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';

const at = process.argv.indexOf('--repo');
const viewer = join(at >= 0 ? process.argv[at + 1] : '.', 'viewer');
const bundle = join(viewer, 'dist', 'viewer.js');
const sources = [join(viewer, 'build.mjs'), join(viewer, 'package-lock.json'),
  ...readdirSync(join(viewer, 'src')).map((f) => join(viewer, 'src', f))];
const newest = Math.max(...sources.map((f) => statSync(f).mtimeMs));
if (existsSync(bundle) && statSync(bundle).mtimeMs >= newest) {
  console.log(`# ${bundle} is up to date`);
  process.exit(0);
}
if (!existsSync(join(viewer, 'node_modules', 'esbuild'))) {
  console.error(`error: ${bundle}: ${existsSync(bundle) ? 'older than viewer/src' : 'not built'}; run: (cd viewer && npm ci && npm run build)`);
  process.exit(1);
}
const r = spawnSync('npm', ['run', 'build'], { cwd: viewer, stdio: 'inherit' });
process.exit(r.status === 0 ? 0 : 1);
