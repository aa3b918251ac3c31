// Exact rationals read from and written as plain text ("-1/16", "0.0625", "25e306/3"): the sweep's
// parameter values (equal exact steps between the typed ends, boundaries bisected exactly, each
// given to the core as exact text) and the whole numbers of links and fields (url-values.ts).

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

/** Trailing zeros from which an integer is written `me<k>`: "25e306", not 308 digits. */
const ZEROS_AS_EXPONENT = 10;

/** An integer's exact text, a long run of trailing zeros as an exponent. */
function integerText(x: bigint): string {
  const text = String(x);
  const zeros = text.length - text.replace(/0+$/, '').length;
  return zeros >= ZEROS_AS_EXPONENT && zeros < text.length ? `${text.slice(0, -zeros)}e${zeros}` : text;
}

/** The exact text the core reads: "n" or "n/d" ("3/320", "25e306/3"). */
export const rationalText = (r: Rational): string =>
  r.d === 1n ? integerText(r.n) : `${integerText(r.n)}/${integerText(r.d)}`;

const bitLength = (x: bigint): number => (x === 0n ? 0 : (x < 0n ? -x : x).toString(2).length);

/**
 * The value as a double, for plotting: within a few units of the last place (the nearest while
 * numerator and denominator are under 2^1000), or +-Infinity beyond the doubles' range. One too
 * long for a double (1e400/3e399) is cut to its leading 64 bits, the power of two put back after
 * the division.
 */
export function toNumber(r: Rational): number {
  const [nBits, dBits] = [bitLength(r.n), bitLength(r.d)];
  if (nBits <= 1000 && dBits <= 1000) return Number(r.n) / Number(r.d);
  const [nCut, dCut] = [Math.max(nBits - 64, 0), Math.max(dBits - 64, 0)];
  const lead = Number(r.n >> BigInt(nCut)) / Number(r.d >> BigInt(dCut));
  // In two factors, so that 2^k beyond the doubles does not lose a result within them.
  const k = nCut - dCut;
  const half = Math.trunc(k / 2);
  return lead * 2 ** half * 2 ** (k - half);
}

/** `count` values from `lo` to `hi` inclusive in equal exact steps: lo + (hi - lo) j/(count - 1). */
export function equalSteps(lo: Rational, hi: Rational, count: number): Rational[] {
  const span = sub(hi, lo);
  const steps = BigInt(count - 1);
  return Array.from({ length: count }, (_, j) => add(lo, scale(span, BigInt(j), steps)));
}
