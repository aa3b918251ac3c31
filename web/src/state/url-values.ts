// Reading and writing single URL values, shared by every feature's codec. A reader returns a value
// or a reason, never throws; a reason quotes the value shortened and with control characters
// replaced, so that a hostile value is shown as text and never as markup.

import { readRational } from '../ui/rational';

export type Read<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly why: string };
export const ok = <T>(value: T): Read<T> => ({ ok: true, value });
export const bad = <T>(why: string): Read<T> => ({ ok: false, why });

/**
 * One feature's part of the URL. `read` takes the first value of each parameter of the query (raw)
 * and writes what it accepts into the draft state, pushing one line per refused parameter onto
 * `ignored`; `write` gives the parameters for a state, in a fixed order.
 */
export interface UrlCodec<S> {
  readonly params: readonly string[];
  read(raw: ReadonlyMap<string, string>, draft: S, ignored: string[]): void;
  write(state: S): [string, string][];
}

const NUMBER = /^-?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
const INTEGER = /^-?\d{1,9}$/;

/** A finite number written plainly (no hex, no spaces, no Infinity), or null. -0 reads as 0. */
export function readNumber(s: string): number | null {
  if (s.length > 40 || !NUMBER.test(s)) return null;
  const x = Number(s);
  if (!Number.isFinite(x)) return null;
  return x === 0 ? 0 : x;
}

/** A whole number of at most 9 digits, or null. */
export function readInt(s: string): number | null {
  if (!INTEGER.test(s)) return null;
  const x = Number(s);
  return x === 0 ? 0 : x;
}

/**
 * The whole number a decimal text writes exactly ("1e9", "3.0", "120e-1"; not "1e-400" or
 * "2.0000000000000001", which a double would round to one), as a double (Infinity past them), or
 * null. Decided from the exact value (ui/rational.ts), not from the rounded double; written plainly,
 * without spaces, a sign + or a fraction bar.
 */
export function wholeNumber(s: string): number | null {
  const r = /[\s/+]/.test(s) ? null : readRational(s);
  if (r === null || r.d !== 1n) return null;
  const x = Number(r.n);
  return x === 0 ? 0 : x;
}

/** A value as shown in a notice: quoted, at most `max` characters, control characters replaced. */
export function show(v: string, max = 40): string {
  // biome-ignore lint/suspicious/noControlCharactersInRegex: control characters are what it replaces
  const clean = v.replace(/[\u0000-\u001f\u007f-\u009f]/g, '\uFFFD');
  return JSON.stringify(clean.length > max ? `${clean.slice(0, max)}…` : clean);
}

/**
 * A whole number from `lo` to `hi`. Written as a decimal ("1e9", "3.0", 12 digits), a whole number
 * is one all the same: out of range it is refused as such, not as "not a whole number" (which sent
 * a reader looking for a typo that was not there); in range it is read.
 */
export function intIn(s: string, lo: number, hi: number): Read<number> {
  const x = readInt(s) ?? wholeNumber(s);
  if (x === null) return bad(`${show(s)} is not a whole number`);
  if (x < lo || x > hi) return bad(`${readInt(s) === null ? show(s) : x} is outside ${lo}..${hi}`);
  return ok(x === 0 ? 0 : x);
}

export function numIn(s: string, lo: number, hi: number): Read<number> {
  const x = readNumber(s);
  if (x === null) return bad(`${show(s)} is not a number`);
  if (x < lo || x > hi) return bad(`${x} is outside ${lo}..${hi}`);
  return ok(x);
}

export function oneOf<T extends string>(s: string, options: readonly T[]): Read<T> {
  return (options as readonly string[]).includes(s)
    ? ok(s as T)
    : bad(`${show(s)} is not one of ${options.join(', ')}`);
}

export function bool(s: string): Read<boolean> {
  if (s === '1' || s === 'true') return ok(true);
  if (s === '0' || s === 'false') return ok(false);
  return bad(`${show(s)} is not 0 or 1`);
}

/**
 * Reads parameter `key` of `raw` (when present) with `read`, hands an accepted value to `set`, and
 * reports a refused one as `key: why; using the default`.
 */
export function take<T>(
  raw: ReadonlyMap<string, string>,
  ignored: string[],
  key: string,
  read: (v: string) => Read<T>,
  set: (v: T) => void,
): void {
  const v = raw.get(key);
  if (v === undefined) return;
  const r = read(v);
  if (r.ok) set(r.value);
  else ignored.push(`${key}: ${r.why}; using the default`);
}

/** A mutable copy type, for a codec's draft state. */
export type Draft<S> = { -readonly [K in keyof S]: S[K] };
