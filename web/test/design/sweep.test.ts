import { describe, expect, it } from 'vitest';
import { coreReads } from '../../src/design/sweep/core-values';
import { SweepClient, type SweepWorkerLike } from '../../src/design/sweep/sweep-client';
import { classRegions } from '../../src/design/sweep/sweep-plot';
import type { FromSweepWorker, SweepRequest } from '../../src/design/sweep/sweep-protocol';
import {
  type Analyser,
  bisectionPoint,
  locateBoundary,
  MAX_BISECTION_STEPS,
  runSweep,
  type SweepPoint,
  sweepProblem,
} from '../../src/design/sweep/sweep-run';
import { refusedNote } from '../../src/design/sweep/sweep-section';
import {
  add,
  compare,
  equalSteps,
  type Rational,
  rational,
  rationalText,
  readRational,
  scale,
  sub,
  toNumber,
} from '../../src/ui/rational';

describe('exact parameter values', () => {
  it('reads integers, fractions, decimals and e-notation exactly', () => {
    const text = (t: string): string | null => {
      const r = readRational(t);
      return r ? rationalText(r) : null;
    };
    expect(text('-1/16')).toBe('-1/16');
    expect(text('0.0625')).toBe('1/16');
    expect(text('1e-3')).toBe('1/1000');
    expect(text('2/4')).toBe('1/2');
    expect(text('1/2.5')).toBe('2/5');
    expect(text('.5')).toBe('1/2');
    for (const bad of ['', '1/0', '1/-2', 'x', '1//2', '0x10', 'Infinity', '1e9999', '.', '-'])
      expect(text(bad)).toBeNull();
  });
  it('makes equal exact steps, both ends included', () => {
    const v = equalSteps(readRational('-1/16')!, readRational('1/4')!, 101).map(rationalText);
    expect(v).toHaveLength(101);
    expect(v[0]).toBe('-1/16');
    expect(v[100]).toBe('1/4');
    expect(v[20]).toBe('0'); // -1/16 + 20 * (5/16)/100
    expect(v[1]).toBe('-19/320');
  });
  it('refuses ranges that are empty, reversed, too long or too short', () => {
    const r = readRational;
    expect(sweepProblem(r('0'), r('1'), 101)).toBeNull();
    expect(sweepProblem(r('1'), r('0'), 101)).toMatch(/below/);
    expect(sweepProblem(r('0'), r('1'), 10_001)).toMatch(/from 2 to 10,000/);
    expect(sweepProblem(r('0'), r('1'), 1)).toMatch(/from 2 to 10,000/);
    expect(sweepProblem(r('0'), r('1'), 2.5)).toMatch(/whole number/);
    expect(sweepProblem(null, r('1'), 5)).toMatch(/lower end/);
  });
  it('writes long runs of zeros as an exponent, which reads back exactly', () => {
    const big = rational(25n * 10n ** 306n, 3n);
    expect(rationalText(big)).toBe('25e306/3');
    expect(readRational(rationalText(big))).toEqual(big);
    expect(rationalText(rational(1n, 10n ** 9n))).toBe('1/1000000000');
    expect(rationalText(rational(-(10n ** 10n), 1n))).toBe('-1e10');
    expect(rationalText(rational(0n, 1n))).toBe('0');
  });
  it('gives the nearest double, or an infinity, for values of any length', () => {
    expect(toNumber(rational(10n ** 400n, 3n * 10n ** 399n))).toBeCloseTo(10 / 3, 14);
    expect(toNumber(rational(10n ** 400n, 1n))).toBe(Infinity);
    expect(toNumber(rational(-(10n ** 400n), 7n))).toBe(-Infinity);
    expect(toNumber(rational(1n, 10n ** 400n))).toBe(0);
    expect(toNumber(rational(-1n, 16n))).toBe(-0.0625);
  });
  it('refuses ends beyond the doubles and values the core cannot read, and takes 0 to 1e308', () => {
    const r = readRational;
    // Before: 21 NaN attributes in the plot, and "longer than 256 characters" at 4 of 5 values.
    expect(sweepProblem(r('-1e400'), r('1'), 5)).toMatch(/lower end is beyond ±1.8e308/);
    expect(sweepProblem(r('-1e300'), r('1'), 5)).toMatch(/need numbers of 301 digits, more than the core reads/);
    expect(sweepProblem(r('0'), r('1e308'), 5)).toBeNull();
    const values = equalSteps(r('0')!, r('1e308')!, 5);
    expect(values.map(rationalText)).toEqual(['0', '25e306', '5e307', '75e306', '1e308']);
    expect(values.every(coreReads)).toBe(true);
  });
});

