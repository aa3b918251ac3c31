// What of an exact value the core reads: a sweep's values go to it as text (ui/rational.ts
// rationalText), and its reader bounds each number's digits and exponent before any work.

import { type Rational, rationalText } from '../../ui/rational';

/**
 * Most digits of a number and largest e-exponent the core reads in a value (MAX_DIGITS and
 * MAX_DECIMAL_EXPONENT in core-rs/src/user/expr.rs).
 */
export const CORE_DIGITS = 100;
export const CORE_EXPONENT = 400;

/** Digits of the longest number in `rationalText(r)`, and its largest exponent. */
export function textSize(r: Rational): { digits: number; exponent: number } {
  const numbers = rationalText(r).replace('-', '').split('/');
  const parts = numbers.map((t) => t.split('e'));
  return {
    digits: Math.max(...parts.map(([m]) => m.length)),
    exponent: Math.max(...parts.map(([, e]) => Number(e ?? '0'))),
  };
}

/** Whether the core reads `rationalText(r)` (its numbers short enough). */
export function coreReads(r: Rational): boolean {
  const { digits, exponent } = textSize(r);
  return digits <= CORE_DIGITS && exponent <= CORE_EXPONENT;
}
