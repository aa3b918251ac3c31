// `npm run bench`: one table, one run, one machine. For each case: output points per second of
// the wasm core (from Node), the native core (cargo bench), a plain TypeScript kernel, the
// @thi.ng/geom-subdiv-curve library (binary 4-point only), a Float64Array copy of the output's
// size (the bandwidth reference) and a fill of that size (the floor of writing it), medians of
// several runs after a warm-up. All but @thi.ng take turns run by run (see timeTogether), the
// native core in a process of its own; the ratios pair the contenders round by round (see
// pairedRatio). Under the table, for each case that missed wasm/copy >= 0.8 (every case with
// BENCH_BREAKDOWN=1), where its time went (see breakdown.ts).

import { execFileSync, spawn } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { createInterface } from 'node:readline';
import { SUBDIV_DLG, subdivide } from '@thi.ng/geom-subdiv-curve';
import { initSync, Scheme } from '../core-rs/pkg/asub.js';
import { breakdown } from './breakdown.js';
import { rowsFromMask, TsRefiner } from './refine-ts.js';
import { median, pairedRatio, RUNS, time, timeTogether, WARM_UP_MS } from './timing.js';

interface Case {
  label: string;
  points: number;
  arity: number;
  dim: number;
  n: number;
  levels: number;
  closed: boolean;
  thing?: boolean;
}

const CASES: Case[] = [
  { label: 'closed 2D, ternary 3-point, L=8', points: 3, arity: 3, dim: 2, n: 1000, levels: 8, closed: true },
  { label: 'closed 3D, ternary 5-point, L=6', points: 5, arity: 3, dim: 3, n: 1000, levels: 6, closed: true },
  { label: 'open 2D, 5-ary 3-point, L=5', points: 3, arity: 5, dim: 2, n: 1000, levels: 5, closed: false },
  {
    label: 'closed 2D, binary 4-point (DLG), L=8',
    points: 4,
    arity: 2,
    dim: 2,
    n: 1000,
    levels: 8,
    closed: true,
    thing: true,
  },
];

// Compiled to .cache/bench/bench/run.js, next to a link .cache/bench/core-rs/pkg.
const root = new URL('../', import.meta.url);
const wasm = initSync({ module: readFileSync(new URL('core-rs/pkg/asub_bg.wasm', root)) });

function polygon(n: number, dim: number): Float64Array {
  const out = new Float64Array(n * dim);
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    for (let d = 0; d < dim; d++) out[i * dim + d] = Math.cos((d + 1) * t) * (1 + 0.1 * Math.sin(7 * t));
  }
  return out;
}

/** The native bench binary (`cargo bench --no-run` builds it and names it). */
function nativeBench(): string {
  const text = execFileSync(
    'cargo',
    ['bench', '-q', '-p', 'asub', '--bench', 'refine', '--no-run', '--message-format=json'],
    {
      encoding: 'utf8',
      stdio: ['ignore', 'pipe', 'inherit'],
    },
  );
  // The bench target's own artifact: cargo also lists the CLI binary it builds for the benches, in
  // an order that depends on what was rebuilt.
  const exe = text
    .split('\n')
    .filter((l) => l.startsWith('{'))
    .map((l) => JSON.parse(l) as { executable?: string | null; target?: { name?: string; kind?: string[] } })
    .filter((m) => m.target?.name === 'refine' && m.target.kind?.includes('bench'))
    .map((m) => m.executable)
    .filter((e): e is string => typeof e === 'string')
    .pop();
  if (!exe) throw new Error('cargo bench --no-run named no executable');
  return exe;
}

/**
 * The native core in one process of its own (`--serve`), started once: each call sends a case
 * and resolves to the seconds of one run of it (the first call of a case warms it up first).
 */
function nativeServer(exe: string): { seconds(c: Case): Promise<number>; close(): void } {
  const child = spawn(exe, ['--serve'], { stdio: ['pipe', 'pipe', 'inherit'] });
  const waiting: ((line: string) => void)[] = [];
  createInterface({ input: child.stdout }).on('line', (line) => waiting.shift()?.(line));
  return {
    seconds(c) {
      const spec = `${c.points},${c.arity},${c.dim},${c.n},${c.levels},${c.closed ? 'closed' : 'open'}`;
      return new Promise((resolve) => {
        waiting.push((line) => resolve((JSON.parse(line) as { seconds: number }).seconds));
        child.stdin.write(`${spec}\n`);
      });
    },
    close: () => child.stdin.end(),
  };
}

const fmt = (x: number) =>
  x >= 1e6 ? `${(x / 1e6).toFixed(1)}M` : x >= 1e3 ? `${(x / 1e3).toFixed(1)}k` : x.toFixed(0);
const ratio = (x: number) => (Number.isFinite(x) ? `${x.toFixed(2)}x` : '-');

