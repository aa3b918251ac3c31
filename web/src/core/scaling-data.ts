// The numbers behind the scaling-function plot, without the core: which cascade level to use, the
// abscissae of the grid, the positions of divided differences. Plain arrays in and out.

/** Most values per curve drawn as SVG; beyond it a lower level is used (exact at its own points). */
export const MAX_PLOT_POINTS = 6000;

/** Values the cascade makes at level L over a support of this width: width a^L + 1. */
export function cascadeCount(width: number, arity: number, level: number): number {
  return Math.floor(width * arity ** level) + 1;
}

/**
 * The level to draw: the wanted one, or the highest below it whose grid fits in `max` points.
 * Dropping levels is the decimation: for an interpolatory mask the values at level L - 1 are exactly
 * every a-th value of level L.
 */
export function plotLevel(width: number, arity: number, wanted: number, max = MAX_PLOT_POINTS): number {
  let l = Math.max(0, Math.floor(wanted));
  while (l > 0 && cascadeCount(width, arity, l) > max) l--;
  return l;
}

/** The grid of `scalingGrid(L)` = [i_min, a^L, count]: x_j = (i_min + j) / a^L, in coarse units. */
export function gridXs(grid: ArrayLike<number>): Float64Array {
  const [iMin, scale, count] = [grid[0], grid[1], grid[2]];
  const xs = new Float64Array(count);
  for (let j = 0; j < count; j++) xs[j] = (iMin + j) / scale;
  return xs;
}

/**
 * Abscissae of the core's divided differences (zero-extended): order 1 has count + 1 values, value j
 * between x_{j-1} and x_j; order 2 has count values, value j centred at x_j.
 */
export function differenceXs(grid: ArrayLike<number>, order: 1 | 2): Float64Array {
  const [iMin, scale, count] = [grid[0], grid[1], grid[2]];
  if (order === 2) return gridXs(grid);
  const xs = new Float64Array(count + 1);
  for (let j = 0; j <= count; j++) xs[j] = (iMin + j - 0.5) / scale;
  return xs;
}

/** max |v| h: for second differences, the largest jump of the first derivative across one cell. */
export function maxScaled(values: ArrayLike<number>, h: number): number {
  let m = 0;
  for (let i = 0; i < values.length; i++) m = Math.max(m, Math.abs(values[i]));
  return m * h;
}

/** The arities drawn: the scheme's own first, then the overlay, each once, dropping those that make no scheme. */
export function curveArities(arity: number, overlay: readonly number[], valid: (a: number) => boolean): number[] {
  const out: number[] = [];
  for (const a of [arity, ...overlay]) if (!out.includes(a) && valid(a)) out.push(a);
  return out.sort((x, y) => x - y);
}

function gcd(a: number, b: number): number {
  a = Math.abs(a);
  b = Math.abs(b);
  while (b) [a, b] = [b, a % b];
  return a;
}

/** k / d in lowest terms: "-7/4", "2", "0". */
export function ratioText(k: number, d: number): string {
  if (k === 0) return '0';
  const g = gcd(k, d);
  const [n, m] = [k / g, d / g];
  return m === 1 ? String(n) : `${n}/${m}`;
}

/** The support of φ for a mask p_first..p_last: [first/(a-1), last/(a-1)] (the fixed points of the cascade). */
export function maskSupport(first: number, count: number, arity: number): [string, string] {
  return [ratioText(first, arity - 1), ratioText(first + count - 1, arity - 1)];
}

/** "-7/243" or "3" (the core's exact texts) as a numerator and a positive denominator, or null. */
function exactParts(t: string): [bigint, bigint] | null {
  const m = /^(-?\d+)(?:\/(\d+))?$/.exec(t);
  if (!m) return null;
  const d = BigInt(m[2] ?? '1');
  return d === 0n ? null : [BigInt(m[1]), d];
}

/**
 * Whether the mask p_first, p_first+1, ... (the core's exact texts) satisfies the first sum rule:
 * the coefficients of each phase r sum to 1, sum_j p_{r + a j} = 1 for r = 0 .. a-1. Without it the
 * cascade does not converge (the scheme does not even reproduce constants) and there is no scaling
 * function: the plot must not call the cascade φ. False for a coefficient that is not exact text.
 */
export function hasSumRule(first: number, coefficients: readonly string[], arity: number): boolean {
  const sums = Array.from({ length: arity }, (): [bigint, bigint] => [0n, 1n]);
  for (let i = 0; i < coefficients.length; i++) {
    const p = exactParts(coefficients[i]);
    if (!p) return false;
    const r = (((first + i) % arity) + arity) % arity;
    const [n, d] = sums[r];
    sums[r] = [n * p[1] + p[0] * d, d * p[1]];
  }
  return sums.every(([n, d]) => n === d);
}
