// Where a case's time goes when it misses the copy goal (`npm run bench` prints it under the
// table), measured in turns in the same run: the copy, the kernel, wasm stores of the output's
// size with nothing computed, and a synthetic wasm loop that computes and stores. The copy
// writes with the CPU's string moves, which need not read the lines they overwrite; wasm has no
// such store, so the stores alone are the least a wasm kernel pays to write its output. A kernel
// that hid its writes behind its arithmetic would take about the larger of the two; the synthetic
// loop shows, run by run, how much of its writes a plain loop hides on the machine at hand. A
// script: it prints figures.

import binaryen from 'binaryen';
import type { Scheme } from '../core-rs/pkg/asub.js';
import { median, pairedRatio, timeTogether } from './timing.js';

export interface BreakdownCase {
  label: string;
  arity: number;
  dim: number;
  n: number;
  levels: number;
  closed: boolean;
}

/** Where the wasm loops below write: past the synthetic loop's 128 bytes of weights. */
const BASE = 4096;

/**
 * Two wasm functions over `bytes` bytes at BASE. `stores()` writes them with `v128.store`, four a
 * 64-byte line, nothing computed: the least any wasm kernel pays for writing that output with
 * stores. `synthetic(cached)` computes like a kernel (eight independent multiply-add chains on
 * weights loaded from memory, twice: 32 vector operations, about what the folded 3D kernel spends
 * on two points), then writes two 3D points (a `v128` and an `f64` store each, 48 bytes), round
 * after round; with `cached` every round writes within the same 4 KiB, which stays
 * in L1, otherwise the rounds write the `bytes` bytes one after the other.
 */
function wasmLoops(bytes: number): { stores: () => void; synthetic: (cached: boolean) => void } {
  const chains = [0, 1, 2, 3, 4, 5, 6, 7];
  const get = (c: number) => `(local.get $a${c})`;
  const chain = (c: number) =>
    `(local.set $a${c} (f64x2.add (f64x2.mul ${get(c)} (v128.load offset=${16 * c} (i32.const 0))) (local.get $m)))`;
  const point = (r: number) =>
    `(v128.store offset=${24 * r} align=8 (local.get $at) ${get(r)}) ` +
    `(f64.store offset=${24 * r + 16} (local.get $at) (f64x2.extract_lane 1 ${get(r + 2)}))`;
  const store = (offset: number) => `(v128.store offset=${offset} (local.get $p) (local.get $v))`;
  const text = `(module (memory (export "memory") ${Math.ceil((BASE + bytes + 64) / 65536)})
    (func (export "fill") (param $end i32) (param $x f64) (local $p i32) (local $v v128)
      (local.set $p (i32.const ${BASE}))
      (local.set $v (f64x2.splat (local.get $x)))
      (loop $line ${[0, 16, 32, 48].map(store).join(' ')}
        (local.set $p (i32.add (local.get $p) (i32.const 64)))
        (br_if $line (i32.lt_u (local.get $p) (local.get $end)))))
    (func (export "work") (param $rounds i32) (param $mask i32) (result f64)
      (local $i i32) (local $at i32) (local $m v128) ${chains.map((c) => `(local $a${c} v128)`).join(' ')}
      (local.set $m (f64x2.splat (f64.const 1e-9)))
      ${chains.map((c) => `(local.set $a${c} (f64x2.splat (f64.const ${c + 1})))`).join(' ')}
      (loop $round ${chains.map(chain).join(' ')} ${chains.map(chain).join(' ')}
        (local.set $at (i32.add (i32.const ${BASE})
          (i32.and (i32.mul (local.get $i) (i32.const 48)) (local.get $mask))))
        ${point(0)} ${point(1)}
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br_if $round (i32.lt_u (local.get $i) (local.get $rounds))))
      (f64x2.extract_lane 0 (f64x2.add ${get(0)} ${get(7)}))))`;
  const module = binaryen.parseText(text);
  module.setFeatures(binaryen.Features.SIMD128);
  if (!module.validate()) throw new Error('the wasm loops do not validate');
  // A copy into a plain ArrayBuffer (binaryen hands out a view of its own heap).
  const binary = new Uint8Array(module.emitBinary());
  module.dispose();
  const exports = new WebAssembly.Instance(new WebAssembly.Module(binary)).exports;
  // Weights just under 1: the chains stay finite and normal however many rounds run.
  new Float64Array((exports.memory as WebAssembly.Memory).buffer, 0, 16).fill(0.999999);
  const fill = exports.fill as (end: number, x: number) => void;
  const work = exports.work as (rounds: number, mask: number) => number;
  const lines = Math.floor(bytes / 64);
  const rounds = Math.floor(bytes / 48);
  let value = 0;
  return {
    stores: () => fill(BASE + lines * 64, ++value),
    synthetic: (cached) => work(rounds, cached ? 4095 : 0x7fffffff),
  };
}

/** The breakdown of case `c` (refined by `scheme`, from `coords`), as lines to print. */
export async function breakdown(c: BreakdownCase, scheme: Scheme, coords: Float64Array): Promise<string[]> {
  const rows = c.arity ** c.levels;
  const outPoints = c.closed ? c.n * rows : (c.n - 1) * rows + 1;
  const bytes = outPoints * c.dim * 8;
  const src = new Float64Array(outPoints * c.dim).fill(1.5);
  const dst = new Float64Array(outPoints * c.dim);
  const loops = wasmLoops(bytes);
  const t = await timeTogether({
    copy: () => dst.set(src),
    wasm: () => scheme.refineInWorkspace(coords, c.dim, c.levels, c.closed),
    stores: loops.stores,
    syntheticCached: () => loops.synthetic(true),
    synthetic: () => loops.synthetic(false),
  });
  const medianMs = (xs: number[]) => median(xs) * 1e3;
  const ms = (xs: number[]) => `${medianMs(xs).toFixed(2)} ms`;
  const vsCopy = (xs: number[]) => `copy/this ${pairedRatio(xs, t.copy).toFixed(2)}x`;
  const mb = `${(bytes / 1e6).toFixed(1)} MB`;
  const overlap = medianMs(t.syntheticCached) + medianMs(t.stores) - medianMs(t.synthetic);
  return [
    `${c.label}: where the time goes (medians of turns taken together, ratios paired round by round)`,
    `  the copy of its ${mb}: ${ms(t.copy)}`,
    `  the kernel: ${ms(t.wasm)}, ${vsCopy(t.wasm)}`,
    `  wasm v128 stores of ${mb}, nothing computed: ${ms(t.stores)}, ${vsCopy(t.stores)}`,
    `  a synthetic wasm loop of multiply-adds and 3D stores: ${ms(t.syntheticCached)} with its stores kept in L1, ` +
      `${ms(t.synthetic)} writing ${mb} (its arithmetic and its writes overlapped by ${overlap.toFixed(2)} ms)`,
  ];
}
