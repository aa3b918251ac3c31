// The library's approximating masks against @thi.ng/geom-subdiv-curve: Chaikin's corner cutting and
// the cubic B-spline, closed 2D, 1000 points refined 8 times. Output points per second of the wasm
// core's UserMask (composite passes, result read in place), the plain TypeScript kernel and
// @thi.ng's SUBDIV_CHAIKIN / SUBDIV_CUBIC, medians after a timed warm-up, contenders taking turns
// (bench/timing.ts). The outputs are checked equal to rounding (@thi.ng's closed polygon starts at
// another index: the comparison finds the cyclic shift). A script: it prints figures and asserts nothing about speed.

import { readFileSync } from 'node:fs';
import { SUBDIV_CHAIKIN, SUBDIV_CUBIC, subdivide } from '@thi.ng/geom-subdiv-curve';
import { initSync, UserMask } from '../core-rs/pkg/asub.js';
import { rowsFromMask, TsRefiner } from './refine-ts.js';
import { median, RUNS, timeTogether } from './timing.js';

const N = 1000;
const LEVELS = 8;
const root = new URL('../', import.meta.url);
const wasm = initSync({ module: readFileSync(new URL('core-rs/pkg/asub_bg.wasm', root)) });

const CASES = [
  { label: 'closed 2D, Chaikin, L=8', coefficients: ['1/4', '3/4', '3/4', '1/4'], first: -1, kernel: SUBDIV_CHAIKIN },
  {
    label: 'closed 2D, cubic B-spline, L=8',
    coefficients: ['1/8', '1/2', '3/4', '1/2', '1/8'],
    first: -2,
    kernel: SUBDIV_CUBIC,
  },
];

function polygon(n: number): Float64Array {
  const out = new Float64Array(2 * n);
  for (let i = 0; i < n; i++) {
    const t = (2 * Math.PI * i) / n;
    out[2 * i] = Math.cos(t) * (1 + 0.1 * Math.sin(7 * t));
    out[2 * i + 1] = Math.cos(2 * t) * (1 + 0.1 * Math.sin(7 * t));
  }
  return out;
}

/** Largest coordinate difference of two closed polygons, at the cyclic shift that matches their first points. */
function cyclicDiff(a: Float64Array, b: readonly ArrayLike<number>[]): number {
  const m = a.length / 2;
  if (b.length !== m) return Infinity;
  let shift = 0;
  let best = Infinity;
  for (let i = 0; i < m; i++) {
    const d = Math.hypot(a[2 * i] - b[0][0], a[2 * i + 1] - b[0][1]);
    if (d < best) [best, shift] = [d, i];
  }
  let worst = 0;
  for (let j = 0; j < m; j++) {
    const i = (j + shift) % m;
    worst = Math.max(worst, Math.abs(a[2 * i] - b[j][0]), Math.abs(a[2 * i + 1] - b[j][1]));
  }
  return worst;
}

const fmt = (x: number) => (x >= 1e6 ? `${(x / 1e6).toFixed(1)}M` : `${(x / 1e3).toFixed(1)}k`);

console.log(`user masks against @thi.ng/geom-subdiv-curve: ${N} points, median of ${RUNS} runs, taking turns`);
console.log(
  '| case | output points | wasm UserMask (pts/s) | TypeScript (pts/s) | @thi.ng (pts/s) | wasm/@thi.ng | max diff |',
);
console.log('|---|---|---|---|---|---|---|');
const coords = polygon(N);
const pts = Array.from({ length: N }, (_, i) => [coords[2 * i], coords[2 * i + 1]]);
for (const c of CASES) {
  const mask = new UserMask(2, c.coefficients, c.first);
  mask.setBudget(1e9);
  const outPoints = N * 2 ** LEVELS;
  const out = mask.refine(coords, 2, LEVELS, true);
  const ts = new TsRefiner(rowsFromMask(2, mask.firstIndex(), mask.weights()), 3);
  const kernels = Array.from({ length: LEVELS }, () => c.kernel);
  const thing = subdivide(pts, kernels, true);
  // Read the in-place result before the next wasm call can grow (and so detach) its memory.
  mask.refineInWorkspace(coords, 2, LEVELS, true);
  const inPlace = cyclicDiff(new Float64Array(wasm.memory.buffer, mask.workspacePtr(), outPoints * 2), thing);
  const diffs = [inPlace, cyclicDiff(ts.refine(coords, 2, LEVELS, true), thing), cyclicDiff(out, thing)];
  const t = await timeTogether({
    wasm: () => mask.refineInWorkspace(coords, 2, LEVELS, true),
    ts: () => ts.refine(coords, 2, LEVELS, true),
    thing: () => subdivide(pts, kernels, true),
  });
  const [w, s, g] = [t.wasm, t.ts, t.thing].map((x) => outPoints / median(x));
  const diff = Math.max(...diffs);
  const cells = [c.label, fmt(outPoints), fmt(w), fmt(s), fmt(g), `${(w / g).toFixed(1)}x`, diff.toExponential(1)];
  console.log(`| ${cells.join(' | ')} |`);
  mask.free();
}
