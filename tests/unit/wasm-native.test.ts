// The built wasm core, loaded in Node, against the native CLI: same masks, same refined points.
import { beforeAll, describe, expect, it } from 'vitest';
import { Scheme } from '../../core-rs/pkg/asub.js';
import { fromCsv, loadWasm, native, toCsv } from './native-cli';

beforeAll(() => {
  loadWasm();
});

describe('wasm core in Node', () => {
  const cases: [number, number, number, number, boolean][] = [
    [3, 3, 2, 4, true],
    [5, 3, 3, 3, true],
    [3, 5, 2, 2, false],
    [4, 2, 2, 5, true],
    [6, 4, 3, 2, false],
    [11, 3, 1, 2, true],
  ];
  // Polygons long enough for the composite passes' interior kernels (the wrap and the ends are
  // the rest): the folded kernels (schemes of 4 points or more) write a block's mirror rows through
  // a buffer in wasm and straight from both ends natively (core-rs/src/refine/mirror.rs), and must
  // still make the same bits.
  const composite: [number, number, number, number, boolean, number][] = [
    [5, 3, 3, 4, true, 40],
    [4, 2, 2, 7, true, 40],
    [6, 3, 1, 3, true, 40],
    [5, 3, 4, 3, true, 40],
    [7, 3, 3, 2, false, 60],
    [12, 2, 3, 3, true, 40],
  ];
  for (const [points, arity, dim, levels, closed, n] of [
    ...cases.map(([p, a, d, l, c]): [number, number, number, number, boolean, number] => [p, a, d, l, c, 7]),
    ...composite,
  ]) {
    const topology = closed ? 'closed' : 'open';
    it(`refines like the native core: N=${points} a=${arity} dim=${dim} L=${levels} ${topology} n=${n}`, () => {
      const coords = new Float64Array(n * dim).map((_, i) => Math.sin(1.7 * i) * 10 + i * 0.01);
      const scheme = new Scheme(points, arity);
      const wasm = scheme.refine(coords, dim, levels, closed);
      expect(wasm).toBeInstanceOf(Float64Array);
      const args = ['refine', '--points', `${points}`, '--arity', `${arity}`, '--levels', `${levels}`];
      if (!closed) args.push('--open');
      const cpu = fromCsv(native(args, toCsv(coords, dim)));
      expect(wasm.length).toBe(cpu.length);
      // Same code, same IEEE arithmetic, shortest round-trip printing: bit-for-bit equal.
      expect(Array.from(wasm)).toEqual(cpu);
      scheme.free();
    });
  }

  it('gives the same exact mask as the CLI', () => {
    for (const [points, arity] of [
      [3, 3],
      [5, 7],
      [4, 2],
      [6, 5],
    ]) {
      const json = JSON.parse(native(['mask', '--points', `${points}`, '--arity', `${arity}`]));
      const scheme = new Scheme(points, arity);
      expect(scheme.coefficients()).toEqual(json.coefficients);
      expect(scheme.coefficientCount()).toBe(json.coefficients.length);
      expect(scheme.firstIndex()).toBe(json.first);
      expect(scheme.support()).toEqual(json.support);
      expect(scheme.symbolFactor()).toEqual(json.symbol.factor);
      scheme.free();
    }
  });

  it('throws Error objects with the core message', () => {
    expect(() => new Scheme(3, 4)).toThrow(/odd arity/);
    expect(() => new Scheme(13, 3)).toThrow(/points must be/);
    const s = new Scheme(3, 3);
    expect(() => s.refine(new Float64Array([0, 0, 1]), 2, 1, true)).toThrow(/not a whole number/);
    expect(() => s.refine(new Float64Array([0, 0, 1, 0, NaN, 1]), 2, 1, true)).toThrow(/not a finite number/);
    expect(() => s.refine(new Float64Array([0, 0, 1, 0, 1, 1]), 2, 40, true)).toThrow(/refusing to make/);
    expect(() => s.refine(new Float64Array(8), 7, 1, true)).toThrow(/1 to 4 coordinates/);
    try {
      new Scheme(3, 4);
    } catch (e) {
      expect(e).toBeInstanceOf(Error);
    }
  });
});
