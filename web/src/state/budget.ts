// The point budget, asked of a picture before it is made: whether it fits, the highest level that
// does, and why a comparison overlay is left out; and whether the core would refine it with a typed
// mask at all. Plain predicates over the state, for the actions, the link readers, the views and the
// exports alike.

import { maskErrorAt, maskRefineErrorAt } from '../core/schemes';
import { formatCount, shortenNumbers } from '../ui/format';
import {
  type AppState,
  maskParameter,
  POINT_BUDGET,
  refinable,
  type Shape,
  totalCount,
  type UserMaskSpec,
} from './state';

/** Why a request was refused, in words for the user, or null when it was applied. */
export type Refusal = string | null;

/** Why this picture cannot be drawn within the budget, or null. */
export function budgetProblem(shapes: readonly Shape[], arity: number, levels: number, closed: boolean): Refusal {
  const count = totalCount(shapes, arity, levels, closed);
  if (count <= POINT_BUDGET) return null;
  const exact = Number.isSafeInteger(count) ? formatCount(count) : `about ${count.toExponential(2)}`;
  return (
    `Level ${levels} would make ${exact} points, over the budget of ${formatCount(POINT_BUDGET)}: choose fewer ` +
    `levels, a smaller arity or fewer points.`
  );
}

/** The highest level up to `levels` whose picture fits the budget (0 when none does). */
export function levelWithinBudget(shapes: readonly Shape[], arity: number, levels: number, closed: boolean): number {
  let level = levels;
  while (level > 0 && totalCount(shapes, arity, level, closed) > POINT_BUDGET) level--;
  return level;
}

/**
 * Why the comparison overlay is left out of the picture and of the exports, or null. It is checked
 * when chosen (`Actions.setCompare`), but more levels, points or a closed polygon, which the drawn
 * scheme fits, can take a comparison of a larger arity over the budget: the picture is then drawn
 * without it, and says so, rather than refused.
 */
export function comparisonProblem(s: AppState): Refusal {
  const arity =
    s.compare.kind === 'scheme' ? s.compare.arity : s.compare.kind === 'mask' ? (s.userMask?.arity ?? null) : null;
  if (arity === null) return null;
  const budget = budgetProblem(s.shapes, arity, s.levels, s.closed);
  return budget && `The comparison is not drawn. ${budget}`;
}

/** What of a picture the core's refusal to refine it depends on. */
type PicturePart = Pick<AppState, 'shapes' | 'levels' | 'closed'>;

/**
 * Why the core would refuse to refine the 2D picture with `mask` at `value` (a tension of 1e308:
 * each level could grow the points past the largest double), in words, or null. Asked before a
 * value or a mask is taken, so that a refused one never blanks the picture or becomes an undo step.
 */
export function maskOverflowProblem(s: PicturePart, mask: UserMaskSpec, value: string | null): Refusal {
  const probes = s.shapes
    .filter((shape) => refinable(shape.length, s.closed))
    .map((shape) => ({
      count: shape.length,
      largest: shape.reduce((m, [x, y]) => Math.max(m, Math.abs(x), Math.abs(y)), 0),
    }));
  const err = maskRefineErrorAt(mask, value, probes, s.levels, s.closed);
  if (err === null) return null;
  const name = maskParameter(mask.coefficients);
  const at = name.ok && name.value !== null && value !== null ? `At ${name.value} = ${value} the` : 'The';
  const why = err.startsWith('coordinates out of range')
    ? `${at} mask's weights are too large to refine this picture ${s.levels} levels: its points would overflow`
    : `${at} mask cannot refine this picture`;
  return shortenNumbers(`${why} (the core: ${err}).`);
}

/** Why the views cannot draw `mask` at `value` with this picture (the core refuses it, or the budget), or null. */
export function maskDrawProblem(s: PicturePart, mask: UserMaskSpec, value: string | null): Refusal {
  const err = maskErrorAt(mask, value);
  if (err) return shortenNumbers(`This mask cannot be drawn: ${err}.`);
  return budgetProblem(s.shapes, mask.arity, s.levels, s.closed) ?? maskOverflowProblem(s, mask, value);
}
