// The smoothness sweep itself, as plain computation over an analyser: the certified analysis at
// `count` equal exact steps of the parameter, then each change of the certified class between two
// neighbours bisected (exactly) until the interval holding it is at most 1e-4 wide. Runs in the
// sweep worker; a test gives it a stand-in analyser.

import { formatCount } from '../../ui/format';
import { add, compare, equalSteps, type Rational, rational, rationalText, scale, sub, toNumber } from './rational';

/** Most values of one sweep, and fewest. */
export const MAX_SWEEP_COUNT = 10_000;
export const MIN_SWEEP_COUNT = 2;
const MAX_COUNT_TEXT = formatCount(MAX_SWEEP_COUNT);
/** Width to which a class boundary is located. */
export const BOUNDARY_WIDTH = rational(1n, 10_000n);

/** The analysis at one parameter value, as the plot needs it. */
export interface SweepPoint {
  /** The value, exact ("3/320"). */
  readonly value: string;
  /** The value as a double (the plot's x). */
  readonly x: number;
  readonly holderLower: number | null;
  readonly holderUpper: number | null;
  readonly sobolev: number | null;
  /** Largest m with C^m certified; -1 when not even continuity is. */
  readonly continuity: number;
  /** The class in words, as the analysis panel shows it. */
  readonly label: string;
  /** Why there is no analysis at this value (the core's message), or null. */
  readonly error: string | null;
}

/** A change of the certified class inside [low, high] (exact ends, high - low <= 1e-4). */
export interface SweepBoundary {
  readonly low: string;
  readonly high: string;
  readonly lowX: number;
  readonly highX: number;
  /** Certified continuity at `low` and at `high`. */
  readonly below: number;
  readonly above: number;
}

/** What the analyser does at one exact value (the text is what the core reads). */
export type Analyser = (value: string) => Omit<SweepPoint, 'value' | 'x'>;

export interface SweepCallbacks {
  /** After each value of the equal steps (done of total). */
  readonly onPoint?: (p: SweepPoint, done: number, total: number) => void;
  /** After each located boundary. */
  readonly onBoundary?: (b: SweepBoundary) => void;
}

function pointAt(analyse: Analyser, v: Rational): SweepPoint {
  const value = rationalText(v);
  return { value, x: toNumber(v), ...analyse(value) };
}

/** The class change between `lo` and `hi` (neighbours with different continuity), bisected. */
export function locateBoundary(analyse: Analyser, lo: SweepPoint, hi: SweepPoint, loV: Rational, hiV: Rational) {
  let [a, b, ca, cb] = [loV, hiV, lo.continuity, hi.continuity];
  while (compare(sub(b, a), BOUNDARY_WIDTH) > 0) {
    const mid = scale(add(a, b), 1n, 2n);
    const c = pointAt(analyse, mid).continuity;
    // Keep the half whose ends still differ (the side of `a` first: the lowest change is found).
    if (c !== ca) [b, cb] = [mid, c];
    else [a, ca] = [mid, c];
  }
  const boundary: SweepBoundary = {
    low: rationalText(a),
    high: rationalText(b),
    lowX: toNumber(a),
    highX: toNumber(b),
    below: ca,
    above: cb,
  };
  return boundary;
}

/** Why (lo, hi, count) is not a sweep, or null. */
export function sweepProblem(lo: Rational | null, hi: Rational | null, count: number): string | null {
  if (!lo) return 'the lower end is not a number (write p/q or a decimal)';
  if (!hi) return 'the upper end is not a number (write p/q or a decimal)';
  if (compare(lo, hi) >= 0) return 'the lower end must be below the upper end';
  if (!Number.isInteger(count) || count < MIN_SWEEP_COUNT || count > MAX_SWEEP_COUNT)
    return `the number of values must be a whole number from ${MIN_SWEEP_COUNT} to ${MAX_COUNT_TEXT}`;
  return null;
}

/** The whole sweep: every value, then every boundary. */
export function runSweep(
  analyse: Analyser,
  lo: Rational,
  hi: Rational,
  count: number,
  cb: SweepCallbacks = {},
): { points: SweepPoint[]; boundaries: SweepBoundary[] } {
  const values = equalSteps(lo, hi, count);
  const points: SweepPoint[] = [];
  values.forEach((v, i) => {
    const p = pointAt(analyse, v);
    points.push(p);
    cb.onPoint?.(p, i + 1, count);
  });
  const boundaries: SweepBoundary[] = [];
  for (let i = 1; i < points.length; i++) {
    if (points[i].continuity === points[i - 1].continuity) continue;
    const b = locateBoundary(analyse, points[i - 1], points[i], values[i - 1], values[i]);
    boundaries.push(b);
    cb.onBoundary?.(b);
  }
  return { points, boundaries };
}
