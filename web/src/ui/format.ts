// Numbers and indices as text for people and files: each formatting rule of the app, written once.

const SUBSCRIPT_DIGITS = '₀₁₂₃₄₅₆₇₈₉';
const SUBSCRIPT_SIGNS: Record<string, string> = { '+': '₊', '-': '₋', '−': '₋' };

/** An index or a short expression as Unicode subscripts: 12 -> "₁₂", "-3" -> "₋₃"; letters stay. */
export function subscript(x: number | string): string {
  return [...String(x)]
    .map((c) => (c >= '0' && c <= '9' ? SUBSCRIPT_DIGITS[Number(c)] : (SUBSCRIPT_SIGNS[c] ?? c)))
    .join('');
}

/** "-7/4" -> "−7/4": a typographic minus sign in front, for exact numbers shown to a reader. */
export function minusSign(s: string): string {
  return s.replace(/^-/, '\u2212');
}

/**
 * Six significant digits; rounding residue like sin(pi) = 1.2e-16 shows as 0, below 1e-12 of `size` (the
 * largest coordinate around it, for a curve of radius 1000 whose zeros round to 1e-12).
 */
export function formatCoordinate(x: number, size = 1): string {
  return Math.abs(x) < 1e-12 * size ? '0' : String(Number(x.toPrecision(6)));
}

/** The shortest text that reads back as exactly x (JavaScript's own round-trip formatting); -0 is 0. */
export function shortest(x: number): string {
  return x === 0 ? '0' : String(x);
}

/** A screen coordinate for SVG: two decimals are a hundredth of a pixel, plenty for a picture. */
export function px(x: number): string {
  const r = Math.round(x * 100) / 100;
  return r === 0 ? '0' : String(r);
}

/**
 * A count with thousands separators, as every readout writes it: 1,234,567, what
 * `toLocaleString('en-US')` writes for an integer (other numbers keep three decimals, rounded by
 * `toFixed`). Written out because a page's first `toLocaleString` loads the browser's locale data:
 * 27-100 ms of one task in headless Chromium here.
 */
export function formatCount(n: number): string {
  if (Number.isNaN(n)) return 'NaN';
  if (!Number.isFinite(n)) return n > 0 ? '∞' : '-∞';
  const sign = n < 0 || Object.is(n, -0) ? '-' : '';
  // An integer's shortest round-trip digits, as ICU writes them (beyond 2^53 too; String writes
  // no exponent below 1e21), grouped by threes from the right.
  const magnitude = Math.abs(n);
  const [whole, fraction = ''] = (Number.isInteger(n) ? String(magnitude) : magnitude.toFixed(3)).split('.');
  const grouped = whole.replace(/\B(?=(\d{3})+$)/g, ',');
  const decimals = fraction.replace(/0+$/, '');
  return `${sign}${grouped}${decimals ? `.${decimals}` : ''}`;
}

/** Rounds a coordinate to the decimal digit just below `resolution` (e.g. a tenth of a pixel in world units). */
export function roundTo(x: number, resolution: number): number {
  if (!(resolution > 0) || !Number.isFinite(resolution)) return x;
  const digits = Math.max(0, Math.min(12, Math.ceil(-Math.log10(resolution))));
  const r = Number(x.toFixed(digits));
  return r === 0 ? 0 : r;
}

/** Significant digits a number in a message keeps (the core writes its exact numbers in full). */
export const MESSAGE_DIGITS = 12;

/** A number written with more digits than a reader can take in: a run of digits, with a decimal part. */
const NUMBER_IN_TEXT = /\d+(?:\.\d+)?/g;

/**
 * `text` with each number of more than MESSAGE_DIGITS digits shortened, so that a message quoting the
 * core's exact sum of a mask with 1e400 in it is read at a glance: a long integer part as e-notation
 * ("1e400", "3.33333333333…e399"), a long decimal part cut after MESSAGE_DIGITS significant digits
 * ("0.333333333333…"). The ellipsis marks digits left out that are not all zeros.
 */
export function shortenNumbers(text: string): string {
  return text.replace(NUMBER_IN_TEXT, (t) => (t.replace('.', '').length > MESSAGE_DIGITS ? shortNumber(t) : t));
}

function shortNumber(t: string): string {
  const [whole, fraction = ''] = t.split('.');
  const int = whole.replace(/^0+/, '');
  if (int.length > MESSAGE_DIGITS) {
    const digits = int + fraction;
    // Trailing zeros go only when every digit left out is a zero too: 1e400, but 1.00000000000…e400.
    const more = /[1-9]/.test(digits.slice(MESSAGE_DIGITS)) ? '…' : '';
    const kept = more ? digits.slice(0, MESSAGE_DIGITS) : digits.slice(0, MESSAGE_DIGITS).replace(/0+$/, '');
    const mantissa = kept.length > 1 ? `${kept[0]}.${kept.slice(1)}` : kept;
    return `${mantissa}${more}e${int.length - 1}`;
  }
  // The first significant digit, and the digits up to MESSAGE_DIGITS of them.
  const lead = t.search(/[1-9]/);
  if (lead < 0) return t;
  let end = lead;
  for (let n = 0; end < t.length && n < MESSAGE_DIGITS; end++) if (t[end] !== '.') n++;
  const head = t.slice(0, end);
  if (/[1-9]/.test(t.slice(end))) return `${head}…`;
  return head.includes('.') ? head.replace(/\.?0+$/, '') : head;
}
