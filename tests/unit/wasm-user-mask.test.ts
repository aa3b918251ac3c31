// The user mask through the wasm face, against the native CLI and the family: shape parameter,
// decimals snapped, refinement of both topologies, exact stencils, the smoothness sweep, the library.
import { beforeAll, describe, expect, it } from 'vitest';
import * as wasm from '../../core-rs/pkg/asub.js';
import { fromCsv, loadWasm, native, toCsv } from './native-cli';

const TENSION = ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'];
let memory: WebAssembly.Memory;

beforeAll(() => {
  memory = loadWasm();
});

describe('UserMask', () => {
  it('needs a value for its parameter, named in the error', () => {
    expect(() => new wasm.UserMask(2, TENSION)).toThrow(/parameter w/);
    const m = new wasm.UserMask(2, TENSION, undefined, '1/16');
    expect([m.parameter(), m.value(), m.snapped()]).toEqual(['w', '1/16', undefined]);
    expect(m.coefficients()).toEqual(['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16']);
    expect(JSON.parse(m.analyze()).class).toBe('C^1, not C^2');
    expect(JSON.parse(m.analyze()).parameter).toEqual({ name: 'w', value: '1/16', value_f64: 0.0625 });
    m.setValue('1/8');
    expect(m.coefficients()[0]).toBe('-1/8');
    expect(() => m.setValue('1/0')).toThrow(Error);
    expect(m.value()).toBe('1/8');
    m.free();
  });

  it("samples an approximating mask's scaling function exactly, and says when it is only the cascade", () => {
    // Chaikin's mask: the quadratic B-spline on [-1, 2]; the cascade alone gives 1/4, 3/4, 3/4, 1/4 at L = 1.
    const chaikin = new wasm.UserMask(2, ['1/4', '3/4', '3/4', '1/4'], -1);
    expect(Array.from(chaikin.scalingGrid(1))).toEqual([-1, 2, 5]);
    expect(chaikin.scalingExact()).toBe(true);
    expect(Array.from(chaikin.scalingFunction(1))).toEqual([0.125, 0.5, 0.75, 0.5, 0.125]);
    chaikin.free();
    // No sum rule: no single phi at the integers, so the cascade, flagged 0.
    const noRule = new wasm.UserMask(2, ['1', '0', '1'], -1);
    expect(noRule.scalingExact()).toBe(false);
    expect(noRule.scalingFunction(2).length).toBe(noRule.scalingGrid(2)[2]);
    noRule.free();
    const family = new wasm.Scheme(3, 3);
    expect(family.scalingExact()).toBe(true);
    family.free();
  });

  it('refuses scaling values past the doubles, as refine refuses the points', () => {
    // A tension of 1e300: level 1 is the mask itself; level 2 would hold 1e600, which was returned
    // as -Infinity, NaN, Infinity while scalingExact() said the values were phi's.
    const huge = new wasm.UserMask(2, TENSION, undefined, '1e300');
    expect(huge.scalingExact()).toBe(true);
    expect(Array.from(huge.scalingFunction(1)).every(Number.isFinite)).toBe(true);
    const overflow = /^scaling function out of range: its values overflow the doubles at level 2 of 3: .*too large/;
    expect(() => huge.scalingFunction(3)).toThrow(overflow);
    // The grid needs no values; the derivatives need them, so they cannot be made either.
    expect(Array.from(huge.scalingGrid(3))).toEqual([-21, 8, 43]);
    huge.free();
    // 1e400 is beyond the doubles: its weight is Infinity (exact in coefficients()), refused from level 1.
    const beyond = new wasm.UserMask(2, TENSION, undefined, '1e400');
    expect(beyond.weights()[0]).toBe(-Infinity);
    expect(beyond.coefficients()[0]).toBe(`-1${'0'.repeat(400)}`);
    expect(() => beyond.scalingFunction(1)).toThrow(/at level 1 of 1/);
    expect(Array.from(beyond.scalingFunction(0))).toEqual([1]);
    // The object stays usable after a refusal.
    expect(beyond.arity()).toBe(2);
    beyond.free();
  });

  it('checkRefine refuses what refine refuses, without refining, and counts what it would make', () => {
    const square = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
    const tame = new wasm.UserMask(2, TENSION, undefined, '1/16');
    expect(tame.checkRefine(square, 2, 3, true)).toBe(32);
    tame.free();
    const wild = new wasm.UserMask(2, TENSION, undefined, '1e308');
    expect(() => wild.refine(square, 2, 3, true)).toThrow(/out of range/);
    expect(() => wild.checkRefine(square, 2, 3, true)).toThrow(/out of range/);
    wild.free();
  });

  it('refines like the native CLI, closed and open, bit for bit', () => {
    const dim = 2;
    const coords = new Float64Array(7 * dim).map((_, i) => Math.sin(1.7 * i) * 10 + i * 0.01);
    const masks = [
      [TENSION, '1/32', undefined],
      [['1/4', '3/4', '3/4', '1/4'], undefined, undefined],
      [['1/8', '1/2', '3/4', '1/2', '1/8'], undefined, undefined],
    ] as const;
    for (const [mask, value, first] of masks) {
      for (const closed of [true, false]) {
        const m = new wasm.UserMask(2, [...mask], first, value);
        const out = m.refine(coords, dim, 3, closed);
        const args = ['refine', '--arity', '2', '--mask', mask.join(','), '--levels', '3'];
        if (value) args.push('--param', `w=${value}`);
        if (!closed) args.push('--open');
        expect(Array.from(out)).toEqual(fromCsv(native(args, toCsv(coords, dim))));
        expect(out.length / dim).toBe(m.outputCount(7, 3, closed));
        // The zero-copy view shows the same points (the phantom margin stays out of view).
        const len = m.refineInWorkspace(coords, dim, 3, closed);
        expect(Array.from(new Float64Array(memory.buffer, m.workspacePtr(), len))).toEqual(Array.from(out));
        m.free();
      }
    }
  });

  it("Lian's masks typed as text refine closed polygons bit for bit as the family", () => {
    const coords = new Float64Array(20).map((_, i) => Math.cos(0.9 * i) * 3);
    for (const [points, arity] of [
      [3, 3],
      [5, 3],
      [3, 5],
      [4, 2],
      [6, 3],
    ]) {
      const s = new wasm.Scheme(points, arity);
      const u = new wasm.UserMask(arity, s.coefficients(), s.firstIndex());
      expect(Array.from(u.refine(coords, 2, 3, true))).toEqual(Array.from(s.refine(coords, 2, 3, true)));
      s.free();
      u.free();
    }
  });

  it('has exact stencils for both topologies', () => {
    const m = new wasm.UserMask(2, ['1/4', '3/4', '3/4', '1/4']);
    expect(m.stencilIndices(5, 1, true)).toEqual(Uint32Array.from([0, 1]));
    expect(m.stencilWeights(5, 1, true)).toEqual(['3/4', '1/4']);
    const weights = m.stencilWeights(5, 0, false);
    expect(weights.length).toBeGreaterThan(0);
    m.free();
  });

  it('gives the stencil of a point of a huge open polyline as that of a short one, within the budget', () => {
    const m = new wasm.UserMask(2, ['1/4', '3/4', '3/4', '1/4']);
    // One level of 3e7 open points is 6e7 points: refused as refine and outputCount refuse it.
    const budget = /^refusing to make 59999998 points: the limit is 10000000/;
    expect(() => m.stencilIndices(3e7, 5, false)).toThrow(budget);
    expect(() => m.outputCount(3e7, 1, false)).toThrow(budget);
    m.setBudget(2 ** 53 - 1);
    // Then it is the stencil of a short polyline (it took seconds and 917 MB, and trapped at 1e8).
    const before = memory.buffer.byteLength;
    for (const n of [3e7, 1e8, 2 ** 32 - 1]) {
      expect(m.stencilIndices(n, 5, false)).toEqual(m.stencilIndices(12, 5, false));
      expect(m.stencilWeights(n, 5, false)).toEqual(m.stencilWeights(12, 5, false));
    }
    // At the right end, shifted; one past the end is refused with the level's range.
    const last = 2 * (1e8 - 1) - 1;
    expect(Array.from(m.stencilIndices(1e8, last, false))).toEqual([1e8 - 2, 1e8 - 1]);
    expect(m.stencilWeights(1e8, last, false)).toEqual(m.stencilWeights(12, 2 * 11 - 1, false));
    expect(() => m.stencilIndices(1e8, last + 1, false)).toThrow(
      'refined point index out of range: 199999998 with 100000000 coarse points: one level makes 199999998 points, ' +
        '0 to 199999997',
    );
    expect(memory.buffer.byteLength - before).toBeLessThan(16 * 2 ** 20);
    m.free();
    // The family: point 5 of 2^32 - 1 open points is in range (its count overflowed 32 bits).
    const s = new wasm.Scheme(4, 2);
    expect(() => s.stencilWeights(2 ** 32 - 1, 5, false)).toThrow(/^refusing to make 8589934589 points/);
    s.setBudget(2 ** 53 - 1);
    expect(s.stencilWeights(2 ** 32 - 1, 5, false)).toEqual(['-1/16', '9/16', '9/16', '-1/16']);
    expect(Array.from(s.stencilIndices(2 ** 32 - 1, 5, false))).toEqual([1, 2, 3, 4]);
    s.free();
  });

  it('snaps printed decimals and says so', () => {
    const d4 = ['0.68301270189221932', '1.1830127018922193', '0.31698729810778068', '-0.18301270189221932'];
    const m = new wasm.UserMask(2, d4, 0);
    const snapped = JSON.parse(m.snapped() ?? 'null');
    expect(snapped.sum_rules).toBe(2);
    expect(snapped.largest_change).toBeLessThan(1e-16);
    expect(JSON.parse(m.analyze()).holder.lower).toBeCloseTo(0.55, 4);
    m.free();
  });

  it('sweeps one value at a time and locates class boundaries', () => {
    const m = new wasm.UserMask(2, TENSION, undefined, '1/16');
    const values = m.sweepValues('0', '1/4', 5);
    expect(values).toEqual(['0', '1/16', '1/8', '3/16', '1/4']);
    const rows = values.map((v) => JSON.parse(m.smoothnessAt(v)));
    expect(rows.map((r) => r.continuity)).toEqual([0, 1, 1, 1, 0]);
    const b = JSON.parse(m.boundaryBetween('3/16', '1/4'));
    expect(b.high_f64 - b.low_f64).toBeLessThanOrEqual(1e-4);
    expect(b.low_f64).toBeLessThan(0.19273);
    expect(b.high_f64).toBeGreaterThan(0.192729);
    expect(m.boundaryBetween('1/16', '1/8')).toBe('null');
    expect(() => m.sweepValues('0', '1', 10001)).toThrow(/10000/);
    m.free();
  });

  it('lists the library with citations, and checks masks for the editor', () => {
    const list = JSON.parse(wasm.presets());
    expect(list.find((p: { id: string }) => p.id === 'ternary-four-point').parameter.name).toBe('mu');
    for (const p of list) {
      expect(p.citation.url).toMatch(/^https:\/\//);
      const m = new wasm.UserMask(p.arity, p.mask.split(','), p.first, p.parameter?.value);
      expect(JSON.parse(m.analyze()).arity).toBe(p.arity);
      m.free();
    }
    expect(JSON.parse(wasm.bSplinePreset(3, 2)).mask).toBe('1/9, 1/3, 2/3, 7/9, 2/3, 1/3, 1/9');
    expect(JSON.parse(wasm.checkMask(2, ['-w', '0', '1/2+*w']))).toEqual({
      ok: false,
      message:
        'invalid mask: coefficient 3 ("1/2+*w") is not a number or a polynomial in one parameter: ' +
        'character 5: expected a number, a parameter or "(", found "*"',
      coefficient: 3,
      character: 5,
    });
    expect(JSON.parse(wasm.checkMask(2, TENSION))).toEqual({ ok: true, parameter: 'w' });
  });

  it('checkMask says ok exactly when the constructor takes the mask', () => {
    // ['1', '2', '3'] read, and was "ok", but the constructor refuses it: its sum is 6.
    const refused = (() => {
      try {
        new wasm.UserMask(2, ['1', '2', '3']).free();
      } catch (e) {
        return (e as Error).message;
      }
      return null;
    })();
    expect(refused).toMatch(/^invalid mask: the coefficients sum to 6, not to the arity 2/);
    expect(JSON.parse(wasm.checkMask(2, ['1', '2', '3']))).toEqual({
      ok: false,
      message: refused,
      coefficient: null,
      character: null,
    });
    // Taken: parameter null without one, as documented (it was left out).
    expect(JSON.parse(wasm.checkMask(2, ['1/2', '1', '1/2']))).toEqual({ ok: true, parameter: null });
    expect(JSON.parse(wasm.checkMask(2, ['1/4', '3/4', '3/4', '1/4'], -1))).toEqual({ ok: true, parameter: null });
    // With a parameter the sum depends on the value: checked by the constructor at the value.
    expect(JSON.parse(wasm.checkMask(2, ['w', '1', '1/2']))).toEqual({ ok: true, parameter: 'w' });
    expect(() => new wasm.UserMask(2, ['w', '1', '1/2'], undefined, '1/3')).toThrow(/sum to 11\/6/);
    new wasm.UserMask(2, ['w', '1', '1/2'], undefined, '1/2').free();
  });
});
