// The composition root: loads the core, reads the state from the link, builds the layout from the
// features and wires them to one store. Nothing here draws or computes.

import './analysis/analysis.css';
import { mountAnalysisPanel } from './analysis';
import { copyLink } from './app/copy-link';
import { listenForHistoryKeys } from './app/history-keys';
import { linkOf as fullLink, plainLink, readLink } from './app/link';
import { drawableLink } from './app/link-mask';
import { mountUndoNotice } from './app/undo-notice';
import { urlSync } from './app/url-sync';
import { type ViewLoader, viewSwitcher } from './app/view-switcher';
import { mountEmbedChrome, SharePanel, showLocks } from './classroom';
import { prepareScheme } from './core/schemes';
import { loadCore } from './core/wasm';
import { ExportPanel } from './export';
import { loadPlayground, Panel, PlaneActions, type Playground } from './playground';

import { pinLocked } from './state/locks';
import { type AppState, keepStory } from './state/state';
import { Store } from './state/store';
import { dismissibleNotice, h, loadCoreOrExplain, setAttr } from './ui/dom';
import { nextTask, pageRendered } from './ui/tasks';

/**
 * The part of a link after the page's path that reproduces a state: the plain query at once when
 * it fits (keeping a fragment that is not the app's), else the compressed form (app/link.ts).
 */
const linkOf = (s: AppState): string | Promise<string> => {
  const plain = plainLink(s, location.pathname);
  if (plain === null) return fullLink(s, location.pathname);
  return location.hash.startsWith('#z=') ? plain : `${plain}${location.hash}`;
};

/** The body's marks for the CSS: an embedded page, and which view is shown. */
function markPage(s: AppState): void {
  document.body.classList.toggle('embed', s.embed);
  setAttr(document.body, 'data-view', s.view);
}

/**
 * The views in `container` behind the header's switcher; the 2D playground, loaded and built when
 * first shown, comes first.
 */
function mountViews(
  container: HTMLElement,
  store: Store,
  actions: PlaneActions,
): { show(s: AppState): Promise<void>; preload(s: AppState): void; preloadAll(): void; onKey(e: KeyboardEvent): void } {
  let playground: Playground | null = null;
  const loadPlaygroundView: ViewLoader = async () => {
    const { Playground } = await loadPlayground();
    return () => {
      const built = new Playground(store, actions);
      container.prepend(built.el);
      playground = built;
      return built;
    };
  };
  const header = document.getElementById('view-switcher') as HTMLElement;
  const switcher = viewSwitcher(header, container, { store, actions }, new Map([['2d', loadPlaygroundView]]));
  return {
    show: (s) => switcher.show(s.view, s.lock.includes('view')),
    preload: (s) => switcher.preload(s.view),
    preloadAll: () => switcher.preloadAll(),
    // Delete for the 2D playground's selected point (it ignores it when hidden); undo and redo
    // are the page's (app/history-keys.ts).
    onKey: (e) => playground?.onGlobalKey(e),
  };
}

/**
 * The design panel's code, a chunk of its own, asked for at once; the returned call mounts the
 * panel in a task of its own once the code is here. A failed load says so in the panel's place.
 */
function loadDesignPanel(el: HTMLElement, store: Store, actions: PlaneActions): () => Promise<void> {
  const code = import('./design').catch((error: unknown) => {
    const why = error instanceof Error ? error.message : String(error);
    const text = `The design panel could not be loaded (${why}). Check the connection and reload the page.`;
    el.append(h('p', { class: 'notice error', 'data-testid': 'notice', role: 'alert', text }));
    return null;
  });
  return async () => {
    const design = await code;
    await nextTask();
    design?.mountDesignPanel(el, store, actions);
  };
}

/**
 * After the view is up, the other views' code: after its first picture (drawn a panel a frame: a
 * chunk evaluated or a stylesheet added meanwhile re-laid it out under load, start-tasks.spec) and
 * before the worker is warmed (1.5 s, core/refine-client.ts), so that offline too no view needs a fetch.
 */
const PRELOAD_OTHERS_MS = 1000;

