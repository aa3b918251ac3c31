// The playground's toolbar: undo/redo, open/closed, a new polygon, delete, clear, fit.

import type { AppState } from '../state/state';
import { h, setAttr, setProp, setText } from '../ui/dom';
import { type UndoButtons, type UndoOutlook, undoButtons } from '../ui/undo-buttons';

export interface ToolbarActions {
  undo(): void;
  redo(): void;
  toggleClosed(): void;
  toggleNewShape(): void;
  deleteSelected(): void;
  clear(): void;
  fit(): void;
}

export interface Toolbar {
  readonly el: HTMLElement;
  readonly history: UndoButtons;
  readonly closed: HTMLButtonElement;
  readonly newShape: HTMLButtonElement;
}

const button = (testid: string, text: string, title?: string): HTMLButtonElement =>
  h('button', { type: 'button', 'data-testid': testid, title, text });

export function toolbar(on: ToolbarActions): Toolbar {
  const history = undoButtons({ undo: 'undo', redo: 'redo' }, on);
  const closed = h('button', {
    type: 'button',
    'data-testid': 'closed-toggle',
    'aria-pressed': 'true',
    text: 'Closed',
  });
  const newShape = button('new-shape', '+ New polygon', 'The next click starts a new polygon');
  const del = button('delete-point', 'Delete point', 'Delete the selected point (Delete)');
  const fit = button('fit-view', 'Fit view', 'Fit the view to the points');
  const clear = button('clear-points', 'Clear all');
  const sep = (): HTMLElement => h('span', { class: 'sep' });
  const el = h('div', { class: 'toolbar', role: 'toolbar', 'aria-label': 'Editing' });
  el.append(history.undo, history.redo, sep(), closed, newShape, del, clear, sep(), fit);
  closed.addEventListener('click', () => on.toggleClosed());
  newShape.addEventListener('click', () => on.toggleNewShape());
  del.addEventListener('click', () => on.deleteSelected());
  fit.addEventListener('click', () => on.fit());
  clear.addEventListener('click', () => on.clear());
  return { el, history, closed, newShape };
}

/** Shows the state: undo/redo available, open or closed (and whether locked), a pending polygon. */
export function updateToolbar(bar: Toolbar, s: AppState, history: UndoOutlook, pendingNewShape: boolean): void {
  const { closed, newShape } = bar;
  // Written only where they change: this runs on every frame of a drag.
  bar.history.show(history);
  setText(closed, s.closed ? 'Closed' : 'Open');
  setAttr(closed, 'aria-pressed', String(s.closed));
  const title = s.closed ? 'Closed polygons: click for open polylines' : 'Open polylines: click for closed polygons';
  setProp(closed, 'title', title);
  setProp(closed, 'disabled', s.lock.includes('closed'));
  setAttr(newShape, 'aria-pressed', String(pendingNewShape));
}
