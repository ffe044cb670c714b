/**
 * `npx tsx bench/bundle.ts [id,id,…]`: what the embeds are made of. Builds the app in memory (vite.config.ts,
 * nothing written) and prints, in gzip KB (zlib level 9), the entry every page loads and, for each widget
 * asked for (default hermite,ribbon), what its embed loads beyond the entry, by source module and by area
 * (three, katex, app, ui, render, core, widgets …). A module's share of a chunk is estimated from its own
 * gzip size (gzip is not additive; it overstates KaTeX, many small tables). Totals are this in-memory
 * build's; the budgets come from the files on disk (bench/page-budget.ts). `TOP=<n>` lists more modules.
 */
import { gzipSync } from 'node:zlib';
import { build, type Rolldown } from 'vite';

type Chunk = Rolldown.OutputChunk;
const chunks: Chunk[] = [];
await build({
  configFile: 'vite.config.ts',
  logLevel: 'silent',
  build: { write: false },
  plugins: [
    {
      name: 'bench:bundle',
      generateBundle(_options, bundle) {
        for (const c of Object.values(bundle)) if (c.type === 'chunk') chunks.push(c);
      },
    },
  ],
});
const byFile = new Map(chunks.map((c) => [c.fileName, c]));
const gz = (s: string) => gzipSync(s, { level: 9 }).length;
const kb = (n: number) => (n / 1024).toFixed(1);

function closure(file: string, into = new Set<string>()): Set<string> {
  if (into.has(file)) return into;
  into.add(file);
  for (const i of byFile.get(file)!.imports) closure(i, into);
  return into;
}

/** A module id as a short name: three/<file>, katex/<file>, <src folder>/<file>. */
function name(id: string): string {
  const nm = id.replace(/^.*node_modules\//, 'nm/');
  if (nm.startsWith('nm/three/examples')) return `three/examples/${nm.split('/').pop()}`;
  if (nm.startsWith('nm/three/')) return `three/${nm.split('/').pop()}`;
  if (nm.startsWith('nm/katex')) return `katex/${nm.replace('nm/katex/', '')}`;
  const m = /src\/([^/]+)\/(.+)/.exec(id);
  return m ? `${m[1]}/${m[2]}` : nm;
}

function report(files: Set<string>, title: string, top: number): void {
  const share = new Map<string, number>();
  let total = 0;
  for (const f of files) {
    const c = byFile.get(f)!;
    const size = gz(c.code);
    total += size;
    const mods = Object.entries(c.modules).map(([id, m]) => [id, m.code ? gz(m.code) : 0] as const);
    const sum = mods.reduce((s, [, g]) => s + g, 0) || 1;
    for (const [id, g] of mods) share.set(name(id), (share.get(name(id)) ?? 0) + (g * size) / sum);
  }
  const area = new Map<string, number>();
  for (const [k, g] of share) {
    const a = k.startsWith('three/examples') ? 'three/examples' : k.split('/')[0];
    area.set(a, (area.get(a) ?? 0) + g);
  }
  console.log(`\n${title}: ${kb(total)} KB gzip in ${files.size} chunks`);
  console.log(`  by area: ${[...area].sort((a, b) => b[1] - a[1]).filter(([, g]) => g >= 51).map(([k, g]) => `${k} ${kb(g)}`).join(', ')}`);
  for (const [k, g] of [...share].sort((a, b) => b[1] - a[1]).slice(0, top)) console.log(`  ${kb(g).padStart(6)}  ${k}`);
}

const top = Number(process.env.TOP ?? 20);
const main = chunks.find((c) => c.isEntry && c.facadeModuleId?.endsWith('index.html'))!;
const entry = closure(main.fileName);
report(entry, 'entry (every page)', top);
for (const id of (process.argv[2] ?? 'hermite,ribbon').split(',')) {
  const chunk = chunks.find((c) => c.facadeModuleId?.endsWith(`src/widgets/${id}/index.ts`));
  if (!chunk) throw new Error(`no widget chunk for ${id}`);
  const all = closure(chunk.fileName, new Set(entry));
  const extra = new Set([...all].filter((f) => !entry.has(f)));
  const sum = [...all].reduce((s, f) => s + gz(byFile.get(f)!.code), 0);
  report(extra, `${id}: ${kb(sum)} KB in all; beyond the entry`, top);
}
