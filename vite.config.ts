/// <reference types="vitest/config" />
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { defineConfig, type Plugin } from 'vite';
import { typesetAtBuild } from './build/typeset.ts';
import { viteSingleFile } from 'vite-plugin-singlefile';

/**
 * KaTeX's stylesheet offers every font as woff2, woff and ttf; every browser that runs WebGL2 reads woff2,
 * so the single file keeps only that (the other two would triple the file's size).
 */
function katexWoff2Only(): Plugin {
  return {
    name: 'inbetween:katex-woff2-only',
    enforce: 'pre',
    transform(code, id) {
      if (!/katex(\.min)?\.css($|\?)/.test(id)) return null;
      return code.replace(/,\s*url\([^)]*\.woff\)\s*format\(["']woff["']\)/g, '').replace(/,\s*url\([^)]*\.ttf\)\s*format\(["']truetype["']\)/g, '');
    },
  };
}

/**
 * three.js ships the GLSL of every material it has (physical, toon, matcap, points, sprites, shadow maps,
 * backgrounds …) in its renderer, about 15 KB of every embed's gzip. The app draws with MeshBasicMaterial,
 * MeshLambertMaterial, LineBasicMaterial (three's "basic" shaders) and LineMaterial (its own, from three's
 * chunks), so every shader chunk those cannot reach through `#include` is replaced by a line that fails
 * to compile with its name: a material that would need one says so at once (WebGL's compile error in the
 * console, naming this plugin) instead of drawing wrongly. What those four compile is unchanged, byte for byte.
 */
const THREE_SHADERS_KEPT = ['meshbasic_vert', 'meshbasic_frag', 'meshlambert_vert', 'meshlambert_frag'];
/** Chunks three's WebGLProgram pastes in by name (not through #include). */
const THREE_CHUNKS_KEPT = ['tonemapping_pars_fragment', 'colorspace_pars_fragment'];
function threeShaderDiet(): Plugin {
  const includes = (glsl: string) => [...glsl.matchAll(/#include <(\w+)>/g)].map((m) => m[1]);
  return {
    name: 'inbetween:three-shader-diet',
    apply: 'build',
    transform(code, id) {
      if (!/three\/build\/three\.module\.js$/.test(id)) return null;
      const block = /^const ShaderChunk = \{\n([\s\S]*?)\n\};$/m.exec(code);
      if (!block) throw new Error('three-shader-diet: no ShaderChunk in three.module.js (three changed: update vite.config.ts)');
      const varOf = new Map([...block[1].matchAll(/^\t(\w+): ([\w$]+),?$/gm)].map((m) => [m[1], m[2]]));
      const literal = (v: string) => new RegExp(`^(?:var|const) ${v.replace(/\$/g, '\\$')} = ("(?:[^"\\\\]|\\\\.)*");$`, 'm');
      const glslOf = (name: string) => {
        const m = literal(varOf.get(name) ?? '').exec(code);
        return m ? (JSON.parse(m[1]) as string) : '';
      };
      const roots = [...THREE_SHADERS_KEPT, ...THREE_CHUNKS_KEPT];
      const extra = [readFileSync('node_modules/three/examples/jsm/lines/LineMaterial.js', 'utf8'), readFileSync('src/render/swept-mesh.ts', 'utf8')];
      const keep = new Set<string>();
      const stack = [...roots, ...extra.flatMap(includes)];
      while (stack.length) {
        const name = stack.pop()!;
        if (keep.has(name) || !varOf.has(name)) continue;
        keep.add(name);
        stack.push(...includes(glslOf(name)));
      }
      for (const name of roots) if (!keep.has(name)) throw new Error(`three-shader-diet: three has no shader chunk ${name}`);
      let out = code;
      for (const [name, v] of varOf) {
        if (keep.has(name)) continue;
        out = out.replace(literal(v), (line, lit: string) => line.replace(lit, JSON.stringify(`#error ${name} was left out of the build (vite.config.ts, threeShaderDiet)`)));
      }
      return { code: out, map: null };
    },
  };
}

/**
 * Parts of three's renderer the app never uses, which the renderer builds or reaches whatever the page does,
 * about 6 KB of every embed's gzip: the WebXRManager (VR and AR sessions, controllers, depth sensing), the
 * shadow map renderer (no light of the app casts shadows) and the PMREM generator (environment maps; no
 * material has one). The build replaces each with a stand-in that does what the renderer asks of it when the
 * feature is off (never enabled, never presenting, nothing to render) and throws, naming this plugin, when
 * it is asked for the feature itself. Each is found by its declaration's first line and its braces; a
 * three.js without one fails the build (tests/unit/three-stand-ins.test.ts checks them against three).
 */
export const THREE_STAND_INS: ReadonlyArray<readonly [declaration: string, standIn: string]> = [
  [
    'class WebXRManager extends EventDispatcher {',
    `class WebXRManager extends EventDispatcher {
\tconstructor() { super(); this.enabled = false; this.isPresenting = false; this.cameraAutoUpdate = true; }
\tsetAnimationLoop() {}
\tupdateCamera() {}
\tgetCamera() { throw new Error('WebXR was left out of the build (vite.config.ts, threeStandIns)'); }
\tgetEnvironmentBlendMode() { return undefined; }
\thasDepthSensing() { return false; }
\tgetDepthSensingMesh() { return null; }
\tdispose() {}
}`,
  ],
  [
    'function WebGLShadowMap( renderer, objects, capabilities ) {',
    `function WebGLShadowMap() {
\tthis.enabled = false; this.autoUpdate = true; this.needsUpdate = false; this.type = PCFShadowMap;
\tthis.render = function () { if ( this.enabled ) throw new Error('shadow maps were left out of the build (vite.config.ts, threeStandIns)'); };
}`,
  ],
  [
    'class PMREMGenerator {',
    `class PMREMGenerator {
\tconstructor() { throw new Error('environment maps (PMREMGenerator) were left out of the build (vite.config.ts, threeStandIns)'); }
}`,
  ],
];

/** `code` with each declaration of THREE_STAND_INS replaced by its stand-in. */
export function withThreeStandIns(code: string): string {
  let out = code;
  for (const [declaration, standIn] of THREE_STAND_INS) {
    const at = out.indexOf(declaration);
    if (at < 0) throw new Error(`threeStandIns: no "${declaration}" in three.module.js (three changed: update vite.config.ts)`);
    let depth = 0;
    let end = -1;
    for (let i = at + declaration.length - 1; i < out.length && end < 0; i++) {
      if (out[i] === '{') depth++;
      else if (out[i] === '}' && --depth === 0) end = i + 1;
    }
    if (end < 0) throw new Error(`threeStandIns: unbalanced braces after "${declaration}"`);
    out = out.slice(0, at) + standIn + out.slice(end);
  }
  return out;
}
function threeStandIns(): Plugin {
  return {
    name: 'inbetween:three-stand-ins',
    apply: 'build',
    transform(code, id) {
      return /three\/build\/three\.module\.js$/.test(id) ? { code: withThreeStandIns(code), map: null } : null;
    },
  };
}

/** The favicon as a data URL: a file opened from file:// has no public/ folder beside it. */
function inlineFavicon(): Plugin {
  return {
    name: 'inbetween:inline-favicon',
    transformIndexHtml(html) {
      const svg = readFileSync('public/favicon.svg', 'utf8');
      return html.replace('href="./favicon.svg"', `href="data:image/svg+xml,${encodeURIComponent(svg)}"`);
    },
  };
}

// One config for the app (vite) and the unit tests (vitest). `vite build --mode single` (npm run
// build:single) writes release/inbetween.html: the lecture page with every widget, CSS and font inlined.
export default defineConfig(({ mode, command }) => {
  const single = mode === 'single';
  return {
    // KaTeX built from its own TypeScript sources (shipped in the package) rather than its ES5 bundle: the
    // same code, 11 KB less gzip in every page (no transpiled classes and helpers).
    ...(command === 'build'
      ? {
          resolve: { alias: [{ find: /^katex$/, replacement: fileURLToPath(new URL('node_modules/katex/katex.ts', import.meta.url)) }] },
          define: { __VERSION__: JSON.stringify(JSON.parse(readFileSync('node_modules/katex/package.json', 'utf8')).version) },
        }
      : {}),
    // Relative asset paths: the built app works from any folder (a slide deck's subfolder, a USB stick).
    base: './',
    plugins: single ? [typesetAtBuild(), threeShaderDiet(), threeStandIns(), katexWoff2Only(), inlineFavicon(), viteSingleFile({ removeViteModuleLoader: true, outputFileName: 'inbetween.html' })] : [typesetAtBuild(), threeShaderDiet(), threeStandIns()],
    publicDir: single ? false : 'public',
    build: {
      target: 'es2022',
      chunkSizeWarningLimit: 900,
      outDir: single ? 'release' : 'dist',
      // dist/.vite/manifest.json: which chunks each page and widget loads (bench/page-budget.ts reads it).
      manifest: !single,
      // The example deck (examples/deck.html, reveal.js) is built beside the app, so it works from dist/ too.
      rolldownOptions: single ? {} : { input: { main: 'index.html', deck: 'examples/deck.html' } },
    },
    server: { port: 5173, strictPort: false },
    preview: { port: 4173, strictPort: true },
    test: {
      include: ['tests/unit/**/*.test.ts'],
      setupFiles: ['tests/unit/setup.ts'],
      // Says once per run which fast-check seed the properties use (fixed in CI, FC_SEED, or random).
      globalSetup: ['tests/unit/global-setup.ts'],
      environment: 'node',
      // A focused test must never hide the others, locally or in CI.
      allowOnly: false,
    },
  };
});
