// The smoothness sweep itself, as plain computation over an analyser: the certified analysis at
// `count` equal exact steps of the parameter, then each change of the certified class between two
// neighbours bisected (exactly) until the interval holding it is at most 1e-4 wide, or 64 values
// were analysed (as the core's `boundaries` does: a range too wide for halving to finish in the
// steps left is split by magnitude until it is not). Runs in the sweep worker; a test gives it a stand-in analyser.
// Each boundary keeps the analyses at its two ends, and says whether the class itself changes there or
// only what the analysis can prove (sweep-class.ts).

import { formatCount } from '../../ui/format';
import {
  add,
  compare,
  equalSteps,
  negate,
  type Rational,
  rational,
  rationalText,
  scale,
  sub,
  toNumber,
} from '../../ui/rational';
import { CORE_DIGITS, CORE_EXPONENT, coreReads, textSize } from './core-values';
import { classChangeProven } from './sweep-class';

/** Most values of one sweep, and fewest. */
export const MAX_SWEEP_COUNT = 10_000;
export const MIN_SWEEP_COUNT = 2;
const MAX_COUNT_TEXT = formatCount(MAX_SWEEP_COUNT);
/** Width to which a class boundary is located. */
export const BOUNDARY_WIDTH = rational(1n, 10_000n);
/**
 * Most values analysed to locate one boundary (the core's MAX_BISECTION_STEPS): enough for 1e-4
 * anywhere up to about 1e12; a boundary farther out keeps the bracket these steps leave.
 */
export const MAX_BISECTION_STEPS = 64;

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
  /**
   * Smallest j with "not C^j" certified (0 for a mask that does not converge), or null. The class
   * is settled when j = continuity + 1; otherwise C^(continuity+1) is neither proven nor refuted.
   */
  readonly notContinuity: number | null;
  /** Whether the bounds' search used its whole fixed work, leaving them apart (more time would not help). */
  readonly workLimited: boolean;
  /** Whether the analysis ran out of time (the bounds hold, but are not tight). */
  readonly stoppedEarly: boolean;
  /** The class in words, as the analysis panel shows it. */
  readonly label: string;
  /** Why there is no analysis at this value (the core's message), or null. */
  readonly error: string | null;
}

/**
 * A change of the certified class inside [low, high] (exact ends, high - low <= 1e-4 unless
 * withinTolerance says): of the class itself when `proven`, else only of what the analysis proves.
 */
export interface SweepBoundary {
  readonly low: string;
  readonly high: string;
  readonly lowX: number;
  readonly highX: number;
  /** Certified continuity at `low` and at `high`. */
  readonly below: number;
  readonly above: number;
  /** Whether high - low is at most 1e-4 (false when MAX_BISECTION_STEPS ran out first). */
  readonly withinTolerance: boolean;
  /**
   * Whether the class itself changes: C^m (m = max(below, above)) is proven on one side and
   * refuted on the other. False where the other side leaves C^m open (classChangeProven).
   */
  readonly proven: boolean;
  /** The analyses at `low` and at `high`. */
  readonly atLow: SweepPoint;
  readonly atHigh: SweepPoint;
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
  let [a, b, pa, pb] = [loV, hiV, lo, hi];
  for (let step = 0; step < MAX_BISECTION_STEPS && compare(sub(b, a), BOUNDARY_WIDTH) > 0; step++) {
    // Halving while it can still reach 1e-4 in the steps left (every such range is bisected as
    // before the cap), by magnitude beyond.
    const reach = scale(BOUNDARY_WIDTH, 1n << BigInt(MAX_BISECTION_STEPS - step), 1n);
    const mid = compare(sub(b, a), reach) <= 0 ? scale(add(a, b), 1n, 2n) : bisectionPoint(a, b);
    // A point the core cannot read (a power of two of 300 digits between 0 and 1e308): the bracket stays.
    if (!coreReads(mid)) break;
    const p = pointAt(analyse, mid);
    // Keep the half whose ends still differ (the side of `a` first: the lowest change is found).
    if (p.continuity !== pa.continuity) [b, pb] = [mid, p];
    else [a, pa] = [mid, p];
  }
  const boundary: SweepBoundary = {
    low: rationalText(a),
    high: rationalText(b),
    lowX: toNumber(a),
    highX: toNumber(b),
    below: pa.continuity,
    above: pb.continuity,
    withinTolerance: compare(sub(b, a), BOUNDARY_WIDTH) <= 0,
    proven: classChangeProven(pa, pb),
    atLow: pa,
    atHigh: pb,
  };
  return boundary;
}

