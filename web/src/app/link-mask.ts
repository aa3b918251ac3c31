// A link's mask that the core refuses to draw (coefficients that do not sum to the arity, a
// parameter without a value, a tension of 1e308 that would overflow the picture's points): the page
// draws the family instead, as for a mask that cannot be read at all, and says why once among the
// link's ignored parameters (dismissible); the mask stays in the editor, to be corrected there.
// Apart from the URL codec because it asks the core, which the codec (read by Node tools) does not load.

import { levelWithinBudget, maskDrawProblem } from '../state/budget';
import { drawnMask } from '../state/state';
import type { Parsed } from './url-state';

/** A link as read, and whether the core refused to draw its mask (the family is then drawn). */
export interface DrawableLink extends Parsed {
  readonly maskRefused: boolean;
}

/** `parsed` drawing the family when the core refuses its mask, with a line that says why. */
export function drawableLink(parsed: Parsed): DrawableLink {
  const s = parsed.state;
  if (!drawnMask(s) || !s.userMask) return { ...parsed, maskRefused: false };
  const why = maskDrawProblem(s, s.userMask, s.paramValue);
  if (why === null) return { ...parsed, maskRefused: false };
  // The link's levels were counted with the mask's arity: the family's may need fewer.
  const levels = levelWithinBudget(s.shapes, s.arity, s.levels, s.closed);
  const fewer = levels < s.levels ? ` at level ${levels} (level ${s.levels} is over the point budget with it)` : '';
  const line =
    `src: ${why} Drawing the ${s.points}-point scheme with a = ${s.arity}${fewer} instead; the mask stays ` +
    'in the editor.';
  return { state: { ...s, source: 'family', levels }, ignored: [...parsed.ignored, line], maskRefused: true };
}
