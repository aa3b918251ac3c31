// Locked controls (a teacher's `lock=arity,points` in the link): which state fields each lock pins,
// and the guard the store runs on every change, so that no path (a control, a keyboard shortcut, a
// preset, an import, undo/redo, another view) can change a locked field.

import { type AppState, drawnArity, type Lockable, POINT_BUDGET, schemeProblem, totalCount } from './state';

/** The fields of the state that each lockable control owns. */
export const LOCKED_FIELDS: Record<Lockable, readonly (keyof AppState)[]> = {
  points: ['points'],
  arity: ['arity'],
  levels: ['levels', 'levels3d'],
  closed: ['closed'],
  // The points: the 2D shapes, and what makes the 3D control polygon.
  edit: ['shapes', 'controlPoints3d', 'samples', 'phase', 'r', 'b'],
  layers: ['hide'],
  compare: ['compare'],
  view: ['view'],
  preset: ['curve'],
  // The typed mask, whether it is drawn, and its parameter's value and range.
  mask: ['userMask', 'source', 'paramValue', 'paramRange'],
};

/** What each lock means, for the Share panel. */
export const LOCK_LABELS: Record<Lockable, string> = {
  points: 'points N',
  arity: 'arity a',
  levels: 'levels',
  closed: 'open / closed',
  edit: 'editing the points',
  layers: 'layers',
  compare: 'comparison',
  view: 'the view',
  preset: 'presets and curve',
  mask: 'the mask and its parameter',
};

/** Locks whose fields differ between two states. */
export function lockConflicts(prev: AppState, next: AppState): Lockable[] {
  return prev.lock.filter((l) => LOCKED_FIELDS[l].some((f) => next[f] !== prev[f]));
}

function sameFields(a: AppState, b: AppState): boolean {
  for (const k of Object.keys(a) as (keyof AppState)[]) if (a[k] !== b[k]) return false;
  return true;
}

/**
 * The change the store may make: `next` with every locked field (and the lock and embed flags
 * themselves) kept from `prev`. When pinning leaves an invalid picture (a scheme the family does not
 * have, or too many points), nothing changes. Returns `prev` itself when nothing is left to change.
 */
export function pinLocked(next: AppState, prev: AppState): AppState {
  if (next === prev) return prev;
  const pinned: { -readonly [K in keyof AppState]: AppState[K] } = { ...next, lock: prev.lock, embed: prev.embed };
  for (const l of prev.lock) for (const f of LOCKED_FIELDS[l]) (pinned as Record<string, unknown>)[f] = prev[f];
  if (prev.lock.length > 0) {
    if (schemeProblem(pinned.points, pinned.arity)) return prev;
    if (totalCount(pinned.shapes, drawnArity(pinned), pinned.levels, pinned.closed) > POINT_BUDGET) return prev;
  }
  return sameFields(pinned, prev) ? prev : pinned;
}