console.log(
  `asub refinement benchmark: ${cpus().length} cores (${cpus()[0]?.model ?? 'unknown cpu'}), Node ` +
    `${process.version}, median of ${RUNS} runs after a ${WARM_UP_MS} ms warm-up, contenders taking turns; ` +
    `a ratio is the median of the rounds' ratios`,
);
console.log('building the native benchmark (cargo bench --no-run)...');
const native = nativeServer(nativeBench());

const rows: string[][] = [];
const measured: {
  c: Case;
  outPoints: number;
  wasmRate: number;
  levelRate: number;
  wasmCopyRate: number;
  nativeRate: number;
  tsRate: number;
  thingRate: number;
  copyRate: number;
  /** wasm against the plain TS kernel, the native core and the copy (pairedRatio). */
  ratios: { ts: number; native: number; copy: number; fill: number };
  diff: string;
}[] = [];
const breakdowns: string[] = [];
for (const c of CASES) {
  const scheme = new Scheme(c.points, c.arity);
  scheme.setBudget(1e9);
  const coords = polygon(c.n, c.dim);
  const outPoints = c.closed ? c.n * c.arity ** c.levels : (c.n - 1) * c.arity ** c.levels + 1;
  const wasmOut = scheme.refine(coords, c.dim, c.levels, c.closed);
  // Zero-copy: the result stays in wasm memory and JS reads it through a view (what the app
  // draws from). Read it before the next call can grow (and so detach) wasm memory.
  scheme.refineInWorkspace(coords, c.dim, c.levels, c.closed);
  const view = new Float64Array(wasm.memory.buffer, scheme.workspacePtr(), outPoints * c.dim);
  let viewDiff = 0;
  for (let i = 0; i < wasmOut.length; i++) viewDiff = Math.max(viewDiff, Math.abs(view[i] - wasmOut[i]));
  // The same scheme with every level its own pass (no composite rules), for comparison.
  const oneLevel = new Scheme(c.points, c.arity);
  oneLevel.setBudget(1e9);
  oneLevel.setCompositeLevels(false);
  const levelOut = oneLevel.refine(coords, c.dim, c.levels, c.closed);

  // The TypeScript kernel refines level by level: it must equal the wasm core's level-by-level
  // mode bit for bit, and the composite passes to rounding.
  const ts = new TsRefiner(rowsFromMask(c.arity, scheme.firstIndex(), scheme.weights()), c.points);
  const tsOut = ts.refine(coords, c.dim, c.levels, c.closed);
  let compositeDiff = viewDiff;
  let levelDiff = 0;
  for (let i = 0; i < wasmOut.length; i++) {
    compositeDiff = Math.max(compositeDiff, Math.abs(wasmOut[i] - tsOut[i]));
    levelDiff = Math.max(levelDiff, Math.abs(levelOut[i] - tsOut[i]));
  }

  const src = new Float64Array(outPoints * c.dim).fill(1.5);
  const dst = new Float64Array(outPoints * c.dim);
  const fillDst = new Float64Array(outPoints * c.dim);
  let fills = 0;
  const t = await timeTogether({
    wasm: () => scheme.refineInWorkspace(coords, c.dim, c.levels, c.closed),
    level: () => oneLevel.refineInWorkspace(coords, c.dim, c.levels, c.closed),
    // With one copy into a fresh Float64Array (what `refine` returns).
    wasmCopy: () => scheme.refine(coords, c.dim, c.levels, c.closed),
    ts: () => ts.refine(coords, c.dim, c.levels, c.closed),
    copy: () => dst.set(src),
    // Writing the output's size and nothing else: the floor of any kernel that writes it (the
    // value changes so that no round writes what is already there).
    fill: () => fillDst.fill(++fills),
    native: () => native.seconds(c),
  });
  const [wasmRate, levelRate, wasmCopyRate, tsRate, copyRate, nativeRate] = [
    t.wasm,
    t.level,
    t.wasmCopy,
    t.ts,
    t.copy,
    t.native,
  ].map((x) => outPoints / median(x));
  const ratios = {
    ts: pairedRatio(t.wasm, t.ts),
    native: pairedRatio(t.wasm, t.native),
    copy: pairedRatio(t.wasm, t.copy),
    fill: pairedRatio(t.wasm, t.fill),
  };
  oneLevel.free();
  // A case that misses the copy goal (every case with BENCH_BREAKDOWN=1): where its time goes,
  // measured now (see breakdown.ts).
  if (ratios.copy < 0.8 || process.env.BENCH_BREAKDOWN === '1') {
    breakdowns.push(...(await breakdown(c, scheme, coords)));
  }

  let thingRate = NaN;
  if (c.thing) {
    const pts: number[][] = [];
    for (let i = 0; i < c.n; i++) pts.push(Array.from(coords.subarray(i * c.dim, (i + 1) * c.dim)));
    const kernels = Array.from({ length: c.levels }, () => SUBDIV_DLG);
    // Over 300x slower: taking turns with it would take minutes, and its ratio has the margin.
    thingRate = outPoints / (await time(() => subdivide(pts, kernels, true), 3));
  }

  measured.push({
    c,
    outPoints,
    wasmRate,
    levelRate,
    wasmCopyRate,
    nativeRate,
    tsRate,
    thingRate,
    copyRate,
    ratios,
    diff: `${compositeDiff.toExponential(1)} / ${levelDiff === 0 ? '0' : levelDiff.toExponential(1)}`,
  });
  scheme.free();
}

