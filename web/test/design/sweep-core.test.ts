// The sweep over the real core's certified analysis: the 4-point scheme with tension w, read both as
// masks the test substitutes itself (exact rationals) and as the core's parametric mask.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { analysisJson, smoothnessAt } from '../../src/core/schemes';
import { classKind } from '../../src/design/sweep/sweep-class';
import { classRegions } from '../../src/design/sweep/sweep-plot';
import { pointOfAnalysis, pointOfSmoothness } from '../../src/design/sweep/sweep-point';
import { runSweep } from '../../src/design/sweep/sweep-run';
import { add, rational, rationalText, readRational, sub } from '../../src/ui/rational';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

/** -w, 0, 1/2 + w, 1, 1/2 + w, 0, -w at an exact w. */
function tension(value: string): string[] {
  const w = readRational(value)!;
  const half = add(rational(1n, 2n), w);
  const minus = sub(rational(0n, 1n), w);
  return [minus, rational(0n, 1n), half, rational(1n, 1n), half, rational(0n, 1n), minus].map(rationalText);
}

describe('the sweep over the core', () => {
  it('reads the analysis at w = 1/16: C^1, Hölder 2', () => {
    const p = pointOfAnalysis(() => analysisJson({ kind: 'mask', arity: 2, coefficients: tension('1/16'), first: -3 }));
    expect(p.error).toBeNull();
    expect(p.continuity).toBe(1);
    expect(p.holderLower).toBeCloseTo(2, 6);
    expect(p.sobolev).toBeGreaterThan(2);
  });
  it('locates the end of the C^1 range at 0.19273 (Hechler, Mößner and Reif 2009) to 1e-4', () => {
    const analyse = (value: string) =>
      pointOfAnalysis(() => analysisJson({ kind: 'mask', arity: 2, coefficients: tension(value), first: -3 }));
    const { points, boundaries } = runSweep(analyse, readRational('1/16')!, readRational('1/4')!, 4);
    expect(points.map((p) => p.continuity)).toEqual([1, 1, 1, 0]); // 1/16, 1/8, 3/16, 1/4
    expect(boundaries).toHaveLength(1);
    const b = boundaries[0];
    expect([b.below, b.above]).toEqual([1, 0]);
    expect(b.lowX).toBeLessThan(0.19273);
    expect(b.highX).toBeGreaterThan(0.192729);
    expect(b.highX - b.lowX).toBeLessThanOrEqual(1e-4);
  });
  it("sweeps the core's parametric mask as the worker does, with the same classes", () => {
    const spec = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const analyse = (value: string) => pointOfSmoothness(() => smoothnessAt(spec, value, '1/16'));
    const { points, boundaries } = runSweep(analyse, readRational('1/16')!, readRational('1/4')!, 4);
    expect(points.map((p) => p.continuity)).toEqual([1, 1, 1, 0]);
    expect(points[0].holderLower).toBeCloseTo(2, 6);
    expect(boundaries).toHaveLength(1);
    expect(boundaries[0].lowX).toBeLessThan(0.19273);
    expect(boundaries[0].highX).toBeGreaterThan(0.192729);
  });
  it('records a value the core refuses as that point error, and goes on', () => {
    const p = pointOfAnalysis(() =>
      analysisJson({ kind: 'mask', arity: 2, coefficients: ['1', '1', '1'], first: null }),
    );
    expect(p.continuity).toBe(-1);
    expect(p.error).toMatch(/sum/);
  });
  it('proves both class changes of the 4-point scheme: at w = 0 and at w*', () => {
    // C^1 for every 0 < w < 0.19273 (Dyn, Gregory and Levin 1987; Hechler, Mößner and Reif 2009), C^0
    // at w = 0 (linear interpolation): the core proves C^1 from the first bisection step above 0.
    const spec = { arity: 2, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], first: -3 };
    const analyse = (value: string) => pointOfSmoothness(() => smoothnessAt(spec, value, '1/16'));
    const { points, boundaries } = runSweep(analyse, readRational('0')!, readRational('1/4')!, 21);
    expect(boundaries.map((b) => [b.below, b.above, b.proven])).toEqual([
      [0, 1, true],
      [1, 0, true],
    ]);
    const [start, end] = boundaries;
    expect([start.lowX, start.highX < 1e-4]).toEqual([0, true]);
    // Both sides of w* settled: "C^1, not C^2" and "C^0, not C^1".
    expect([classKind(end.atLow), classKind(end.atHigh), end.atHigh.notContinuity]).toEqual(['settled', 'settled', 1]);
    const plot = { lo: 0, hi: 0.25, points, boundaries, references: [], current: null, name: 'w' };
    expect(classRegions(plot).map((r) => `${r.continuity} ${r.kind}`)).toEqual(['0 settled', '1 settled', '0 settled']);
  });
  it('reports both ends of the C^2 range (1/15, 1/9) of the ternary 4-point family as proven', () => {
    const spec = {
      arity: 3,
      coefficients:
        '-1/18+mu/6, -1/18-mu/6, 0, 7/18-mu/2, 13/18+mu/2, 1, 13/18+mu/2, 7/18-mu/2, 0, -1/18-mu/6, -1/18+mu/6'.split(
          ', ',
        ),
      first: -5,
    };
    const analyse = (value: string) => pointOfSmoothness(() => smoothnessAt(spec, value, '1/11'));
    const { boundaries } = runSweep(analyse, readRational('0')!, readRational('1/6')!, 13);
    expect(boundaries.map((b) => [b.below, b.above, b.proven])).toEqual([
      [1, 2, true],
      [2, 1, true],
    ]);
    for (const b of boundaries) expect([classKind(b.atLow), classKind(b.atHigh)]).toEqual(['settled', 'settled']);
  });
});
