// The Undo and Redo buttons, one pair in each view that edits (the 2D toolbar, the 3D controls,
// the scaling view): the same words and shortcut titles everywhere, enabled from the history, and
// a title that says so when the step would change something the view does not show.

import { h, setProp } from './dom';

/** What the buttons show (state/doc-parts.ts `historyOutlook` makes it from the store). */
export interface UndoOutlook {
  readonly canUndo: boolean;
  readonly canRedo: boolean;
  /** What the next undo would change out of sight, in words, or null. */
  readonly undoUnseen: string | null;
  readonly redoUnseen: string | null;
}

export interface UndoButtons {
  readonly undo: HTMLButtonElement;
  readonly redo: HTMLButtonElement;
  show(outlook: UndoOutlook): void;
}

export const UNDO_TITLE = 'Undo (Ctrl+Z)';
export const REDO_TITLE = 'Redo (Ctrl+Shift+Z)';

/** The title of a button whose step changes `unseen` (null: only what the view shows). */
export function undoTitle(base: string, unseen: string | null): string {
  return unseen === null ? base : `${base}: changes ${unseen}, which this view does not show`;
}

export function undoButtons(testids: { undo: string; redo: string }, on: { undo(): void; redo(): void }): UndoButtons {
  const undo = h('button', { type: 'button', 'data-testid': testids.undo, title: UNDO_TITLE, text: '↶ Undo' });
  const redo = h('button', { type: 'button', 'data-testid': testids.redo, title: REDO_TITLE, text: '↷ Redo' });
  undo.addEventListener('click', () => on.undo());
  redo.addEventListener('click', () => on.redo());
  return {
    undo,
    redo,
    show(o) {
      // Written only where they change: this runs on every frame of a drag.
      setProp(undo, 'disabled', !o.canUndo);
      setProp(redo, 'disabled', !o.canRedo);
      setProp(undo, 'title', undoTitle(UNDO_TITLE, o.undoUnseen));
      setProp(redo, 'title', undoTitle(REDO_TITLE, o.redoUnseen));
    },
  };
}
