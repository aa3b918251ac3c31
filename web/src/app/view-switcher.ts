// The header's view buttons and the sections the views live in: each view is built the first time
// it is shown (a link to the 3D view never builds the 2D playground), and only the shown one is active.

import { VIEWS, type ViewName } from '../state/state';
import type { MountedView, ViewContext } from '../state/view';
import { h } from '../ui/dom';
import { VIEW_LABELS, viewFactory } from './views';

export interface ViewSwitcher {
  /** Shows `view` (building it if needed); `viewLocked` disables the other buttons. */
  show(view: ViewName, viewLocked: boolean): void;
}

/**
 * `ownBuilders` build the views that make their own element (and place it); the others come from
 * views.ts, each in a section of `container`.
 */
export function viewSwitcher(
  switcher: HTMLElement,
  container: HTMLElement,
  ctx: ViewContext,
  ownBuilders: ReadonlyMap<ViewName, () => MountedView>,
): ViewSwitcher {
  const mounted = new Map<ViewName, MountedView>();
  const mount = (name: ViewName): MountedView => {
    const existing = mounted.get(name);
    if (existing) return existing;
    const own = ownBuilders.get(name);
    if (own) {
      const view = own();
      mounted.set(name, view);
      return view;
    }
    const el = h('section', { id: `view-${name}`, class: 'view', 'aria-label': VIEW_LABELS[name] });
    container.append(el);
    const factory = viewFactory(name);
    if (!factory) throw new Error(`no view ${name}`);
    const view = factory(el, ctx);
    mounted.set(name, view);
    return view;
  };
  const tabs = new Map<ViewName, HTMLButtonElement>();
  for (const name of VIEWS) {
    const b = h('button', {
      type: 'button',
      'data-testid': `view-${name}`,
      'data-view': name,
      text: VIEW_LABELS[name],
    });
    b.addEventListener('click', () => ctx.actions.setView(name));
    tabs.set(name, b);
    switcher.append(b);
  }
  return {
    show(view, viewLocked) {
      for (const [name, b] of tabs) {
        b.setAttribute('aria-pressed', String(name === view));
        b.disabled = viewLocked && name !== view;
      }
      for (const [name, v] of mounted) if (name !== view) v.setActive(false);
      mount(view).setActive(true);
    },
  };
}