const ONE = rational(1n, 1n);
const FOUR = rational(4n, 1n);
const bits = (x: bigint): number => (x === 0n ? 0 : x.toString(2).length);

/** floor(log2 q) for q >= 1. */
function floorLog2(q: Rational): number {
  const e = Math.max(bits(q.n) - bits(q.d), 0);
  return q.n >= q.d << BigInt(e) ? e : Math.max(e - 1, 0);
}

/**
 * 2^m, or beyond what the core reads in a value (2^333 has 101 digits), the power of ten nearest
 * to it ("1e154" for 2^511) if that too lies strictly between `small` and `large`: the web's
 * values go to the core as text, where the core's own sweep splits at 2^m in rationals.
 */
function readablePower(m: number, small: Rational, large: Rational): Rational {
  const two = rational(1n << BigInt(m), 1n);
  if (coreReads(two)) return two;
  const ten = rational(10n ** BigInt(Math.round(m * Math.LOG10E * Math.LN2)), 1n);
  return compare(small, ten) < 0 && compare(ten, large) < 0 ? ten : two;
}

/**
 * Where to split [lo, hi] (lo < hi) too wide for halving to finish in the steps left, as the
 * core's sweep does: the midpoint, unless the ends' magnitudes differ by more than a factor 4
 * beyond 1, where halving takes a step for each power of two (a thousand for [0, 1e300]). There
 * it is 0 when the ends have opposite signs, else the power of two at about the geometric mean of
 * the magnitudes (the smaller taken as at least 1).
 */
export function bisectionPoint(lo: Rational, hi: Rational): Rational {
  if (lo.n < 0n && hi.n > 0n) {
    if (compare(negate(lo), FOUR) > 0 || compare(hi, FOUR) > 0) return rational(0n, 1n);
  } else if (hi.n > 0n || lo.n < 0n) {
    const [near, large] = hi.n > 0n ? [lo, hi] : [negate(hi), negate(lo)];
    const small = compare(near, ONE) > 0 ? near : ONE;
    if (compare(large, scale(small, 4n, 1n)) > 0) {
      // floor(log2) of the two differ by 2 or more: 2^m lies strictly between them.
      const m = Math.ceil((floorLog2(small) + floorLog2(large)) / 2);
      const power = readablePower(m, small, large);
      return hi.n > 0n ? power : negate(power);
    }
  }
  return scale(add(lo, hi), 1n, 2n);
}

/** Why (lo, hi, count) is not a sweep, or null. */
export function sweepProblem(lo: Rational | null, hi: Rational | null, count: number): string | null {
  if (!lo) return 'the lower end is not a number (write p/q or a decimal)';
  if (!hi) return 'the upper end is not a number (write p/q or a decimal)';
  if (compare(lo, hi) >= 0) return 'the lower end must be below the upper end';
  if (!Number.isInteger(count) || count < MIN_SWEEP_COUNT || count > MAX_SWEEP_COUNT)
    return `the number of values must be a whole number from ${MIN_SWEEP_COUNT} to ${MAX_COUNT_TEXT}`;
  for (const [end, v] of [
    ['lower', lo],
    ['upper', hi],
  ] as const) {
    if (!Number.isFinite(toNumber(v)))
      return `the ${end} end is beyond ±1.8e308, the largest number the plot can place`;
  }
  if (!Number.isFinite(toNumber(hi) - toNumber(lo)))
    return 'the range is wider than 1.8e308, more than the plot can place';
  // Every value goes to the core as exact text; one it cannot read would be a value without analysis.
  const unread = equalSteps(lo, hi, count).find((v) => !coreReads(v));
  if (unread) {
    const { digits, exponent } = textSize(unread);
    const size = exponent > CORE_EXPONENT ? `an exponent of ${exponent}` : `numbers of ${digits} digits`;
    return (
      `the values in equal steps from ${rationalText(lo)} to ${rationalText(hi)} need ${size}, more than the core ` +
      `reads (${CORE_DIGITS} digits, exponents up to ${CORE_EXPONENT}): choose ends nearer in size, or fewer digits`
    );
  }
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
