import { readdirSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

// Imports run only downward: core ← render ← ui ← widgets ← app. This test reads every source file and
// checks each relative import against that order (a widget may import core, render, ui and other widget
// modules; render may not import ui; nothing but app imports app).
const src = resolve(__dirname, '../../src');
const RANK: Record<string, number> = { core: 0, render: 1, ui: 2, widgets: 3, app: 4 };

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : /\.(ts|tsx)$/.test(path) ? [path] : [];
  });
}

const layerOf = (file: string) => relative(src, file).split(/[\\/]/)[0];

describe('layering', () => {
  const files = sources(src);
  it('knows every top-level folder of src/', () => {
    for (const f of files) expect(Object.keys(RANK)).toContain(layerOf(f));
  });
  it.each(files.map((f) => [relative(src, f), f]))('%s imports only its own layer or lower ones', (_, file) => {
    const code = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '');
    const specs = [...code.matchAll(/(?:import|export)[^'"]*?from\s*['"]([^'"]+)['"]|import\s*\(\s*['"]([^'"]+)['"]/g)].map((m) => m[1] ?? m[2]);
    const own = RANK[layerOf(file)];
    for (const spec of specs.filter((s) => s.startsWith('.'))) {
      const target = resolve(dirname(file), spec);
      const layer = layerOf(target);
      expect(RANK[layer], `${relative(src, file)} imports ${spec} (${layer})`).toBeLessThanOrEqual(own);
    }
  });
});
