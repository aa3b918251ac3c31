// Where a case's time goes when it misses the copy goal (`npm run bench` prints it under the
// table), measured in turns in the same run: the copy, the kernel, wasm stores of the output's
// size with nothing computed, and two synthetic wasm loops that compute and store as much, their
// output kept in L1 or written to memory. The copy writes with the CPU's string moves, which need
// not read the lines they overwrite; wasm has no such store, so the stores alone are the least a
// wasm kernel pays to write its output. Whether arithmetic hides behind those stores depends on
// its shape, and the two loops show it on the machine at hand: in one, every round's products are
// independent of the last round's (as a kernel's rows are); in the other, each lane is one long
// chain of dependent multiply-adds. A script: it prints figures.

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

/** Where the weights of the synthetic loops sit (and their inputs, 256 bytes on). */
const WEIGHTS = 0;
/** Where the wasm loops' regions begin: past the weights and inputs. */
const BASE = 4096;

/** The synthetic loops' shapes (see the file's head). */
type Shape = 'rows' | 'chain';

/** The wasm text of the synthetic loop of `shape`: 32 vector operations, then two 3D points. */
function syntheticText(shape: Shape): string {
  const chains = [0, 1, 2, 3, 4, 5, 6, 7];
  const get = (c: number) => `(local.get $a${c})`;
  const weight = (c: number) => `(v128.load offset=${WEIGHTS + 16 * c} (i32.const 0))`;
  const step = (c: number, x: string) => `(f64x2.add (f64x2.mul ${x} ${weight(c)}) (local.get $m))`;
  // Two multiply-adds a chain a round: from a loaded input (rows) or from the chain's last value.
  const start = (c: number) =>
    shape === 'rows' ? `(v128.load offset=${WEIGHTS + 256 + 16 * c} (i32.const 0))` : get(c);
  const round = chains.map((c) => `(local.set $a${c} ${step(c, step(c, start(c)))})`).join(' ');
  // Rows: every chain goes into the stored values, so that none is dead code.
  const fold =
    shape === 'rows'
      ? `(local.set $a0 (f64x2.add ${get(0)} (f64x2.add ${get(4)} ${get(6)}))) ` +
        `(local.set $a1 (f64x2.add ${get(1)} (f64x2.add ${get(5)} ${get(7)})))`
      : '';
  const point = (r: number) =>
    `(v128.store offset=${24 * r} align=8 (local.get $at) ${get(r)}) ` +
    `(f64.store offset=${24 * r + 16} (local.get $at) (f64x2.extract_lane 1 ${get(r + 2)}))`;
  return `(func (export "${shape}") (param $base i32) (param $rounds i32) (param $mask i32) (result f64)
      (local $i i32) (local $at i32) (local $m v128) ${chains.map((c) => `(local $a${c} v128)`).join(' ')}
      (local.set $m (f64x2.splat (f64.const 1e-9)))
      ${chains.map((c) => `(local.set $a${c} (f64x2.splat (f64.const ${c + 1})))`).join(' ')}
      (loop $round ${round} ${fold}
        (local.set $at (i32.add (local.get $base) (i32.and (i32.mul (local.get $i) (i32.const 48)) (local.get $mask))))
        ${point(0)} ${point(1)}
        (local.set $i (i32.add (local.get $i) (i32.const 1)))
        (br_if $round (i32.lt_u (local.get $i) (local.get $rounds))))
      (f64x2.extract_lane 0 (f64x2.add ${get(0)} ${get(7)})))`;
}

interface WasmLoops {
  /** `v128.store`, four a 64-byte line, nothing computed. */
  stores: () => void;
  /** A synthetic loop of `shape`, its 48-byte rounds within one 4 KiB (in L1) or one after the other. */
  synthetic: (shape: Shape, cached: boolean) => void;
}

