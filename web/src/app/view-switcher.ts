// The header's view buttons and the sections the views live in: each view's code is loaded and the
// view built the first time it is shown (a link to the 3D view never loads the 2D playground), and
// only the shown one is active (lazy-views.ts: a view whose code is still on its way, or failed).

import { VIEWS, type ViewName } from '../state/state';
import type { MountedView, ViewContext } from '../state/view';
import { h } from '../ui/dom';
import { nextTask } from '../ui/tasks';
import { LazyViews, type LoadProblem } from './lazy-views';
import { VIEW_LABELS, viewLoader } from './views';

export interface ViewSwitcher {
  /**
   * Shows `view` (loading and building it if needed); `viewLocked` disables the other buttons.
   * Resolves once it is shown, or its load failed (and the page says so).
   */
  show(view: ViewName, viewLocked: boolean): Promise<void>;
  /** Starts loading the code of `view` without showing it. */
  preload(view: ViewName): void;
  /** Starts loading the code of every view: shown later, offline too, none needs a fetch. */
  preloadAll(): void;
}

/** Loads a view's code; resolves to what builds the view. */
export type ViewLoader = () => Promise<() => MountedView>;

/** Why a load failed, in words for the page. */
const reason = (error: unknown): string => (error instanceof Error ? error.message : String(error));

/**
 * `ownLoaders` load the views that make their own element (and place it); the others come from
 * views.ts, each in a section of `container`.
 */
export function viewSwitcher(
  switcher: HTMLElement,
  container: HTMLElement,
  ctx: ViewContext,
  ownLoaders: ReadonlyMap<ViewName, ViewLoader>,
): ViewSwitcher {
  const inSection = async (name: ViewName): Promise<() => MountedView> => {
    const load = viewLoader(name);
    if (!load) throw new Error(`no view ${name}`);
    const factory = await load();
    return () => {
      const el = h('section', { id: `view-${name}`, class: 'view', 'aria-label': VIEW_LABELS[name] });
      container.append(el);
      return factory(el, ctx);
    };
  };
  // Made only when a load fails: the page's layout is the same without it.
  let notice: HTMLElement | null = null;
  const report = (problem: LoadProblem<ViewName>): void => {
    if (problem === null) {
      if (notice) notice.hidden = true;
      return;
    }
    notice ??= container.insertAdjacentElement(
      'afterbegin',
      h('p', { class: 'notice error', 'data-testid': 'notice', role: 'alert' }),
    ) as HTMLElement;
    notice.textContent =
      `The ${VIEW_LABELS[problem.name]} view could not be loaded (${reason(problem.error)}). ` +
      'Check the connection and reload the page.';
    notice.hidden = false;
  };
  const views = new LazyViews<ViewName, MountedView>({
    load: async (name) => {
      const build = await (ownLoaders.get(name) ?? (() => inSection(name)))();
      // The chunk was evaluated in this task: the view is built in the next one.
      await nextTask();
      return build;
    },
    report,
  });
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
      return views.show(view);
    },
    preload(view) {
      void views.preload(view);
    },
    preloadAll() {
      for (const name of VIEWS) void views.preload(name);
    },
  };
}
