// What one value's analysis settles, and whether a change of the certified class between two values
// is a change of the class itself. The certified class is the largest m with C^m proven; where the
// Hölder bounds bracket an integer (the search used its whole work, or the bound is within rounding
// of it: the mask w*1e-399, 1, 1-w*1e-399 just below w = 1e399) C^(m+1), or C^m, is neither proven
// nor refuted, and the place where its proof starts or ends is a limit of the analysis, not a class
// boundary. (The 4-point scheme near w = 0 was such a place, [0.9927, 1.0028] at w = 1/2048, until
// the difference scheme was restricted in a well-conditioned basis: C^1 is proven there now.)

/** What a point needs for this: the core's `continuity`, `not_continuity` and error. */
export interface ClassFacts {
  /** Largest m with C^m proven; -1 when not even continuity is. */
  readonly continuity: number;
  /** Smallest j with "not C^j" proven (0 for a mask that does not converge), or null. */
  readonly notContinuity: number | null;
  readonly error: string | null;
}

/**
 * `settled`: C^m and "not C^(m+1)" both proven; `open`: analysed, but C^(m+1) neither proven nor
 * refuted; `none`: no analysis at this value (nothing proven or refuted).
 */
export type ClassKind = 'settled' | 'open' | 'none';

export function classKind(p: ClassFacts): ClassKind {
  if (p.notContinuity === p.continuity + 1) return 'settled';
  return p.error === null ? 'open' : 'none';
}

/** Whether "not C^m" is proven at `p`. */
export const refutes = (p: ClassFacts, m: number): boolean => p.notContinuity !== null && p.notContinuity <= m;

/**
 * Whether the class itself changes between `low` and `high` (of different certified classes):
 * C^m, m the higher of the two, is proven on one side, so it must be refuted on the other. When it
 * is not, only what the analysis can prove changes there.
 */
export function classChangeProven(low: ClassFacts, high: ClassFacts): boolean {
  const m = Math.max(low.continuity, high.continuity);
  return refutes(low.continuity < high.continuity ? low : high, m);
}
