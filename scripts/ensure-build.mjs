// Builds dist/ when it is missing or older than any source it is made from, so `npx playwright test`
// after an edit never tests a stale build (npm test builds first anyway; then this is a no-op).
import { execSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import { join } from 'node:path';

const inputs = ['src', 'public', 'index.html', 'vite.config.ts', 'package-lock.json', 'examples'];

function newest(path) {
  if (!existsSync(path)) return 0;
  const s = statSync(path);
  if (!s.isDirectory()) return s.mtimeMs;
  return readdirSync(path).reduce((m, name) => Math.max(m, newest(join(path, name))), s.mtimeMs);
}

// `--single`: the same for release/inbetween.html (npm run build:single), which tests/e2e/single-file.spec.ts opens.
const single = process.argv.includes('--single');
const output = single ? 'release/inbetween.html' : 'dist/index.html';
const built = existsSync(output) ? statSync(output).mtimeMs : 0;
const source = Math.max(...inputs.map(newest));
if (source > built) {
  console.log(built ? `${output} is older than the sources: rebuilding` : `no ${output}: building`);
  execSync(single ? 'npx vite build --mode single' : 'npx vite build', { stdio: 'inherit' });
}