native.close();
for (const m of measured) {
  const { c, outPoints, wasmRate, levelRate, wasmCopyRate, nativeRate, tsRate, thingRate, copyRate, ratios, diff } = m;
  rows.push([
    c.label,
    fmt(outPoints),
    fmt(wasmRate),
    fmt(levelRate),
    fmt(wasmCopyRate),
    fmt(nativeRate),
    fmt(tsRate),
    c.thing ? fmt(thingRate) : '-',
    fmt(copyRate),
    ratio(ratios.ts),
    ratio(ratios.native),
    ratio(ratios.copy),
    ratio(ratios.fill),
    c.thing ? ratio(wasmRate / thingRate) : '-',
    diff,
  ]);
}

const header = [
  'case',
  'points out',
  'wasm (view) pts/s',
  'wasm 1 level/pass',
  'wasm + copy',
  'native',
  'plain TS',
  '@thi.ng',
  'copy',
  'wasm/TS',
  'wasm/native',
  'wasm/copy',
  'wasm/fill',
  'wasm/thi.ng',
  'max |wasm-TS| (composite / 1 level)',
];
const widths = header.map((h, i) => Math.max(h.length, ...rows.map((r) => r[i].length)));
const line = (cells: string[]) => `| ${cells.map((c, i) => c.padEnd(widths[i])).join(' | ')} |`;
console.log();
console.log(line(header));
console.log(`|${widths.map((w) => '-'.repeat(w + 2)).join('|')}|`);
for (const r of rows) console.log(line(r));

// Issue 15's goal, read off this run: every case at once.
const short = measured.flatMap(({ c, ratios }) => [
  ...(ratios.copy < 0.8 ? [`${c.label}: wasm/copy ${ratio(ratios.copy)}`] : []),
  ...(ratios.native < 0.85 ? [`${c.label}: wasm/native ${ratio(ratios.native)}`] : []),
]);
console.log(
  `goal (every case wasm/copy >= 0.80x and wasm/native >= 0.85x in one run): ` +
    (short.length === 0 ? 'met in this run' : `not met in this run (${short.join('; ')})`),
);
for (const line of breakdowns) console.log(line);

// Mask generation at a large arity. The constructor makes nothing yet (a Scheme makes its mask
// at first use, so that a page can make it a task at a time): ask for it.
const maskSeconds = await time(() => {
  const scheme = new Scheme(5, 101);
  scheme.coefficientCount();
  scheme.free();
});
console.log(`\nmask generation, N = 5, a = 101 (exact rationals, wasm): ${(maskSeconds * 1e3).toFixed(2)} ms`);

// Smoothness analysis (certified Hölder bounds, Sobolev exponent), one scheme at a time in wasm,
// and the whole README table natively.
const analysed: string[] = [];
for (const [points, arity] of [
  [3, 3],
  [5, 3],
  [4, 2],
  [6, 2],
  [5, 25],
  [6, 12],
]) {
  const seconds = await time(() => {
    const s = new Scheme(points, arity);
    s.analyze();
    s.free();
  }, 3);
  analysed.push(`N=${points} a=${arity}: ${(seconds * 1e3).toFixed(1)} ms`);
}
console.log(`smoothness analysis in wasm: ${analysed.join(', ')}`);
const t0 = performance.now();
// Compiled to .cache/bench/bench/: the repository is three folders up.
execFileSync(new URL('../../../target/release/asub', import.meta.url).pathname, ['table'], { stdio: 'ignore' });
console.log(
  `smoothness table (48 schemes, native CLI \`asub table\`): ${((performance.now() - t0) / 1000).toFixed(2)} s`,
);

// Memory: 1,000 refinements in a row must leave wasm memory and the JS heap flat.
const scheme = new Scheme(3, 3);
const coords = polygon(1000, 2);
const wasmBefore = wasm.memory.buffer.byteLength;
globalThis.gc?.();
const heapBefore = process.memoryUsage().heapUsed;
for (let i = 0; i < 1000; i++) scheme.refine(coords, 2, 3, true);
globalThis.gc?.();
const heapAfter = process.memoryUsage().heapUsed;
console.log(
  `memory over 1000 refinements (27k points each): wasm ${(wasmBefore / 2 ** 20).toFixed(1)} -> ` +
    `${(wasm.memory.buffer.byteLength / 2 ** 20).toFixed(1)} MiB, JS heap ${(heapBefore / 2 ** 20).toFixed(1)} ` +
    `-> ${(heapAfter / 2 ** 20).toFixed(1)} MiB`,
);
scheme.free();