/** The facts of a settled class C^0, not C^1, without bounds: the stand-ins start from these. */
const SETTLED = {
  holderLower: null,
  holderUpper: null,
  sobolev: 1.5,
  continuity: 0,
  notContinuity: 1,
  workLimited: false,
  stoppedEarly: false,
  label: 'C⁰, not C¹',
  error: null,
};

// A stand-in analyser with known class boundaries: C^1 on (0, w*), C^0 elsewhere, w* = 0.1927292493.
const W_STAR = 0.1927292493;
const stepAnalyser =
  (calls: string[]): Analyser =>
  (value) => {
    calls.push(value);
    const [p, q = '1'] = value.split('/');
    const x = Number(p) / Number(q);
    const c = x > 0 && x < W_STAR ? 1 : 0;
    return { ...SETTLED, holderLower: 1 + c, holderUpper: 1 + c, continuity: c, notContinuity: c + 1, label: `C^${c}` };
  };

describe('the sweep', () => {
  it('analyses every value and locates each class change to 1e-4, exactly', () => {
    const calls: string[] = [];
    const progress: number[] = [];
    const found = runSweep(stepAnalyser(calls), readRational('-1/16')!, readRational('1/4')!, 6, {
      onPoint: (_p, done) => progress.push(done),
    });
    expect(progress).toEqual([1, 2, 3, 4, 5, 6]);
    expect(found.points.map((p) => p.continuity)).toEqual([0, 0, 1, 1, 1, 0]);
    expect(found.boundaries).toHaveLength(2);
    const [up, down] = found.boundaries;
    expect([up.below, up.above, down.below, down.above]).toEqual([0, 1, 1, 0]);
    for (const b of found.boundaries) {
      const lo = readRational(b.low)!;
      const hi = readRational(b.high)!;
      // The exact interval is at most 1e-4 wide.
      expect((hi.n * lo.d - lo.n * hi.d) * 10_000n <= hi.d * lo.d).toBe(true);
    }
    expect(up.lowX <= 0 && up.highX > 0).toBe(true);
    expect(down.lowX < W_STAR && down.highX >= W_STAR).toBe(true);
    // Every value the analyser saw is exact text of the kind the core reads.
    for (const c of calls) expect(c).toMatch(/^-?\d+(\/\d+)?$/);
  });
});

