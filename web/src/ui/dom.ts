// Tiny DOM helpers. Text always goes in through textContent, never as HTML.

type Attrs = Record<string, string | number | boolean | undefined>;
type Child = Node | string | null | undefined | false;

export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Attrs = {},
  ...children: Child[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    if (k === 'text') el.textContent = String(v);
    else if (k === 'class') el.className = String(v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) {
    if (c === null || c === undefined || c === false) continue;
    el.append(typeof c === 'string' ? document.createTextNode(c) : c);
  }
  return el;
}

/**
 * Sets a node's text only when it differs. Writing the same text again still replaces the text
 * node, and the browser styles, lays out and paints that part of the page again: a view that shows
 * the state on every change (every frame of a drag) would pay for each label it holds.
 */
export function setText(node: Node, text: string): void {
  if (node.textContent !== text) node.textContent = text;
}

/** Sets an attribute only when it differs (writing the same value is still a mutation, restyled). */
export function setAttr(el: Element, name: string, value: string): void {
  if (el.getAttribute(name) !== value) el.setAttribute(name, value);
}

/** Sets a property (disabled, hidden, title, ...) only when it differs, for the same reason. */
export function setProp<T extends object, K extends keyof T>(el: T, key: K, value: T[K]): void {
  if (el[key] !== value) el[key] = value;
}

/** A place that shows at most one notice (an error or a hint) and can be cleared. */
export class NoticeSlot {
  readonly el: HTMLElement;
  private current: string | null = null;
  /** The condition last given to follow(). */
  private followed: string | null = null;

  constructor(
    parent: HTMLElement,
    private kind: 'error' | 'info' = 'error',
  ) {
    this.el = h('div', { class: 'notice-slot' });
    parent.append(this.el);
  }

  set(message: string | null): void {
    // Cleared, the slot shows a condition that still stands again at the next follow().
    if (message === null) this.followed = null;
    if (message === this.current) return;
    this.current = message;
    this.el.replaceChildren();
    if (message === null) return;
    const p = h('p', {
      class: `notice ${this.kind}`,
      'data-testid': 'notice',
      role: this.kind === 'error' ? 'alert' : 'status',
    });
    p.textContent = message;
    this.el.append(p);
  }

  get message(): string | null {
    return this.current;
  }

  /**
   * A standing condition's message (a refusal that lasts while the state does), checked on every
   * draw: shown when it starts or changes, taken down when it ends unless another message (an
   * edit's) has replaced it meanwhile.
   */
  follow(condition: string | null): void {
    if (condition === this.followed) return;
    if (condition !== null) this.set(condition);
    else if (this.current === this.followed) this.set(null);
    this.followed = condition;
  }
}

/** A dismissible notice listing lines (used for ignored URL parameters). */
export function dismissibleNotice(parent: HTMLElement, title: string, lines: readonly string[]): HTMLElement {
  const box = h('div', { class: 'notice info dismissible', 'data-testid': 'notice', role: 'status' });
  const close = h('button', {
    type: 'button',
    class: 'dismiss',
    'aria-label': 'Dismiss this notice',
    'data-testid': 'dismiss-notice',
    text: '×',
  });
  close.addEventListener('click', () => box.remove());
  const list = h('ul');
  for (const l of lines) list.append(h('li', { text: l }));
  box.append(close, h('strong', { text: title }), list);
  parent.append(box);
  return box;
}

/** A table's caption and header row: `<caption>` and `<thead>` with one `<th scope=col>` a title. */
export function tableHead(
  caption: string,
  titles: readonly string[],
): [HTMLTableCaptionElement, HTMLTableSectionElement] {
  const row = h('tr', {}, ...titles.map((title) => h('th', { scope: 'col', text: title })));
  return [h('caption', { text: caption }), h('thead', {}, row)];
}

/**
 * Loads the wasm core for a page; if it cannot load, replaces `app` with an alert that says why
 * and resolves to false, so that a page never half-starts without its core.
 */
export async function loadCoreOrExplain(app: HTMLElement, load: () => Promise<void>): Promise<boolean> {
  try {
    await load();
    return true;
  } catch (e) {
    app.replaceChildren(
      h('p', {
        'data-testid': 'notice',
        class: 'notice error',
        role: 'alert',
        text: `The WebAssembly core could not be loaded: ${String(e)}`,
      }),
    );
    return false;
  }
}
