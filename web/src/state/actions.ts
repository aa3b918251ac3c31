// What the controls can ask for. Each action checks its request and either applies it to the store or
// returns the reason it was refused (shown in place by the caller); a refused request changes nothing.

import { schemeError } from '../core/schemes';
import { formatCount } from '../ui/format';
import { budgetProblem, levelWithinBudget, type Refusal } from './budget';
import { maskName } from './mask-name';
import {
  type AppState,
  type Compare,
  drawnArity,
  drawnMask,
  type Fig3,
  type Hidden,
  hasParameter,
  MAX_LEVELS,
  POINT_BUDGET,
  type Shape,
  type Story,
  schemeProblem,
  storyFits,
  type UserMaskSpec,
  type ViewName,
} from './state';
import type { Store } from './store';

export type { Refusal } from './budget';

/** What a scheme change did: why it was refused, or the 2D level it lowered to fit the budget. */
export interface SchemeChange {
  readonly refusal: Refusal;
  /** The 2D playground's level before and after, when it was lowered (the change was applied). */
  readonly lowered: { readonly from: number; readonly to: number } | null;
}

function sameMask(a: UserMaskSpec | null, b: UserMaskSpec | null): boolean {
  if (a === null || b === null) return a === b;
  const same =
    a.coefficients.length === b.coefficients.length && a.coefficients.every((c, i) => c === b.coefficients[i]);
  return same && a.arity === b.arity && a.first === b.first;
}

/** What a scheme change that lowered the 2D level says (the side panel's and the 3D view's notice). */
export function loweredLevelNote(lowered: NonNullable<SchemeChange['lowered']>): string {
  return (
    `The 2D playground shares the scheme: its level goes from ${lowered.from} to ${lowered.to}, within the ` +
    `budget of ${formatCount(POINT_BUDGET)} points.`
  );
}

/** Why `vertex` of shape `shape` (both from 0) is no vertex of `shapes` (Fig. 3's and the story's), or null. */
function vertexProblem(shapes: readonly Shape[], shape: number, vertex: number): Refusal {
  const points = shapes[shape];
  if (!points) return `There is no shape ${shape + 1}.`;
  if (!Number.isInteger(vertex) || vertex < 0 || vertex >= points.length) {
    return `Shape ${shape + 1} has vertices 0 to ${points.length - 1}.`;
  }
  return null;
}

export class Actions {
  constructor(readonly store: Store) {}

  protected get s(): AppState {
    return this.store.get();
  }

  protected locked(name: AppState['lock'][number]): boolean {
    return this.s.lock.includes(name);
  }

  setScheme(points: number, arity: number): Refusal {
    return this.changeScheme(points, arity, false).refusal;
  }

  /**
   * The family (N, a), shared by every view. A scheme that would take the 2D playground's picture
   * over the budget at its level is refused, or, with `lowerLevel` (asked where that level is not
   * shown: the user chose a scheme, not a level they cannot see), the level goes down to the highest
   * that fits, in the same undo step, and the change says so. The budget counts the family's arity
   * even while a typed mask is drawn (`src=mask`): drawing the family again would draw it.
   */
  changeScheme(points: number, arity: number, lowerLevel: boolean): SchemeChange {
    const refused = (refusal: string): SchemeChange => ({ refusal, lowered: null });
    if (this.locked('points') && points !== this.s.points)
      return refused('The number of points is locked in this link.');
    if (this.locked('arity') && arity !== this.s.arity) return refused('The arity is locked in this link.');
    if (!Number.isInteger(points) || !Number.isInteger(arity))
      return refused('Points and arity must be whole numbers.');
    const err = schemeError(points, arity);
    if (err) return refused(`No such scheme: ${err}. ${this.keptSchemeNote()}`);
    const { shapes, closed } = this.s;
    let levels = this.s.levels;
    const budget = budgetProblem(shapes, arity, levels, closed);
    if (budget) {
      if (!lowerLevel || this.locked('levels')) return refused(budget);
      levels = levelWithinBudget(shapes, arity, levels, closed);
      if (budgetProblem(shapes, arity, levels, closed)) return refused(budget);
    }
    if (points === this.s.points && arity === this.s.arity) return { refusal: null, lowered: null };
    // Overlay arities that make no scheme with the new points go (a link could not hold them).
    const scalingArities = this.s.scalingArities.filter((a) => schemeProblem(points, a) === null);
    const kept = scalingArities.length === this.s.scalingArities.length ? this.s.scalingArities : scalingArities;
    const from = this.s.levels;
    this.store.set({ ...this.s, points, arity, levels, scalingArities: kept }, { key: 'scheme' });
    return { refusal: null, lowered: levels === from ? null : { from, to: levels } };
  }

  /** What a refused scheme leaves drawn: the family's scheme, or the mask every view draws instead. */
  private keptSchemeNote(): string {
    const kept = `the ${this.s.points}-point scheme with a = ${this.s.arity}`;
    const mask = drawnMask(this.s);
    return mask ? `The family stays ${kept}; every view draws ${maskName(mask)}.` : `The picture still shows ${kept}.`;
  }

