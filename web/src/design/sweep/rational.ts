// Exact rationals for the sweep's parameter values: the values are equal exact steps between the
// typed ends, and the class boundaries are bisected exactly, so that the core gets each value as
// exact text ("-1/16", "3/320") and the located interval is exactly what was tested.

/** n/d in lowest terms, d > 0. */
export interface Rational {
  readonly n: bigint;
  readonly d: bigint;
}

const abs = (x: bigint): bigint => (x < 0n ? -x : x);

function gcd(a: bigint, b: bigint): bigint {
  let [x, y] = [abs(a), abs(b)];
  while (y !== 0n) [x, y] = [y, x % y];
  return x;
}

/** n/d reduced (d must not be 0). */
export function rational(n: bigint, d: bigint): Rational {
  if (d === 0n) throw new Error('division by zero');
  const g = gcd(n, d) || 1n;
  const sign = d < 0n ? -1n : 1n;
  return { n: (sign * n) / g, d: (sign * d) / g };
}

/** Longest text read (the values are typed by hand or written by the app). */
const MAX_TEXT = 100;
const DECIMAL = /^([+-]?)(\d*)(?:\.(\d*))?(?:e([+-]?\d{1,3}))?$/i;

function readDecimal(t: string): Rational | null {
  const m = DECIMAL.exec(t);
  if (!m || (m[2] === '' && (m[3] ?? '') === '')) return null;
  const digits = `${m[2]}${m[3] ?? ''}` || '0';
  const exponent = Number(m[4] ?? '0') - (m[3] ?? '').length;
  const n = BigInt(digits) * (m[1] === '-' ? -1n : 1n);
  return exponent >= 0 ? rational(n * 10n ** BigInt(exponent), 1n) : rational(n, 10n ** BigInt(-exponent));
}

/** "3", "-1/16", "0.0625", "1e-3", "1/2.5": a rational written plainly, or null. */
export function readRational(text: string): Rational | null {
  const t = text.trim();
  if (t.length === 0 || t.length > MAX_TEXT) return null;
  const [p, q, ...rest] = t.split('/');
  if (rest.length > 0) return null;
  const num = readDecimal(p);
  if (!num) return null;
  if (q === undefined) return num;
  const den = readDecimal(q);
  if (!den || den.n === 0n || /^[+-]/.test(q)) return null;
  return rational(num.n * den.d, num.d * den.n);
}

export const add = (a: Rational, b: Rational): Rational => rational(a.n * b.d + b.n * a.d, a.d * b.d);
export const sub = (a: Rational, b: Rational): Rational => rational(a.n * b.d - b.n * a.d, a.d * b.d);
export const scale = (a: Rational, p: bigint, q: bigint): Rational => rational(a.n * p, a.d * q);
export const negate = (a: Rational): Rational => ({ n: -a.n, d: a.d });
export const compare = (a: Rational, b: Rational): number => {
  const x = a.n * b.d - b.n * a.d;
  return x < 0n ? -1 : x > 0n ? 1 : 0;
};

/** The exact text the core reads: "n" or "n/d". */
export const rationalText = (r: Rational): string => (r.d === 1n ? String(r.n) : `${r.n}/${r.d}`);

/** The value as a double, for plotting (the values here have short numerators and denominators). */
export const toNumber = (r: Rational): number => Number(r.n) / Number(r.d);

/** `count` values from `lo` to `hi` inclusive in equal exact steps: lo + (hi - lo) j/(count - 1). */
export function equalSteps(lo: Rational, hi: Rational, count: number): Rational[] {
  const span = sub(hi, lo);
  const steps = BigInt(count - 1);
  return Array.from({ length: count }, (_, j) => add(lo, scale(span, BigInt(j), steps)));
}
