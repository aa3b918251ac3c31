// The point budget, asked of a picture before it is made: whether it fits, the highest level that
// does, and why a comparison overlay is left out; and whether the core would refine it with a typed
// mask at all. Plain predicates over the state, for the actions, the link readers, the views and the
// exports alike.

import { maskErrorAt, maskRefineErrorAt, type RefineProbe } from '../core/schemes';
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

/** How the core's message for points that could overflow begins. */
const OVERFLOW = 'coordinates out of range';

/** What of the pictures (the 2D one and the 3D curve's) the core's refusal to refine them depends on. */
type PicturePart = Pick<
  AppState,
  'view' | 'shapes' | 'levels' | 'closed' | 'samples' | 'r' | 'levels3d' | 'controlPoints3d'
>;

/**
 * The 3D curve's control polygon as the overflow check sees it: its count and largest coordinate.
 * Sampled, both curves lie on the sphere (Viviani) or ball (the seam) of radius r, so no coordinate
 * passes |r|; edited, the points say.
 */
function spaceProbe(s: PicturePart): RefineProbe {
  const cp = s.controlPoints3d;
  if (cp === null) return { count: s.samples, largest: Math.abs(s.r) };
  return { count: cp.length / 3, largest: cp.reduce((m, x) => Math.max(m, Math.abs(x)), 0) };
}

/**
 * The core's refusal of the 2D picture, or else, in the 3D view, of the 3D curve (closed, to its
 * highest level). The 2D picture is always asked (the playground is the app's first view and every
 * link's picture); the curve only where it is seen, so that a curve of 7 levels no 2D user looks at
 * does not hold back the value of their picture: the 3D view says why it draws nothing, if opened.
 */
interface PictureRefusal {
  readonly err: string;
  readonly picture: 'this picture' | 'the 3D curve';
  readonly levels: number;
}

function refusedPicture(s: PicturePart, mask: UserMaskSpec, value: string | null): PictureRefusal | null {
  const probes = s.shapes
    .filter((shape) => refinable(shape.length, s.closed))
    .map((shape) => ({
      count: shape.length,
      largest: shape.reduce((m, [x, y]) => Math.max(m, Math.abs(x), Math.abs(y)), 0),
    }));
  const plane = maskRefineErrorAt(mask, value, probes, s.levels, s.closed);
  if (plane !== null) return { err: plane, picture: 'this picture', levels: s.levels };
  if (s.view !== '3d') return null;
  const levels3d = Math.max(0, ...s.levels3d);
  const space = maskRefineErrorAt(mask, value, [spaceProbe(s)], levels3d, true);
  // Only an overflow: the 3D view keeps its levels within the budget itself, and says so.
  return space?.startsWith(OVERFLOW) ? { err: space, picture: 'the 3D curve', levels: levels3d } : null;
}

/**
 * Why the core would refuse to refine the 2D picture or the 3D curve with `mask` at `value` (a
 * tension of 1e308: each level could grow the points past the largest double), in words, or null.
 * Asked before a value or a mask is taken, so that a refused one never blanks the picture or becomes
 * an undo step.
 */
export function maskOverflowProblem(s: PicturePart, mask: UserMaskSpec, value: string | null): Refusal {
  const refused = refusedPicture(s, mask, value);
  if (refused === null) return null;
  const { err, picture, levels } = refused;
  const name = maskParameter(mask.coefficients);
  const at = name.ok && name.value !== null && value !== null ? `At ${name.value} = ${value} the` : 'The';
  const why = err.startsWith(OVERFLOW)
    ? `${at} mask's weights are too large to refine ${picture} ${levels} levels: its points would overflow`
    : `${at} mask cannot refine ${picture}`;
  return shortenNumbers(`${why} (the core: ${err}).`);
}

/** Why the views cannot draw `mask` at `value` with this picture (the core refuses it, or the budget), or null. */
export function maskDrawProblem(s: PicturePart, mask: UserMaskSpec, value: string | null): Refusal {
  const err = maskErrorAt(mask, value);
  if (err) return shortenNumbers(`This mask cannot be drawn: ${err}.`);
  return budgetProblem(s.shapes, mask.arity, s.levels, s.closed) ?? maskOverflowProblem(s, mask, value);
}
