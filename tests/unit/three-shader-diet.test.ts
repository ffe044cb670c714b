import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

// The build keeps only the three.js shaders the app's materials reach (vite.config.ts, threeShaderDiet);
// every other one fails to compile. This test reads which of three's built-in materials src/ uses, looks
// up in three's own sources which ShaderLib program each one compiles (WebGLPrograms' shaderIDs,
// ShaderLib's vertexShader / fragmentShader), and checks that the build keeps those programs.
const root = resolve(__dirname, '../..');
const read = (path: string) => readFileSync(join(root, path), 'utf8');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : /\.ts$/.test(path) ? [path] : [];
  });
}

/** three's material class → its ShaderLib key, from WebGLPrograms.js. */
function shaderIds(): Map<string, string> {
  const block = /const shaderIDs = \{([\s\S]*?)\};/.exec(read('node_modules/three/src/renderers/webgl/WebGLPrograms.js'))![1];
  return new Map([...block.matchAll(/(\w+): '(\w+)'/g)].map((m) => [m[1], m[2]]));
}

/** A ShaderLib key → the two ShaderChunk entries it compiles, from ShaderLib.js. */
function programOf(key: string): string[] {
  const lib = read('node_modules/three/src/renderers/shaders/ShaderLib.js');
  const at = lib.search(new RegExp(`^\\t${key}: \\{`, 'm'));
  const body = lib.slice(at, lib.indexOf('\n\t},', at));
  return [...body.matchAll(/(?:vertex|fragment)Shader: ShaderChunk\.(\w+)/g)].map((m) => m[1]);
}

function kept(): string[] {
  const list = /const THREE_SHADERS_KEPT = \[([^\]]*)\]/.exec(read('vite.config.ts'))![1];
  return [...list.matchAll(/'(\w+)'/g)].map((m) => m[1]);
}

describe('the three.js shaders left in the build', () => {
  const ids = shaderIds();
  const code = sources(join(root, 'src')).map((f) => readFileSync(f, 'utf8')).join('\n');
  const used = [...ids.keys()].filter((cls) => new RegExp(`\\b${cls}\\b`).test(code));

  it('finds the materials the app draws with', () => {
    expect(used).toContain('MeshBasicMaterial');
    expect(used).toContain('MeshLambertMaterial');
  });

  it.each(used)('%s compiles a program the build keeps', (cls) => {
    const program = programOf(ids.get(cls)!);
    expect(program).toHaveLength(2);
    for (const chunk of program) expect(kept()).toContain(chunk);
  });
});