/**
 * The wasm loops over `bytes` bytes, each writing a region of its own (4 KiB apart), so that none
 * finds its lines still in cache from another's turn: between two turns of any contender every
 * other one runs once, and each finds as little of its region in cache as the kernel finds of its
 * output (a loop writing lines another just wrote would look faster than it is). The synthetic
 * loops do 32 vector operations (16 multiplies, 16 adds; the rows 4 adds more) and up to 24 loads a
 * round, about what the folded 3D kernel spends on a row and its mirror, then store two 3D points
 * (a `v128` and an `f64` each, 48 bytes).
 */
function wasmLoops(bytes: number): WasmLoops {
  const region = Math.ceil(bytes / 4096) * 4096;
  const bases = { stores: BASE, rows: BASE + region, chain: BASE + 2 * region };
  const store = (offset: number) => `(v128.store offset=${offset} (local.get $p) (local.get $v))`;
  const text = `(module (memory (export "memory") ${Math.ceil((BASE + 3 * region + 64) / 65536)})
    (func (export "fill") (param $end i32) (param $x f64) (local $p i32) (local $v v128)
      (local.set $p (i32.const ${bases.stores}))
      (local.set $v (f64x2.splat (local.get $x)))
      (loop $line ${[0, 16, 32, 48].map(store).join(' ')}
        (local.set $p (i32.add (local.get $p) (i32.const 64)))
        (br_if $line (i32.lt_u (local.get $p) (local.get $end)))))
    ${syntheticText('rows')}
    ${syntheticText('chain')})`;
  const module = binaryen.parseText(text);
  module.setFeatures(binaryen.Features.SIMD128);
  if (!module.validate()) throw new Error('the wasm loops do not validate');
  // A copy into a plain ArrayBuffer (binaryen hands out a view of its own heap).
  const binary = new Uint8Array(module.emitBinary());
  module.dispose();
  const exports = new WebAssembly.Instance(new WebAssembly.Module(binary)).exports;
  // Weights and inputs just under 1: the chains stay finite and normal however many rounds run.
  new Float64Array((exports.memory as WebAssembly.Memory).buffer, WEIGHTS, 64).fill(0.999999);
  const fill = exports.fill as (end: number, x: number) => void;
  const loops = { rows: exports.rows, chain: exports.chain } as Record<
    Shape,
    (b: number, r: number, m: number) => number
  >;
  const rounds = Math.floor(bytes / 48);
  let value = 0;
  return {
    stores: () => fill(bases.stores + Math.floor(bytes / 64) * 64, ++value),
    synthetic: (shape, cached) => loops[shape](bases[shape], rounds, cached ? 4095 : 0x7fffffff),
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
    rowsCached: () => loops.synthetic('rows', true),
    rows: () => loops.synthetic('rows', false),
    chainCached: () => loops.synthetic('chain', true),
    chain: () => loops.synthetic('chain', false),
  });
  const medianMs = (xs: number[]) => median(xs) * 1e3;
  const ms = (xs: number[]) => `${medianMs(xs).toFixed(2)} ms`;
  const vsCopy = (xs: number[]) => `copy/this ${pairedRatio(xs, t.copy).toFixed(2)}x`;
  const mb = `${(bytes / 1e6).toFixed(1)} MB`;
  const hidden = (cached: number[], written: number[]) =>
    (medianMs(cached) + medianMs(t.stores) - medianMs(written)).toFixed(2);
  const synthetic = (name: string, cached: number[], written: number[]) =>
    `  ${name}: ${ms(cached)} with its stores kept in L1, ${ms(written)} writing ${mb}, ${vsCopy(written)} ` +
    `(${hidden(cached, written)} ms of its arithmetic hidden behind the stores)`;
  return [
    `${c.label}: where the time goes (medians of turns taken together, ratios paired round by round)`,
    `  the copy of its ${mb}: ${ms(t.copy)}`,
    `  the kernel: ${ms(t.wasm)}, ${vsCopy(t.wasm)}`,
    `  wasm v128 stores of ${mb}, nothing computed: ${ms(t.stores)}, ${vsCopy(t.stores)}`,
    synthetic('a synthetic loop, independent rows of multiply-adds and 3D stores', t.rowsCached, t.rows),
    synthetic('the same arithmetic as one dependent chain a lane', t.chainCached, t.chain),
  ];
}