describe('the bisection of a class boundary', () => {
  /** Exact values of any length (readRational takes 100 characters, what a person types). */
  const q = (text: string): Rational => {
    const [n, d = '1'] = text.split('/');
    return /^-?\d+$/.test(n) && /^\d+$/.test(d) ? rational(BigInt(n), BigInt(d)) : readRational(text)!;
  };
  /** A class that changes exactly at `at` (1 below, 0 from it on), and the values it was asked. */
  function located(at: string, lo: string, hi: string) {
    const tried: string[] = [];
    const analyse: Analyser = (value) => {
      tried.push(value);
      const c = compare(q(value), q(at)) < 0 ? 1 : 0;
      return { ...SETTLED, holderLower: 1, holderUpper: 1, continuity: c, notContinuity: c + 1 };
    };
    const side = (value: string, continuity: number): SweepPoint => ({ ...analyse(value), value, x: 0, continuity });
    const [below, above] = [side(lo, 1), side(hi, 0)];
    tried.length = 0;
    const b = locateBoundary(analyse, below, above, q(lo), q(hi));
    const brackets = compare(q(b.low), q(at)) < 0 && compare(q(at), q(b.high)) <= 0;
    return { b, tried: tried.length, brackets };
  }

  /** Plain halving of [lo, hi] around a change at `at`, to 1e-4: what the sweep did before its cap. */
  function halved(at: string, lo: string, hi: string): string[] {
    let [a, b] = [q(lo), q(hi)];
    while (compare(sub(b, a), rational(1n, 10_000n)) > 0) {
      const mid = scale(add(a, b), 1n, 2n);
      if (compare(mid, q(at)) < 0) a = mid;
      else b = mid;
    }
    return [rationalText(a), rationalText(b)];
  }

  it('splits a range too wide for halving by magnitude, as the core does (tens of steps, not a thousand)', () => {
    // The 4-point scheme's boundary near w = 0.19 between w = 0 and 2.5e307: about 1040 halvings.
    let r = located('0.19273', '0', '2.5e307');
    expect(r.b.withinTolerance && r.brackets).toBe(true);
    expect(r.tried).toBeLessThanOrEqual(MAX_BISECTION_STEPS);
    r = located('-0.19273', '-2.5e307', '0');
    expect(r.b.withinTolerance && r.brackets && r.tried <= MAX_BISECTION_STEPS).toBe(true);
    r = located('3/7', '-2.5e307', '2.5e307');
    expect(r.b.withinTolerance && r.brackets && r.tried <= MAX_BISECTION_STEPS).toBe(true);
    r = located('1000000000000.3333', '0', '2.5e307');
    expect(r.b.withinTolerance && r.brackets && r.tried <= MAX_BISECTION_STEPS).toBe(true);
    // Where halving finishes in the steps, it is what is done: the brackets plain halving gives.
    r = located('0.19273', '1/8', '1/4');
    expect([r.b.low, r.b.high, r.tried]).toEqual(['3157/16384', '1579/8192', 11]);
    r = located('1', '1/10', '10');
    expect([r.b.low, r.b.high]).toEqual(halved('1', '1/10', '10'));
  });

  it('asks the core only values it can read, and keeps the bracket where the next would not be', () => {
    const tried: string[] = [];
    const analyse: Analyser = (value) => {
      tried.push(value);
      return stepAnalyser([])(value);
    };
    const side = (value: string, continuity: number): SweepPoint => ({ ...analyse(value), value, x: 0, continuity });
    // 0 to 2.5e307: split by magnitude at readable powers (1e154, not 2^511's 154 digits).
    const [zero, far] = [side('0', 1), side('25e306', 0)];
    tried.length = 0;
    const b = locateBoundary(analyse, zero, far, q('0'), q('25e306'));
    expect(b.withinTolerance).toBe(true);
    expect(tried.every((t) => coreReads(q(t)))).toBe(true);
    expect(tried[0]).toBe('1e154');
    // Two neighbours of 151 digits: their midpoint has more than the core reads, so none is asked.
    const lo = `1${'0'.repeat(149)}1`;
    const hi = `1${'0'.repeat(149)}3`;
    const [below, above] = [side(lo, 1), side(hi, 0)];
    tried.length = 0;
    const kept = locateBoundary(analyse, below, above, q(lo), q(hi));
    expect(tried).toEqual([]);
    expect([kept.low, kept.high, kept.withinTolerance]).toEqual([lo, hi, false]);
  });

  it('stops after MAX_BISECTION_STEPS values and says the bracket is wider than 1e-4', () => {
    const r = located(`3${'0'.repeat(300)}1/3`, '0', `4${'0'.repeat(301)}`);
    expect(r.tried).toBe(MAX_BISECTION_STEPS);
    expect(r.b.withinTolerance).toBe(false);
    expect(r.brackets).toBe(true);
    for (const [lo, hi] of [
      ['0', '1'],
      ['-1', '0'],
      ['0', '5'],
      ['-5', '0'],
      ['-5', '7'],
    ]) {
      const m = bisectionPoint(q(lo), q(hi));
      expect(compare(q(lo), m) < 0 && compare(m, q(hi)) < 0).toBe(true);
    }
  });
});

describe('the finished sweep', () => {
  it('says why values have no analysis, and nothing when every value has one', () => {
    const point = (value: string, error: string | null): SweepPoint => ({
      ...SETTLED,
      value,
      x: 0,
      sobolev: null,
      continuity: -1,
      notContinuity: null,
      label: '',
      error,
    });
    expect(refusedNote([point('0', null), point('1', null)])).toBe('');
    const why = 'the weights overflow';
    expect(refusedNote([point('0', why), point('1', why)])).toBe(` No analysis at every value: at 0, ${why}`);
    expect(refusedNote([point('0', null), point('1', why)])).toBe(` No analysis at 1 of 2 values: at 1, ${why}`);
  });
});

/** A worker that records what it is sent and lets the test answer. */
class FakeWorker implements SweepWorkerLike {
  sent: SweepRequest[] = [];
  terminated = false;
  onmessage: ((e: MessageEvent<FromSweepWorker>) => void) | null = null;
  onerror: ((e: Event) => void) | null = null;
  postMessage(m: SweepRequest): void {
    this.sent.push(m);
  }
  terminate(): void {
    this.terminated = true;
  }
  say(m: FromSweepWorker): void {
    this.onmessage?.({ data: m } as MessageEvent<FromSweepWorker>);
  }
}

const JOB = {
  arity: 2,
  coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'],
  first: -3,
  lo: '0',
  hi: '1/4',
  count: 3,
};
const POINT: SweepPoint = { ...SETTLED, value: '0', x: 0, holderLower: 1, holderUpper: 1 };

