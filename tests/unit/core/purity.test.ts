import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

// src/core is pure math: no three.js, no DOM. This test reads the sources and enforces it.
const root = join(__dirname, '../../../src/core');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : path.endsWith('.ts') ? [path] : [];
  });
}

function withoutComments(code: string): string {
  return code.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
}

describe('src/core purity', () => {
  const files = sources(root);

  it('has source files to check', () => {
    expect(files.length).toBeGreaterThan(5);
  });

  it.each(files.map((f) => [f.slice(root.length + 1), f]))('%s imports only sibling core modules', (_, file) => {
    const code = withoutComments(readFileSync(file, 'utf8'));
    const specifiers = [...code.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]/g)].map((m) => m[1]);
    const dynamic = [...code.matchAll(/import\s*\(\s*['"]([^'"]+)['"]/g)].map((m) => m[1]);
    for (const spec of [...specifiers, ...dynamic]) expect(spec).toMatch(/^\.\.?\//);
    expect(code).not.toMatch(/['"]three['"/]/);
  });

  it.each(files.map((f) => [f.slice(root.length + 1), f]))('%s never touches document or window', (_, file) => {
    const code = withoutComments(readFileSync(file, 'utf8'));
    expect(code).not.toMatch(/\b(document|window|navigator|requestAnimationFrame|HTMLElement)\b/);
  });
});
