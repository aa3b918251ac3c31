// A change of the certified class is a class boundary only when it is proven on both sides: the
// 4-point scheme near w = 0 (C^1 for every 0 < w < 0.19273, but C^1 proven only from about 3/5120)
// against its upper end w* = 0.19273 and the ternary 4-point family's C^2 range (1/15, 1/9).
import { describe, expect, it } from 'vitest';
import { classChangeProven, classKind } from '../../src/design/sweep/sweep-class';
import { classRegions } from '../../src/design/sweep/sweep-plot';
import { type Analyser, runSweep, type SweepPoint } from '../../src/design/sweep/sweep-run';
import { boundaryCount, boundaryText, regionName } from '../../src/design/sweep/sweep-text';
import { readRational } from '../../src/ui/rational';

type Facts = Omit<SweepPoint, 'value' | 'x'>;

const facts = (continuity: number, notContinuity: number | null, bounds: [number, number]): Facts => ({
  holderLower: bounds[0],
  holderUpper: bounds[1],
  sobolev: null,
  continuity,
  notContinuity,
  workLimited: false,
  stoppedEarly: false,
  label: '',
  error: null,
});

const numberOf = (text: string): number => {
  const [p, q = '1'] = text.split('/');
  return Number(p) / Number(q);
};

const W_STAR = 0.1927292493;
/** Where the stand-in's proof of C^1 starts (the core's lies between 1/2048 and 3/5120). */
const PROOF_FROM = 0.00054;

/**
 * The 4-point scheme as the core analyses it: C^0, not C^1 at w = 0 (the hat function); for
 * 0 < w < PROOF_FROM bounds bracketing 1 ("C^0, not C^2", the search having used its whole work);
 * "C^1, not C^2" on to w*, "C^0, not C^1" beyond.
 */
const fourPoint: Analyser = (value) => {
  const w = numberOf(value);
  if (w > 0 && w < PROOF_FROM) return { ...facts(0, 2, [0.99271, 1.00283]), workLimited: true };
  if (w > 0 && w < W_STAR) return facts(1, 2, [1.2, 1.2]);
  return facts(0, 1, [0.9, 0.9]);
};

/** The ternary 4-point family: "C^2, not C^3" for 1/15 < mu < 1/9, "C^1, not C^2" elsewhere. */
const ternary: Analyser = (value) => {
  const mu = numberOf(value);
  return mu > 1 / 15 && mu < 1 / 9 ? facts(2, 3, [2.0002, 2.0002]) : facts(1, 2, [1.9995, 1.9995]);
};

const plotOf = (points: SweepPoint[], boundaries: ReturnType<typeof runSweep>['boundaries']) => ({
  lo: points[0].x,
  hi: points[points.length - 1].x,
  points,
  boundaries,
  references: [],
  current: null,
  name: 'w',
});

describe('what one value settles', () => {
  it('tells a settled class from an open one and from no analysis', () => {
    expect(classKind(facts(1, 2, [1.2, 1.2]))).toBe('settled');
    expect(classKind(facts(0, 2, [0.99, 1.01]))).toBe('open');
    expect(classKind(facts(1, null, [1.5, 3]))).toBe('open');
    expect(classKind(facts(-1, 0, [-1, -1]))).toBe('settled');
    expect(classKind({ ...facts(-1, null, [0, 0]), error: 'the coefficients do not sum to 2' })).toBe('none');
    expect(regionName(0, 'open')).toBe('C⁰ proven, C¹ neither proven nor refuted');
    expect(regionName(1, 'settled')).toBe('C¹, not C²');
    expect(regionName(-1, 'none')).toBe('no analysis');
  });
  it('proves a class change only where the other side refutes the higher class', () => {
    // "C^0, not C^2" beside "C^1, not C^2": C^1 open on one side.
    expect(classChangeProven(facts(0, 2, [0.99, 1.01]), facts(1, 2, [1.003, 1.003]))).toBe(false);
    expect(classChangeProven(facts(1, 2, [1.003, 1.003]), facts(0, null, [0.5, 1.5]))).toBe(false);
    // "C^1, not C^2" beside "C^0, not C^1", either way round.
    expect(classChangeProven(facts(1, 2, [1.01, 1.01]), facts(0, 1, [0.99, 0.99]))).toBe(true);
    expect(classChangeProven(facts(0, 1, [0.99, 0.99]), facts(1, 2, [1.01, 1.01]))).toBe(true);
    // Not C^2 proven below, C^2 above: the class changes, whatever C^1 does below.
    expect(classChangeProven(facts(0, 2, [0.99, 1.5]), facts(2, 3, [2.1, 2.1]))).toBe(true);
  });
});

