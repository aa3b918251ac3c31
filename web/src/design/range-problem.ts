// Whether two texts make a range of the parameter: each end a plain exact number, the first below
// the second. One judge for the range fields of the panel and the link's `pr`, so that a range the
// panel takes is one its link reloads with no notice. Plain data (the URL codec imports it without
// the panel).

import { type ParamRange, paramValueProblem } from '../state/state';
import { show } from '../state/url-values';
import { compare, type Rational, readRational } from '../ui/rational';

/** Both ends read, or null. */
export function readRange(r: ParamRange): { lo: Rational; hi: Rational } | null {
  const lo = readRational(r.lo);
  const hi = readRational(r.hi);
  return lo && hi ? { lo, hi } : null;
}

/** Why `r` cannot be the parameter's range, or null. */
export function rangeProblem(r: ParamRange): string | null {
  for (const [end, text] of [
    ['first', r.lo],
    ['second', r.hi],
  ] as const) {
    const why = paramValueProblem(text);
    if (why) return `its ${end} end ${show(text, 24)}: ${why}`;
  }
  const read = readRange(r);
  if (!read) return 'its ends are not numbers';
  if (compare(read.lo, read.hi) >= 0) return `${r.lo} is not below ${r.hi}`;
  return null;
}
