// The range of the mask's parameter that the slider spans and the sweep covers (exact texts), and
// published values worth marking on the sweep plot for the library's parametric schemes.
//
// The range shown is a function of the state alone, so that a link reloads it: the state's
// `paramRange` (URL `pr`) when one was set, else the default for the mask (the library's range for
// one of its schemes, else one that holds the value). A new value whose default would differ pins the
// range it had (`rangeKeptFor`): the slider does not jump under the pointer, and the link says it.

import { type LibraryScheme, schemeLibrary } from '../core/library';
import type { AppState, MaskAtValue, ParamRange, UserMaskSpec } from '../state/state';
import { readRational, toNumber } from '../ui/rational';
import type { SweepReference } from './sweep/sweep-plot';

export type ParameterRange = ParamRange;

export const DEFAULT_RANGE: ParameterRange = { lo: '0', hi: '1/2' };

/** Published class boundaries of the library's parametric schemes, by library id. */
const PUBLISHED: Record<string, readonly SweepReference[]> = {
  'four-point': [
    { x: 0, label: 'C¹ from 0' },
    { x: 0.19273, label: 'C¹ up to 0.19273 (Hechler, Mößner, Reif 2009)' },
  ],
  'ternary-four-point': [
    { x: 1 / 15, label: 'C² from 1/15' },
    { x: 1 / 9, label: 'C² up to 1/9 (Hassan et al. 2002)' },
  ],
};

const normalise = (coefficients: readonly string[]): string => coefficients.join(',').replace(/\s+/g, '');

/** The library scheme whose mask is `m` as typed (same arity, first index and coefficient texts), if any. */
export function libraryMatch(m: UserMaskSpec, library: readonly LibraryScheme[]): LibraryScheme | undefined {
  const text = normalise(m.coefficients);
  return library.find(
    (p) => p.arity === m.arity && normalise(p.mask.split(',')) === text && p.first === (m.first ?? p.first),
  );
}

/** The published values to mark for a mask of the library (none for other masks). */
export function referencesFor(scheme: LibraryScheme | undefined): readonly SweepReference[] {
  return scheme ? (PUBLISHED[scheme.id] ?? []) : [];
}

/** The range for a mask: the library's when it is one of its schemes, else one that holds `value`. */
export function rangeFor(scheme: LibraryScheme | undefined, value: string | null): ParameterRange {
  if (scheme?.parameter) return { lo: scheme.parameter.low, hi: scheme.parameter.high };
  const v = value === null ? null : readRational(value);
  if (!v) return DEFAULT_RANGE;
  const x = toNumber(v);
  if (x >= 0 && x <= 0.5) return DEFAULT_RANGE;
  const span = Math.max(1, Math.abs(x));
  return { lo: String(Math.floor(x - span)), hi: String(Math.ceil(x + span)) };
}

export { rangeProblem, readRange } from './range-problem';

/** The core's library, or none when the core cannot give it (the ranges then fall back to the defaults). */
export function libraryOrNone(): LibraryScheme[] {
  try {
    return schemeLibrary();
  } catch {
    return [];
  }
}

/** The range a mask gets when none was set: its library scheme's, or one that holds its value. */
export function defaultRange(m: Pick<MaskAtValue, 'arity' | 'coefficients' | 'first' | 'value'>): ParameterRange {
  return rangeFor(libraryMatch(m, libraryOrNone()), m.value);
}

const sameRange = (a: ParameterRange, b: ParameterRange): boolean => a.lo === b.lo && a.hi === b.hi;

/** The range shown for the state's mask: the one set (`pr`), else the mask's default at its value. */
export function shownRange(s: Pick<AppState, 'userMask' | 'paramValue' | 'paramRange'>): ParameterRange {
  if (s.paramRange) return s.paramRange;
  return s.userMask ? defaultRange({ ...s.userMask, value: s.paramValue }) : DEFAULT_RANGE;
}

/**
 * The `paramRange` to store with a new value: the one set, or, when the default at the new value
 * differs from the range shown now, the range shown now (pinned, so that it stays and the link carries
 * it); null when the default does not move.
 */
export function rangeKeptFor(
  s: Pick<AppState, 'userMask' | 'paramValue' | 'paramRange'>,
  value: string | null,
): ParameterRange | null {
  if (s.paramRange || !s.userMask) return s.paramRange;
  const now = shownRange(s);
  return sameRange(now, defaultRange({ ...s.userMask, value })) ? null : now;
}
