import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative } from 'node:path';
import { describe, expect, it } from 'vitest';

const CORE = join(__dirname, '../../src/core');

function files(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const p = join(dir, name);
    return statSync(p).isDirectory() ? files(p) : p.endsWith('.ts') ? [p] : [];
  });
}

/** Strip comments so that a comment mentioning `window` does not count. */
function code(text: string): string {
  return text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
}

describe('src/core stays pure (no three.js, no DOM)', () => {
  const sources = files(CORE);

  it('has source files to check', () => {
    expect(sources.length).toBeGreaterThan(3);
  });

  it.each(sources.map((f) => [relative(CORE, f), f]))('%s imports nothing from three and touches no document/window', (_name, file) => {
    const text = code(readFileSync(file, 'utf8'));
    expect(text).not.toMatch(/from\s+['"]three(\/[^'"]*)?['"]/);
    expect(text).not.toMatch(/import\(\s*['"]three/);
    expect(text).not.toMatch(/\b(document|window|navigator|HTMLElement|requestAnimationFrame)\b/);
    // Only relative imports: the core depends on nothing outside itself.
    for (const m of text.matchAll(/from\s+['"]([^'"]+)['"]/g)) expect(m[1].startsWith('./')).toBe(true);
  });
});
