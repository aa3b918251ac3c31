// The document as a user sees it: its parts, each named and shown by some views. The undo history
// is one for the whole page, so an undo in the 3D view may take back a 2D edit made before the
// switch; these say what a step changes that the current view does not show, for the notice after
// the step and the buttons' titles before it. Pure: states in, words out.

import { type AppState, type DocKey, VIEW_LABELS, VIEWS, type ViewName } from './state';

export interface DocPart {
  /** What the part is called in a sentence ("Undo changed ..."). */
  readonly name: string;
  readonly keys: readonly DocKey[];
  /** The views that show it (the side panel's scheme and mask are beside every view). */
  readonly views: readonly ViewName[];
}

export const DOC_PARTS: readonly DocPart[] = [
  { name: 'the scheme', keys: ['points', 'arity'], views: VIEWS },
  { name: 'your mask', keys: ['source', 'userMask', 'paramValue', 'paramRange'], views: VIEWS },
  { name: 'the level', keys: ['levels'], views: ['2d', 'scaling'] },
  { name: 'the 2D control points', keys: ['shapes'], views: ['2d'] },
  { name: 'open or closed polygons', keys: ['closed'], views: ['2d'] },
  { name: 'the 2D layers shown', keys: ['hide'], views: ['2d'] },
  { name: 'the 2D comparison', keys: ['compare'], views: ['2d'] },
  { name: 'the Fig. 3 overlay', keys: ['fig3'], views: ['2d'] },
  { name: 'the 3D curve and its samples', keys: ['curve', 'samples', 'phase', 'r', 'b'], views: ['3d'] },
  { name: 'the 3D levels shown', keys: ['levels3d'], views: ['3d'] },
  { name: 'the 3D control points', keys: ['controlPoints3d'], views: ['3d'] },
];

/** The parts that differ between `a` and `b` (fields compared by identity, as the store does). */
export function changedParts(a: AppState, b: AppState): DocPart[] {
  return DOC_PARTS.filter((p) => p.keys.some((k) => a[k] !== b[k]));
}

/** The parts changed from `a` to `b` that `view` does not show. */
export function unseenParts(a: AppState, b: AppState, view: ViewName): DocPart[] {
  return changedParts(a, b).filter((p) => !p.views.includes(view));
}

/** The views that show some of `parts`, in the switcher's order. */
export function viewsShowing(parts: readonly DocPart[]): ViewName[] {
  return VIEWS.filter((v) => parts.some((p) => p.views.includes(v)));
}

/** "a", "a and b", "a, b and c". */
function listed(words: readonly string[]): string {
  return words.length < 2 ? words.join('') : `${words.slice(0, -1).join(', ')} and ${words[words.length - 1]}`;
}

/** What `parts` are and where they show: "the 2D control points (2D playground)". */
function partsText(parts: readonly DocPart[], view: ViewName): string {
  const where = viewsShowing(parts)
    .filter((v) => v !== view)
    .map((v) => VIEW_LABELS[v]);
  return `${listed(parts.map((p) => p.name))} (${listed(where)})`;
}

/**
 * The notice after an undo or a redo that changed `parts`, which `view` does not show: what
 * changed, where it shows, and that nothing is lost.
 */
export function unseenStepText(step: 'undo' | 'redo', parts: readonly DocPart[], view: ViewName): string {
  const back = step === 'undo' ? 'Redo (Ctrl+Shift+Z) brings it back.' : 'Undo (Ctrl+Z) takes it back again.';
  const did = step === 'undo' ? 'Undo took back' : 'Redo brought back';
  return `${did} a change to ${partsText(parts, view)}, which this view does not show. ${back}`;
}

/** What the Undo and Redo buttons of `view` show: whether each can act, and what it would change unseen. */
export interface HistoryOutlook {
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** What the next undo changes that `view` does not show ("the 2D control points (2D playground)"), or null. */
  readonly undoUnseen: string | null;
  readonly redoUnseen: string | null;
}

/** The outlook of the store's history from `view`. */
export function historyOutlook(
  history: { get(): AppState; peek(direction: 'undo' | 'redo'): AppState | null },
  view: ViewName,
): HistoryOutlook {
  const current = history.get();
  const unseen = (to: AppState | null): string | null => {
    const parts = to === null ? [] : unseenParts(current, to, view);
    return parts.length === 0 ? null : partsText(parts, view);
  };
  const undoTo = history.peek('undo');
  const redoTo = history.peek('redo');
  return { canUndo: undoTo !== null, canRedo: redoTo !== null, undoUnseen: unseen(undoTo), redoUnseen: unseen(redoTo) };
}
