// Keeps the address bar in step with the state: history.replaceState (no history flood), at most
// once per URL_THROTTLE_MS while the state changes, and at once when asked (before a link is copied
// or the page is left). A link that fits is written at once; a compressed one when it is ready,
// unless a newer state came meanwhile. A throttled write waits for an idle moment of the page (up to
// URL_IDLE_WAIT_MS): replaceState takes milliseconds of the main thread, and during a drag a write
// that lands inside a frame's work delays that frame.

import type { AppState } from '../state/state';

const URL_THROTTLE_MS = 250;
/** How long a due write may wait for the page to be idle (between two frames) before it is made anyway. */
const URL_IDLE_WAIT_MS = 250;

export interface UrlSync {
  /** Writes the current state's link now (a compressed one when the promise resolves). */
  flush(): Promise<void>;
  /** Writes it soon (throttled). */
  schedule(): void;
}

/** A link ("?…" or "?…#z=…") now, or a promise of one. */
export type LinkOf = (s: AppState) => string | Promise<string>;

/** `linkOf` gives the part after the path; `after` runs after each write. */
export function urlSync(get: () => AppState, linkOf: LinkOf, after: () => void): UrlSync {
  let timer = 0;
  let idle = 0;
  let last = '';
  let sequence = 0;
  const write = (link: string): void => {
    const url = `${location.pathname}${link}`;
    if (url !== last) {
      history.replaceState(null, '', url);
      last = url;
    }
    after();
  };
  const flush = async (): Promise<void> => {
    if (timer) clearTimeout(timer);
    if (idle) cancelIdleCallback(idle);
    timer = 0;
    idle = 0;
    const mine = ++sequence;
    const link = linkOf(get());
    if (typeof link === 'string') write(link);
    else {
      const made = await link;
      if (mine === sequence) write(made);
    }
  };
  const schedule = (): void => {
    if (timer || idle) return;
    timer = window.setTimeout(() => {
      timer = 0;
      if (typeof requestIdleCallback !== 'function') void flush();
      else idle = requestIdleCallback(() => void flush(), { timeout: URL_IDLE_WAIT_MS });
    }, URL_THROTTLE_MS);
  };
  addEventListener('pagehide', () => void flush());
  return { flush, schedule };
}
