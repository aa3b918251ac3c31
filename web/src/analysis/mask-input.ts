// Reading a mask as the user types it: arity, coefficients and an optional first index. A
// coefficient is a number (fraction, integer or decimal) or an expression in at most one named
// parameter (`1/2+w`, `mu*(3*mu-1)`, `(1-2*t)^2/4`). Coefficients are separated by commas,
// semicolons or white space between two terms. Only the characters, the sizes and the
// brackets are checked here; the core parses the expressions, decides whether the numbers make a
// mask (their sum, ...) and says why not.

import { MAX_ARITY, MIN_ARITY } from '../state/state';
import { type Read, wholeNumber } from '../state/url-values';

/** Most coefficients accepted (the core takes more; drawing and analysis are made for far shorter masks). */
export const MAX_COEFFICIENTS = 400;
/** Longest single coefficient text (the core's limit for one coefficient). */
export const MAX_COEFFICIENT_LENGTH = 256;
/** Largest |first index|. */
export const MAX_FIRST = 100_000;

/** What a coefficient may be made of: digits, a point, e-notation, a name, + - * / ^ ( ) and U+2212. */
const ALLOWED = /[0-9A-Za-z_.+\-*/^()\u2212 ]/;

export type { Read };

const quoted = (s: string): string => JSON.stringify(s.length > 24 ? `${s.slice(0, 24)}…` : s);
/** A whole number as written (digits and a sign only), cut to 24 characters. */
const whole = (s: string): string => (s.length > 24 ? `${s.slice(0, 24)}…` : s);
/** The size of a whole number's text: its value when it has at most 7 digits, else Infinity. */
const magnitude = (s: string): number => {
  const digits = s.replace(/^[+-]/, '').replace(/^0+(?=\d)/, '');
  return digits.length > 7 ? Number.POSITIVE_INFINITY : Number(digits);
};

/** One coefficient's text, or why it is not one (the character is named, counted from 1). */
export function checkCoefficient(t: string): string | null {
  if (t.length > MAX_COEFFICIENT_LENGTH)
    return `coefficient ${quoted(t)} is longer than ${MAX_COEFFICIENT_LENGTH} characters`;
  if (t.trim() === '') return 'the coefficient is empty';
  let depth = 0;
  for (let i = 0; i < t.length; i++) {
    const c = t[i];
    if (!ALLOWED.test(c)) {
      return `${quoted(t)}: character ${i + 1} (${JSON.stringify(c)}) is not part of a number or an expression`;
    }
    if (c === '(') depth++;
    if (c === ')' && --depth < 0) return `${quoted(t)}: character ${i + 1} closes a bracket that was not opened`;
  }
  if (depth > 0) return `${quoted(t)}: a bracket is not closed`;
  // As the core refuses them (user/expr.rs): no parameter is called Infinity.
  const notANumber = /(?<![\p{L}\p{N}_])(?:nan|inf|infinity)(?![\p{L}\p{N}_])/iu.exec(t);
  if (notANumber) return `${quoted(t)}: ${JSON.stringify(notANumber[0])} is not a number: a coefficient is exact`;
  if (/\/\s*0+(?:\.0*)?\s*$/.test(t)) return `${quoted(t)} divides by zero`;
  return null;
}

/**
 * The coefficient texts. Commas and semicolons separate; so does white space between two complete
 * terms (`1 9/16`, `0 -1/16`), but not white space around an operator (`1/2 + w`, `1/2 - w`).
 */
function splitCoefficients(text: string): string[] {
  const out: string[] = [];
  for (const part of text.split(/[,;]/)) {
    let current = '';
    const pieces = part.trim().split(/(\s+)/);
    for (let i = 0; i < pieces.length; i++) {
      const piece = pieces[i];
      if (i % 2 === 0) {
        current += piece;
        continue;
      }
      const before = current.slice(-1);
      const after = pieces[i + 1] ?? '';
      const endsTerm = /[0-9A-Za-z_.)]/.test(before);
      const startsTerm = /^[0-9A-Za-z_.(]/.test(after) || (/^[+\-\u2212]/.test(after) && after.length > 1);
      if (endsTerm && startsTerm) {
        out.push(current);
        current = '';
      }
    }
    out.push(current);
  }
  return out.map((p) => p.trim()).filter((p) => p !== '');
}

/** Splits the coefficient text; every part must be a number or an expression. */
export function readCoefficients(text: string): Read<string[]> {
  // Two separators with nothing between (or one first) leave a coefficient out: `-1/16,,9/16` meant
  // a zero, and read as one coefficient fewer it is another mask (a link refuses it too).
  const empty = /(^|[,;])\s*[,;]/.exec(text);
  if (empty) {
    const at = splitCoefficients(text.slice(0, empty.index)).length + 1;
    return { ok: false, why: `coefficient ${at} is empty: write 0 for a zero coefficient` };
  }
  const tokens = splitCoefficients(text);
  if (tokens.length === 0)
    return { ok: false, why: 'no coefficients: type the mask, e.g. -1/16, 0, 9/16, 1, 9/16, 0, -1/16' };
  if (tokens.length > MAX_COEFFICIENTS)
    return { ok: false, why: `${tokens.length} coefficients, more than the ${MAX_COEFFICIENTS} allowed` };
  for (let i = 0; i < tokens.length; i++) {
    const why = checkCoefficient(tokens[i]);
    if (why) return { ok: false, why: `coefficient ${i + 1}: ${why}` };
  }
  return { ok: true, value: tokens.map((t) => t.replace(/^\+/, '').replace(/\s+/g, '')) };
}

// A whole number too long for its range (`99999999999`) is whole all the same: it is refused as out
// of range, not as "not a whole number" (which sent a reader looking for a typo that was not there).

export function readArity(text: string): Read<number> {
  const t = text.trim();
  // "1e9" is a whole number too: out of range, not mistyped ("1e1" is 10, "3.0" is 3), as in a link.
  const decimal = /^\d+$/.test(t) ? null : wholeNumber(t);
  if (decimal !== null) {
    if (decimal >= MIN_ARITY && decimal <= MAX_ARITY) return { ok: true, value: decimal };
    return { ok: false, why: `the arity must be from ${MIN_ARITY} to ${MAX_ARITY}, not ${quoted(t)}` };
  }
  if (!/^\d+$/.test(t)) return { ok: false, why: `the arity ${quoted(t)} is not a whole number` };
  const a = magnitude(t);
  if (a < MIN_ARITY || a > MAX_ARITY)
    return { ok: false, why: `the arity must be from ${MIN_ARITY} to ${MAX_ARITY}, not ${whole(t)}` };
  return { ok: true, value: a };
}

/** The first index: empty means centred (null). */
export function readFirst(text: string): Read<number | null> {
  const t = text.trim();
  if (t === '') return { ok: true, value: null };
  if (!/^[+-]?\d+$/.test(t)) return { ok: false, why: `the first index ${quoted(t)} is not a whole number` };
  if (magnitude(t) > MAX_FIRST)
    return {
      ok: false,
      why: `the first index ${whole(t)} is outside the range allowed, -${MAX_FIRST} to ${MAX_FIRST}`,
    };
  const k = Number(t);
  return { ok: true, value: k === 0 ? 0 : k };
}
