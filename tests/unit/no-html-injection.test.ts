import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join, relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';

// Text from a URL, a deck's message or a text field must never become HTML or code. This test reads every
// source file (comments stripped) and refuses the APIs that turn a string into markup or script; the
// only HTML the app makes from strings is KaTeX's: built by KaTeX in the page (src/ui/tex.ts trusts only
// \htmlData, for the live number cells), or at build time (build/typeset.ts) from the recorded formulas of
// src/widgets/typeset-keys.json, a constant of the bundle that src/ui/tex.ts parses: the one line allowed below.
const ALLOWED: ReadonlyArray<[file: string, line: string]> = [['ui/tex.ts', "holder.innerHTML = typeof entry === 'string' ? entry : entry[0];"]];
const src = resolve(__dirname, '../../src');

function sources(dir: string): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    return statSync(path).isDirectory() ? sources(path) : /\.(ts|tsx|js|mjs)$/.test(path) ? [path] : [];
  });
}

const FORBIDDEN: ReadonlyArray<[string, RegExp]> = [
  ['innerHTML', /\.innerHTML\s*[+]?=/],
  ['outerHTML', /\.outerHTML\s*[+]?=/],
  ['insertAdjacentHTML', /\binsertAdjacentHTML\s*\(/],
  ['document.write', /\bdocument\.write(ln)?\s*\(/],
  ['createContextualFragment', /\bcreateContextualFragment\s*\(/],
  ['DOMParser', /\bnew\s+DOMParser\b/],
  ['eval', /(^|[^.\w])eval\s*\(/],
  ['new Function', /\bnew\s+Function\s*\(/],
  ['string timer', /\bset(Timeout|Interval)\s*\(\s*['"`]/],
  ['javascript: URL', /['"`]javascript:/i],
];

describe('no string becomes HTML or script', () => {
  const files = sources(src);
  it('finds the sources', () => {
    expect(files.length).toBeGreaterThan(50);
  });
  it.each(files.map((f) => [relative(src, f), f]))('%s uses no HTML-from-string or eval API', (_, file) => {
    let code = readFileSync(file, 'utf8').replace(/\/\*[\s\S]*?\*\//g, '').replace(/(^|[^:'"`])\/\/.*$/gm, '$1');
    for (const [where, line] of ALLOWED) {
      if (relative(src, file).replace(/\\/g, '/') !== where) continue;
      expect(code, `${where} no longer has its allowed line: update ALLOWED`).toContain(line);
      code = code.replace(line, '');
    }
    const hits = FORBIDDEN.filter(([, re]) => re.test(code)).map(([name]) => name);
    expect(hits).toEqual([]);
  });
  it('the patterns catch what they are meant to catch', () => {
    const samples = ['el.innerHTML = text', 'x.outerHTML += y', "node.insertAdjacentHTML('beforeend', s)", 'document.write(s)', 'range.createContextualFragment(s)', 'new DOMParser()', 'eval(code)', "new Function('a', s)", "setTimeout('go()', 1)", "a.href = 'javascript:void 0'"];
    for (const [i, [, re]] of FORBIDDEN.entries()) expect(re.test(samples[i])).toBe(true);
    expect(FORBIDDEN.some(([, re]) => re.test('el.textContent = text; model.evaluate(x)'))).toBe(false);
  });
});
