// The notice after an undo or a redo that changed something the shown view does not show. The
// history is one for the page (an undo in the 3D view may take back a 2D edit made before the
// switch); the step is made as asked, and this says what it changed, where that shows (with a
// button to go there, unless the link locks the view), and that the other step brings it back.
// It goes with the next edit or view change, the next step, or its × button.

import type { Actions } from '../state/actions';
import { unseenParts, unseenStepText, viewsShowing } from '../state/doc-parts';
import { type AppState, sameDoc, VIEW_LABELS, type ViewName } from '../state/state';
import type { ChangeCause, Store } from '../state/store';
import { h } from '../ui/dom';

/** Whether a change ends the notice of the last step: an edit, or another view shown. */
function endsNotice(s: AppState, prev: AppState, cause: ChangeCause): boolean {
  return cause === 'set' && (s.view !== prev.view || !sameDoc(s, prev));
}

export function mountUndoNotice(parent: HTMLElement, store: Store, actions: Actions): void {
  // A live region that stays on the page, so that a notice put in it is read out.
  const slot = h('div', { class: 'notice-slot', role: 'status' });
  parent.append(slot);
  const goButton = (view: ViewName): HTMLButtonElement => {
    const b = h('button', {
      type: 'button',
      class: 'undo-notice-go',
      'data-testid': `undo-notice-view-${view}`,
      text: `Go to ${VIEW_LABELS[view]}`,
    });
    b.addEventListener('click', () => actions.setView(view));
    return b;
  };
  const show = (s: AppState, prev: AppState, step: 'undo' | 'redo'): void => {
    const parts = unseenParts(prev, s, s.view);
    if (parts.length === 0) {
      slot.replaceChildren();
      return;
    }
    const close = h('button', {
      type: 'button',
      class: 'dismiss',
      'aria-label': 'Dismiss this notice',
      'data-testid': 'undo-notice-dismiss',
      text: '×',
    });
    close.addEventListener('click', () => slot.replaceChildren());
    const views = s.lock.includes('view') ? [] : viewsShowing(parts).filter((v) => v !== s.view);
    const box = h(
      'div',
      { class: 'notice info dismissible undo-notice', 'data-testid': 'undo-notice' },
      close,
      h('span', { text: unseenStepText(step, parts, s.view) }),
      ...views.map(goButton),
    );
    slot.replaceChildren(box);
  };
  store.subscribe((s, prev, cause) => {
    if (cause !== 'set') show(s, prev, cause);
    else if (slot.firstChild !== null && endsNotice(s, prev, cause)) slot.replaceChildren();
  });
}