/** Shows the link's view, writes the link once, and in a while loads the other views' code. */
async function showFirstView(shown: ReturnType<typeof mountViews>, s: AppState, flush: () => unknown): Promise<void> {
  const viewShown = shown.show(s);
  await nextTask();
  void flush();
  await viewShown;
  await pageRendered();
  setTimeout(() => shown.preloadAll(), PRELOAD_OTHERS_MS);
}

/**
 * The link and what shares it: the URL kept in step with the state, the header's copy and share
 * buttons, the embedded page's chrome and the badges of the link's locks.
 */
function mountSharing(store: Store, app: HTMLElement, link: AppState) {
  const sync = urlSync(
    () => store.get(),
    linkOf,
    () => copy.refresh(),
  );
  const copy = copyLink(() => sync.flush());
  const share = new SharePanel(
    () => store.get(),
    () => sync.flush(),
    linkOf,
  );
  document.getElementById('header-tools')?.append(...copy.elements, share.button);
  document.body.append(share.el);
  const updateEmbed = mountEmbedChrome(link, linkOf);
  showLocks(app, link.lock);
  return { sync, share, updateEmbed };
}

async function main(): Promise<void> {
  const app = document.getElementById('app') as HTMLElement;
  if (!(await loadCoreOrExplain(app, loadCore))) return;

  const parsed = drawableLink(await readLink(location.search, location.hash));
  const store = new Store(parsed.state);
  // A shared link's locks hold for every change, whatever makes it (state/locks.ts).
  // A story step that no longer fits the picture (fewer levels, a deleted vertex) ends the story.
  store.setGuard((next, prev) => keepStory(pinLocked(next, prev)));
  const actions = new PlaneActions(store);

  // Layout: notices and the views, and the side panel (scheme and 2D controls, exports, analysis).
  const notices = h('div', { id: 'notices' });
  const views = h('div', { id: 'views' });
  const side = h('aside', { id: 'side-panel', 'aria-label': 'Controls' });
  const analysis = h('div', { id: 'analysis-panel' });
  const design = h('div', { id: 'design-panel' });
  app.replaceChildren(h('div', { class: 'layout' }, h('div', { class: 'main-column' }, notices, views), side));

  const shown = mountViews(views, store, actions);
  // The link's view and the design panel come in chunks of their own: asked for now, while the start goes on.
  shown.preload(store.get());
  const mountDesign = loadDesignPanel(design, store, actions);
  const panel = new Panel(actions);
  const exportPanel = new ExportPanel(() => store.get());
  panel.showControls(store.get());
  side.append(panel.el, exportPanel.el, analysis, design);
  mountAnalysisPanel(analysis, store, actions, { linkMaskExplained: parsed.maskRefused });

  const { sync, share, updateEmbed } = mountSharing(store, app, parsed.state);
  mountUndoNotice(notices, store, actions);
  if (parsed.ignored.length > 0) {
    const title = 'Some parameters of this link were ignored (their defaults are used):';
    dismissibleNotice(notices, title, parsed.ignored);
  }

  // The page's marks are set at once: the layout does not wait for the view.
  markPage(store.get());
  let lastView = store.get().view;
  store.subscribe((s) => {
    markPage(s);
    if (s.view !== lastView) {
      lastView = s.view;
      void shown.show(s);
    }
    panel.update(s);
    exportPanel.update(s);
    share.update();
    updateEmbed(s);
    sync.schedule();
  });
  // The rest of the start, a task each (ui/tasks.ts): the side panel's contents (the scheme's
  // table and readouts: 30 ms for a = 1001); the design panel, once its code is here; the shown view, once the shell is
  // laid out; the link's first write (history.replaceState took 15 ms under load).
  // The link's scheme first, a small part a task (core/schemes.ts): the side panel and the view read it.
  await prepareScheme(store.get().points, store.get().arity, nextTask, store.get().levels);
  await nextTask();
  panel.update(store.get());
  exportPanel.update(store.get());
  document.addEventListener('keydown', (e) => shown.onKey(e));
  listenForHistoryKeys(document, actions);

  // Before the view, as when it was in the main chunk: the view is laid out beside the panel's
  // final size (its code was asked for with the layout, and is here by now unless the network is slow).
  await mountDesign();
  await pageRendered();
  await showFirstView(shown, store.get(), () => sync.flush());
}

void main();
