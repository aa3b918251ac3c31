// Why the comparison overlay chosen draws nothing, said rather than left blank. From the state
// alone (the Compare section shows it before the core is loaded): no mask in the editor, or the
// point budget. A mask the core refuses when it refines comes with the picture (`pictureRefusal`).

import { comparisonProblem } from '../state/budget';
import type { AppState } from '../state/state';
import { shortenNumbers } from '../ui/format';

const WHY = 'The comparison is not drawn:';

/** The reason the chosen comparison is not drawn now, as far as the state tells, or null. */
export function compareProblem(s: AppState): string | null {
  if (s.compare.kind === 'mask' && !s.userMask) {
    return `${WHY} the mask editor holds no mask. Type one there, or take one from the library, to compare with it.`;
  }
  return comparisonProblem(s);
}

/**
 * The view's notice for the core's refusals of a picture: of its levels, or else of the comparison's
 * (a mask or parameter value whose weights would overflow the coordinates: the levels are drawn,
 * the comparison not). The levels' first: a comparison refused as well is then no news. Long
 * numbers in the core's message (a 400-digit sum) are shortened.
 */
export function pictureRefusal(p: {
  readonly error: string | undefined;
  readonly compareError?: string;
}): string | null {
  if (p.error) return shortenNumbers(`The core refused: ${p.error}`);
  return p.compareError === undefined ? null : shortenNumbers(`${WHY} the core refused your mask. ${p.compareError}`);
}
