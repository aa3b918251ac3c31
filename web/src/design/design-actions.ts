// What the design controls ask for: draw the mask or the family, set the parameter's value or its
// range, load a scheme of the library. Each checks its request (the core judges the mask at the value) and either
// applies it or returns why not; a refused request changes nothing (picture and undo history stay).

import { maskErrorAt } from '../core/schemes';
import type { Actions } from '../state/actions';
import { budgetProblem, maskDrawProblem as drawProblem, maskOverflowProblem, type Refusal } from '../state/budget';
import { type AppState, drawnMask, hasParameter, paramValueProblem, type UserMaskSpec } from '../state/state';
import { shortenNumbers } from '../ui/format';
import { type ParameterRange, rangeKeptFor } from './parameter-range';
import { rangeProblem } from './range-problem';

const get = (actions: Actions): AppState => actions.store.get();

/** Draws the editor's mask in every view (`mask`) or the family's scheme (`family`). */
export function setSource(actions: Actions, source: AppState['source']): Refusal {
  const s = get(actions);
  if (source === s.source) return null;
  if (source === 'mask') {
    if (!s.userMask) return 'Type a mask in the mask editor first (or take one from the library).';
    const why = drawProblem(s, s.userMask, s.paramValue);
    if (why) return why;
  } else {
    // The family again, at a level the mask's arity may have allowed and the family's does not.
    const budget = budgetProblem(s.shapes, s.arity, s.levels, s.closed);
    if (budget) return `The ${s.points}-point scheme with a = ${s.arity}: ${budget}`;
  }
  actions.store.set({ ...s, source });
  return null;
}

/** Sets the parameter's value (exact text); while a slider moves, its steps are one undo step. */
export function setParamValue(actions: Actions, text: string, opts: { live?: boolean } = {}): Refusal {
  const s = get(actions);
  const value = text.trim().replace(/^\+/, '');
  const problem = paramValueProblem(value);
  if (problem) return `Not a value: ${problem}.`;
  if (!s.userMask) return 'There is no mask to give a value to.';
  if (value === s.paramValue) return null;
  const err = maskErrorAt(s.userMask, value);
  if (err) return shortenNumbers(`Not used: ${err}.`);
  // Drawn, the value must also let the core refine the picture (checked before it is taken).
  const overflow = s.source === 'mask' ? maskOverflowProblem(s, s.userMask, value) : null;
  const kept = s.paramValue === null ? 'The parameter keeps no value.' : `It stays ${s.paramValue}.`;
  if (overflow) return `Not used: ${overflow} ${kept}`;
  // A value whose default range differs keeps the range shown now (the slider must not jump).
  const paramRange = rangeKeptFor(s, value);
  actions.store.set({ ...s, paramValue: value, paramRange }, { key: opts.live ? 'param' : undefined });
  return null;
}

/** Sets the range of the parameter's slider and sweep (exact texts; URL `pr`). */
export function setParamRange(actions: Actions, range: ParameterRange): Refusal {
  const s = get(actions);
  if (!s.userMask || !hasParameter(s.userMask.coefficients)) return 'The mask has no parameter to give a range to.';
  const r = { lo: range.lo.trim().replace(/^\+/, ''), hi: range.hi.trim().replace(/^\+/, '') };
  const problem = rangeProblem(r);
  if (problem) return `Range not changed: ${problem} (write two numbers, p/q or decimals, the first below the second).`;
  if (s.paramRange?.lo === r.lo && s.paramRange.hi === r.hi) return null;
  actions.store.set({ ...s, paramRange: r });
  return null;
}

/** Puts `mask` (with `value`) in the editor and draws it in every view. */
export function loadMask(actions: Actions, mask: UserMaskSpec, value: string | null): Refusal {
  const s = get(actions);
  const why = drawProblem(s, mask, value);
  if (why) return why;
  // The scheme's own range (the library's) replaces any range set for the mask before.
  actions.store.set({ ...s, userMask: mask, paramValue: value, paramRange: null, source: 'mask' });
  return null;
}

/** What is drawn, for the panel's readouts. */
export const isDrawingMask = (s: AppState): boolean => drawnMask(s) !== null;
