import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { THREE_STAND_INS, withThreeStandIns } from '../../vite.config';

// The build replaces three's WebXRManager, shadow map renderer and PMREM generator with stand-ins
// (vite.config.ts, threeStandIns). This test reads three's renderer for what it asks of each, checks that
// every stand-in answers that, and that src/ never turns one of those features on.
const root = resolve(__dirname, '../..');
const three = readFileSync(join(root, 'node_modules/three/build/three.module.js'), 'utf8');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : /\.ts$/.test(path) ? [path] : [];
  });
}
const standIn = (declaration: string) => THREE_STAND_INS.find(([d]) => d.startsWith(declaration))![1];
/** The members the renderer reads or calls on `name.` (WebGLRenderer's own variable for the part). */
const usedMembers = (name: string) => new Set([...three.matchAll(new RegExp(`\\b${name}\\.(\\w+)`, 'g'))].map((m) => m[1]));

describe("three.js parts the build leaves out", () => {
  it('each declaration is found once and replaced, and the result still declares the class', () => {
    const out = withThreeStandIns(three);
    for (const [declaration, replacement] of THREE_STAND_INS) {
      expect(three.split(declaration).length - 1, declaration).toBe(1);
      expect(out).toContain(replacement);
    }
    expect(out.length).toBeLessThan(three.length - 30_000);
    // The originals' insides are gone (a string only the real classes hold).
    expect(out).not.toContain('XRWebGLBinding');
    expect(out).not.toContain('_distanceMaterial');
    expect(out).not.toContain('_blurMaterial');
  });

  it("the stand-ins have every member the renderer uses", () => {
    // WebXRManager's stand-in is an EventDispatcher still: those four it inherits.
    const inherited = new Set(['addEventListener', 'removeEventListener', 'hasEventListener', 'dispatchEvent']);
    expect(standIn('class WebXRManager')).toContain('extends EventDispatcher');
    for (const m of usedMembers('xr')) if (!inherited.has(m)) expect(standIn('class WebXRManager'), `xr.${m}`).toMatch(new RegExp(`\\b${m}\\b`));
    for (const m of usedMembers('shadowMap')) expect(standIn('function WebGLShadowMap'), `shadowMap.${m}`).toMatch(new RegExp(`\\b${m}\\b`));
  });

  it('src/ uses no XR, no shadows and no environment maps', () => {
    const code = sources(join(root, 'src')).map((f) => readFileSync(f, 'utf8')).join('\n');
    for (const re of [/\.xr\b/, /shadowMap\.enabled\s*=\s*true/, /castShadow\s*=\s*true/, /receiveShadow\s*=\s*true/, /\benvMap\b/, /\.environment\s*=/, /PMREMGenerator/]) {
      expect(code, String(re)).not.toMatch(re);
    }
  });
});