describe('the sweep of the 4-point scheme', () => {
  const { points, boundaries } = runSweep(fourPoint, readRational('0')!, readRational('1/4')!, 21);
  it('reports the change near 0 as where the proof of C^1 ends, not as a class boundary', () => {
    expect(boundaries).toHaveLength(2);
    const [start, end] = boundaries;
    expect([start.below, start.above, start.proven]).toEqual([0, 1, false]);
    expect(start.lowX).toBeLessThan(PROOF_FROM);
    expect(start.highX).toBeGreaterThanOrEqual(PROOF_FROM);
    expect(classKind(start.atLow)).toBe('open');
    const text = boundaryText(start);
    expect(text).not.toContain('C⁰ | C¹');
    expect(text).toMatch(
      new RegExp(
        `^C¹ proven from ${start.high}; below it, C¹ is neither proven nor refuted \\(at ${start.low}: ` +
          'Hölder bounds \\[0\\.9927, 1\\.0028\\]; the search used its whole work\\): where the proof ends, ' +
          `not a class boundary, between ${start.low} and ${start.high} \\(`,
      ),
    );
    // The upper end w* is proven on both sides, and worded as before.
    expect([end.below, end.above, end.proven]).toEqual([1, 0, true]);
    expect(boundaryText(end)).toMatch(new RegExp(`^C¹ \\| C⁰ between ${end.low} and ${end.high} \\(0\\.1926`));
    expect(boundaryCount(boundaries)).toBe(
      '2 changes of the certified class located: 1 proven class boundary, ' +
        '1 where only what the analysis proves changes',
    );
  });
  it('shades the values near 0 as open, not as a C^0 region', () => {
    const regions = classRegions(plotOf(points, boundaries));
    expect(regions.map((r) => [r.continuity, r.kind])).toEqual([
      [0, 'settled'], // w = 0 itself, the hat function
      [0, 'open'],
      [1, 'settled'],
      [0, 'settled'],
    ]);
    const [hat, open] = regions;
    // Settled only at w = 0 itself: nothing was analysed between 0 and the boundary's low end, so
    // that gap is not claimed as C^0; open up to halfway through the boundary's bracket.
    expect([hat.x0, hat.x1, open.x0]).toEqual([0, 0, 0]);
    expect(open.x1).toBeCloseTo((boundaries[0].lowX + boundaries[0].highX) / 2, 12);
    expect(regions[2].x1).toBeCloseTo(W_STAR, 4);
  });
});

describe('the sweep of the ternary 4-point family', () => {
  it('reports both ends of the C^2 range (1/15, 1/9) as proven class boundaries', () => {
    const { points, boundaries } = runSweep(ternary, readRational('0')!, readRational('1/6')!, 13);
    expect(boundaries.map((b) => [b.below, b.above, b.proven])).toEqual([
      [1, 2, true],
      [2, 1, true],
    ]);
    expect(boundaries[0].highX - 1 / 15).toBeLessThanOrEqual(1e-4);
    expect(1 / 9 - boundaries[1].lowX).toBeLessThanOrEqual(1e-4);
    expect(boundaryText(boundaries[0])).toMatch(/^C¹ \| C² between /);
    expect(boundaryCount(boundaries)).toBe('2 class boundaries located');
    const regions = classRegions(plotOf(points, boundaries));
    expect(regions.map((r) => [r.continuity, r.kind])).toEqual([
      [1, 'settled'],
      [2, 'settled'],
      [1, 'settled'],
    ]);
  });
});