describe('the sweep protocol', () => {
  it('forwards progress, boundaries and the end of one sweep', () => {
    const workers: FakeWorker[] = [];
    const client = new SweepClient(() => {
      workers.push(new FakeWorker());
      return workers[workers.length - 1];
    });
    const log: string[] = [];
    client.start(JOB, {
      onPoint: (_p, done, total) => log.push(`point ${done}/${total}`),
      onBoundary: (b) => log.push(`boundary ${b.low}`),
      onDone: () => log.push('done'),
      onError: (m) => log.push(`error ${m}`),
    });
    const w = workers[0];
    const id = w.sent[0].id;
    expect(w.sent[0]).toMatchObject({ type: 'sweep', ...JOB });
    w.say({ type: 'ready' });
    w.say({ type: 'point', id, point: POINT, done: 1, total: 3 });
    const ends = { proven: true, atLow: POINT, atHigh: { ...POINT, continuity: 1, notContinuity: 2 } };
    const boundary = {
      low: '0',
      high: '1/10000',
      lowX: 0,
      highX: 1e-4,
      below: 0,
      above: 1,
      withinTolerance: true,
      ...ends,
    };
    w.say({ type: 'boundary', id, boundary });
    w.say({ type: 'done', id, valuesMs: 4, ms: 5 });
    expect(log).toEqual(['point 1/3', 'boundary 0', 'done']);
    expect(client.running).toBe(false);
  });
  it('cancels by terminating the worker; a stopped sweep reports nothing more; the next gets a fresh worker', () => {
    const workers: FakeWorker[] = [];
    const client = new SweepClient(() => {
      workers.push(new FakeWorker());
      return workers[workers.length - 1];
    });
    const log: string[] = [];
    const handlers = {
      onPoint: (p: { value: string }) => log.push(p.value),
      onBoundary: () => log.push('b'),
      onDone: () => log.push('done'),
      onError: (m: string) => log.push(m),
    };
    client.start(JOB, handlers);
    const first = workers[0];
    client.cancel();
    expect(first.terminated).toBe(true);
    expect(client.running).toBe(false);
    first.say({ type: 'point', id: first.sent[0].id, point: POINT, done: 1, total: 3 });
    client.start({ ...JOB, count: 5 }, handlers);
    client.start({ ...JOB, count: 7 }, handlers); // replaces the one just started
    expect(workers).toHaveLength(3);
    expect(workers[1].terminated).toBe(true);
    const last = workers[2];
    last.say({ type: 'error', id: last.sent[0].id, message: 'refused' });
    expect(log).toEqual(['refused']);
  });
  it('reports a crashed worker as an error and recovers on the next sweep', () => {
    const workers: FakeWorker[] = [];
    const client = new SweepClient(() => {
      workers.push(new FakeWorker());
      return workers[workers.length - 1];
    });
    const errors: string[] = [];
    const handlers = {
      onPoint: () => {},
      onBoundary: () => {},
      onDone: () => {},
      onError: (m: string) => errors.push(m),
    };
    client.start(JOB, handlers);
    workers[0].onerror?.({ preventDefault() {} } as Event);
    expect(errors[0]).toMatch(/stopped unexpectedly/);
    client.start(JOB, handlers);
    expect(workers).toHaveLength(2);
    expect(workers[1].sent).toHaveLength(1);
  });
});

describe('the class regions of the plot', () => {
  const pt = (x: number, continuity: number) => ({
    ...POINT,
    value: String(x),
    x,
    continuity,
    notContinuity: continuity + 1,
  });
  it('splits at the located boundaries, else halfway between values, and merges equal classes', () => {
    const [atLow, atHigh] = [pt(0.1, 0), pt(0.1001, 1)];
    const regions = classRegions({
      lo: 0,
      hi: 1,
      points: [pt(0, 0), pt(0.25, 1), pt(0.5, 1), pt(0.75, 2), pt(1, 2)],
      boundaries: [
        { low: '1/10', high: '1001/10000', lowX: 0.1, highX: 0.1001, below: 0, above: 1, withinTolerance: true },
      ].map((b) => ({ ...b, proven: true, atLow, atHigh })),
      references: [],
      current: null,
      name: 'w',
    });
    expect(regions.map((r) => r.continuity)).toEqual([0, 1, 2]);
    expect(regions[0]).toEqual({ x0: 0, x1: 0.10005, continuity: 0, kind: 'settled' });
    expect(regions[1].x0).toBe(0.10005);
    // No boundary was located between 0.5 and 0.75 here: the edge is halfway.
    expect(regions[1].x1).toBe(0.625);
    expect(regions[2]).toEqual({ x0: 0.625, x1: 1, continuity: 2, kind: 'settled' });
  });
});
