// Mounts the 3D view (web/src/space/) in the app at ?view=3d. The view keeps its own state type;
// this module maps the app's state to it and back, and sends the view's changes through the store
// (so they are undoable where they belong to the document, and the URL follows via main.ts).
//
// The scheme (points N, arity a) is shared with the 2D playground: a change made in the 3D view
// goes through Actions.setScheme, which refuses what the 2D view could not draw, and the side
// panel's scheme controls drive the 3D view through the store.

import { drawingKey } from '../core/schemes';
import { type Actions, loweredLevelNote, type SchemeChange } from '../state/actions';
import { maskOverflowProblem } from '../state/budget';
import { historyOutlook } from '../state/doc-parts';
import type { AppState } from '../state/state';
import type { Store } from '../state/store';
import type { MountedView } from '../state/view';
import { h } from '../ui/dom';
import { undoButtons } from '../ui/undo-buttons';
import { sliceOf, toSpaceState } from './slice';
import { mountSpaceView, type SpaceViewHandle } from './space-view';
import type { SpaceViewState } from './state';

/** Whether two views refine with the same mask (or both with the scheme). */
function sameMask(a: SpaceViewState, b: SpaceViewState): boolean {
  const key = (v: SpaceViewState): string => (v.mask ? drawingKey(v.points, v.arity, v.mask) : '');
  return key(a) === key(b);
}

function sameNumbers(a: readonly number[] | null, b: readonly number[] | null): boolean {
  if (a === b) return true;
  if (a === null || b === null || a.length !== b.length) return false;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) return false;
  return true;
}

/**
 * The 3D view's fields written into the app's state, the scheme left alone. Arrays that did not
 * change keep their identity: the store compares by identity to decide what is an undo step, and a
 * camera drag must not become one.
 */
export function withSpaceState(s: AppState, v: SpaceViewState): AppState {
  const slice = sliceOf(v);
  return {
    ...s,
    ...slice,
    levels3d: sameNumbers(s.levels3d, v.levels) ? s.levels3d : [...v.levels],
    controlPoints3d: sameNumbers(s.controlPoints3d, v.controlPoints)
      ? s.controlPoints3d
      : v.controlPoints === null
        ? null
        : [...v.controlPoints],
  };
}

/** Field-by-field equality of two view states (arrays by value). */
export function sameSpaceState(a: SpaceViewState, b: SpaceViewState): boolean {
  return (
    a.curve === b.curve &&
    a.samples === b.samples &&
    a.phase === b.phase &&
    a.r === b.r &&
    a.b === b.b &&
    a.points === b.points &&
    a.arity === b.arity &&
    sameNumbers(a.levels, b.levels) &&
    a.yaw === b.yaw &&
    a.pitch === b.pitch &&
    a.zoom === b.zoom &&
    a.projection === b.projection &&
    a.context === b.context &&
    a.exact === b.exact &&
    sameNumbers(a.controlPoints, b.controlPoints) &&
    sameMask(a, b)
  );
}

/** Why a change the 3D view asks for is not allowed by the link's locks, or null. */
function lockRefusal(s: AppState, v: SpaceViewState): string | null {
  const locked = (name: AppState['lock'][number]): boolean => s.lock.includes(name);
  if (locked('preset') && v.curve !== s.curve) return 'The curve is locked in this link.';
  if (locked('levels') && !sameNumbers(v.levels, s.levels3d)) return 'The levels are locked in this link.';
  if (
    locked('edit') &&
    (!sameNumbers(v.controlPoints, s.controlPoints3d) ||
      v.samples !== s.samples ||
      v.phase !== s.phase ||
      v.r !== s.r ||
      v.b !== s.b)
  ) {
    return 'Editing the points is locked in this link.';
  }
  return null;
}

/**
 * Why the drawn mask could not refine the 3D curve as `v` would have it (more levels, points moved
 * far out, a larger radius: its points would overflow), or null. Asked before the change is taken,
 * as a tension value is, so that the view keeps its picture and says why; a state the core already
 * refused (a link's) does not hold every other change back.
 */