  setLevels(levels: number): Refusal {
    if (this.locked('levels') && levels !== this.s.levels) return 'The levels are locked in this link.';
    if (!Number.isInteger(levels) || levels < 0 || levels > MAX_LEVELS)
      return `Levels must be a whole number from 0 to ${MAX_LEVELS}.`;
    const budget = budgetProblem(this.s.shapes, drawnArity(this.s), levels, this.s.closed);
    if (budget) return `${budget} Still showing level ${this.s.levels}.`;
    if (levels !== this.s.levels) this.store.set({ ...this.s, levels }, { key: 'levels' });
    return null;
  }

  setClosed(closed: boolean): Refusal {
    if (this.locked('closed')) return 'Open/closed is locked in this link.';
    const budget = budgetProblem(this.s.shapes, drawnArity(this.s), this.s.levels, closed);
    if (budget) return budget;
    if (closed !== this.s.closed) this.store.set({ ...this.s, closed });
    return null;
  }

  /** Replaces the shapes (an edit); refused when locked or over the budget. */
  setShapes(shapes: readonly Shape[], opts: { record?: boolean; key?: string } = {}): Refusal {
    if (this.locked('edit')) return 'Editing the points is locked in this link.';
    const budget = budgetProblem(shapes, drawnArity(this.s), this.s.levels, this.s.closed);
    if (budget) return budget;
    let fig3 = this.s.fig3;
    if (fig3 && (fig3.shape >= shapes.length || fig3.vertex >= shapes[fig3.shape].length)) fig3 = null;
    this.store.set({ ...this.s, shapes, fig3 }, opts);
    return null;
  }

  setHide(hide: Hidden): Refusal {
    if (this.locked('layers')) return 'The layers are locked in this link.';
    this.store.set({ ...this.s, hide });
    return null;
  }

  setCompare(compare: Compare): Refusal {
    if (this.locked('compare')) return 'The comparison is locked in this link.';
    if (compare.kind === 'mask' && !this.s.userMask) return 'Type a mask in the mask editor first.';
    if (compare.kind === 'scheme') {
      const err = schemeError(compare.points, compare.arity);
      if (err) return `No such scheme to compare with: ${err}.`;
      const budget = budgetProblem(this.s.shapes, compare.arity, this.s.levels, this.s.closed);
      if (budget) return `The comparison scheme: ${budget}`;
    }
    this.store.set({ ...this.s, compare });
    return null;
  }

  setFig3(fig3: Fig3 | null): Refusal {
    const why = fig3 && vertexProblem(this.s.shapes, fig3.shape, fig3.vertex);
    if (why) return why;
    this.store.set({ ...this.s, fig3 });
    return null;
  }

  setView(view: ViewName): Refusal {
    if (this.locked('view') && view !== this.s.view) return 'The view is locked in this link.';
    this.store.set({ ...this.s, view }, { record: false });
    return null;
  }

  /**
   * The scaling view's tab, overlay arities and derivatives: view settings, not undone. The
   * callers validate (scaling/scaling-url.ts).
   */
  setScaling(patch: Partial<Pick<AppState, 'tab' | 'scalingArities' | 'deriv' | 'decimals'>>): Refusal {
    this.store.set({ ...this.s, ...patch }, { record: false });
    return null;
  }

  /**
   * The mask editor's mask (checked by the core first) and its parameter's value, in one undo
   * step, so that the mask it replaces is not lost; the same mask at the same value changes
   * nothing. Cleared, the views draw the family again. While they draw the typed mask, a new one
   * must keep the 2D picture within the budget.
   */
  setMask(mask: UserMaskSpec | null, value: string | null): Refusal {
    const s = this.s;
    // A mask without a parameter has no value and no range for it (a link could not carry them).
    const param = mask !== null && hasParameter(mask.coefficients);
    const paramValue = param ? value : null;
    if (sameMask(mask, s.userMask) && paramValue === s.paramValue) return null;
    if (mask && s.source === 'mask') {
      const budget = budgetProblem(s.shapes, mask.arity, s.levels, s.closed);
      if (budget) return `Every view draws your mask: ${budget}`;
    }
    // Cleared while drawn, the family is drawn again: at a level the mask's smaller arity allowed,
    // it may not fit.
    if (!mask && s.source === 'mask') {
      const budget = budgetProblem(s.shapes, s.arity, s.levels, s.closed);
      if (budget) return `Clearing the mask draws the ${s.points}-point scheme with a = ${s.arity} again: ${budget}`;
    }
    const paramRange = param ? s.paramRange : null;
    this.store.set({ ...s, userMask: mask, paramValue, paramRange, source: mask ? s.source : 'family' });
    return null;
  }

  /** The story's position and speed (a way of showing the picture, not an edit: not undone, never locked). */
  setStory(story: Story | null): Refusal {
    const why = story && vertexProblem(this.s.shapes, story.shape, story.vertex);
    if (why) return why;
    if (story !== null && !storyFits(this.s, story)) return 'That step of the story is not in this picture.';
    this.store.set({ ...this.s, story }, { record: false });
    return null;
  }

  undo(): boolean {
    return this.store.undo();
  }

  redo(): boolean {
    return this.store.redo();
  }
}
