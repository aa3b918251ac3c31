// The point budget, asked of a picture before it is made: whether it fits, the highest level that
// does, and why a comparison overlay is left out. Plain predicates over the state, for the
// actions, the link readers, the views and the exports alike.

import { formatCount } from '../ui/format';
import { type AppState, POINT_BUDGET, type Shape, totalCount } from './state';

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