function overflowRefusal(s: AppState, v: SpaceViewState): string | null {
  if (s.source !== 'mask' || s.userMask === null) return null;
  const same =
    sameNumbers(v.levels, s.levels3d) &&
    sameNumbers(v.controlPoints, s.controlPoints3d) &&
    v.samples === s.samples &&
    v.r === s.r;
  if (same) return null;
  const why = maskOverflowProblem(withSpaceState(s, v), s.userMask, s.paramValue);
  return why !== null && maskOverflowProblem(s, s.userMask, s.paramValue) === null ? why : null;
}

/** The undo coalescing key of a change: a drag or a run of edits of one kind is one step. */
function changeKey(s: AppState, v: SpaceViewState): string {
  if (!sameNumbers(v.controlPoints, s.controlPoints3d)) return 'space-points';
  if (!sameNumbers(v.levels, s.levels3d)) return 'space-levels';
  return 'space';
}

/**
 * The view's Undo and Redo (the page's one history: an undo here may take back an edit of another
 * view, and the buttons' titles say so beforehand), kept enabled from the store.
 */
function historyTools(store: Store, actions: Actions): HTMLElement {
  const buttons = undoButtons({ undo: 'space-undo', redo: 'space-redo' }, actions);
  const show = (): void => buttons.show(historyOutlook(store, '3d'));
  show();
  store.subscribe(show);
  return h('span', { class: 'space-history', role: 'group', 'aria-label': 'History' }, buttons.undo, buttons.redo);
}

export function mountSpaceApp(el: HTMLElement, store: Store, actions: Actions): MountedView {
  let handle: SpaceViewHandle | null = null;
  /** True while a control point is dragged: the drag is one undo step (store.checkpoint). */
  let dragging = false;
  /** The view's state as the view last saw it: a store change equal to it needs no redraw. */
  let seen: SpaceViewState = toSpaceState(store.get());

  const refuse = (message: string): void => {
    seen = toSpaceState(store.get());
    handle?.update(seen);
    handle?.notify([message]);
  };

  /** True while the view's own change is written: the view already shows it. */
  let applying = false;

  const onChange = (v: SpaceViewState): void => {
    const s = store.get();
    const locked = lockRefusal(s, v) ?? overflowRefusal(s, v);
    if (locked) {
      refuse(locked);
      return;
    }
    const schemeChanged = v.points !== s.points || v.arity !== s.arity;
    applying = true;
    try {
      let lowered: SchemeChange['lowered'] = null;
      if (schemeChanged) {
        // The 2D level is not shown here: one that the new scheme takes over the budget goes down.
        const change = actions.changeScheme(v.points, v.arity, true);
        const why = change.refusal;
        if (why) {
          applying = false;
          refuse(why.startsWith('No such scheme') ? why : `The 2D playground shares the scheme: ${why}`);
          return;
        }
        lowered = change.lowered;
      }
      if (lowered) {
        handle?.notify([loweredLevelNote(lowered)]);
      }
      // After a scheme change, the same key folds the rest of the change (a preset's samples and
      // levels) into the scheme's undo step.
      const opts = dragging ? { record: false } : { key: schemeChanged ? 'scheme' : changeKey(s, v) };
      store.set(withSpaceState(store.get(), v), opts);
    } finally {
      applying = false;
    }
    seen = toSpaceState(store.get());
    if (!sameSpaceState(seen, v)) handle?.update(seen);
  };

  const onPointDrag = (on: boolean): void => {
    dragging = on;
    if (on) store.checkpoint();
    else store.dropCheckpointIfUnchanged();
  };
  handle = mountSpaceView(el, seen, onChange, { active: false, tools: historyTools(store, actions), onPointDrag });

  store.subscribe((s) => {
    if (applying) return;
    const v = toSpaceState(s);
    if (sameSpaceState(v, seen)) return;
    seen = v;
    handle?.update(v);
  });

  return {
    setActive(active) {
      el.hidden = !active;
      handle?.setActive(active);
    },
  };
}
