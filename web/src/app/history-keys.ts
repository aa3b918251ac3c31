// Undo and redo from the keyboard, in every view: the document's history is one for the whole
// page (state/store.ts), so its shortcuts belong to the shell, not to a view. Ctrl+Z (Cmd+Z on a
// Mac) undoes, Ctrl+Shift+Z and Ctrl+Y redo; in a text field they are the field's own (the
// browser undoes the typing). The 2D playground keeps Delete for its selected point.

/** What a key press needs to say, as plain data (a KeyboardEvent is one). */
export interface KeyPress {
  readonly key: string;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly shiftKey: boolean;
  readonly target: EventTarget | null;
}

/** Input types whose text the user types (Ctrl+Z there undoes the typing, as browsers do). */
const TEXT_INPUTS = new Set(['text', 'search', 'url', 'email', 'tel', 'password']);

/** Whether `target` is a field the user types text into. */
export function typingIn(target: EventTarget | null): boolean {
  const t = target as { tagName?: unknown; type?: unknown; isContentEditable?: unknown } | null;
  if (t === null || typeof t !== 'object') return false;
  if (t.isContentEditable === true || t.tagName === 'TEXTAREA') return true;
  return t.tagName === 'INPUT' && typeof t.type === 'string' && TEXT_INPUTS.has(t.type);
}

/** The history step a key press asks for, or null. */
export function historyKeyOf(e: KeyPress): 'undo' | 'redo' | null {
  if (!(e.ctrlKey || e.metaKey) || typingIn(e.target)) return null;
  if (e.key === 'z' || e.key === 'Z') return e.shiftKey ? 'redo' : 'undo';
  if (e.key === 'y' || e.key === 'Y') return 'redo';
  return null;
}

/** Sends the page's undo / redo keys to `history` (a key a control handled already is left alone). */
export function listenForHistoryKeys(page: Document, history: { undo(): boolean; redo(): boolean }): void {
  page.addEventListener('keydown', (e) => {
    if (e.defaultPrevented) return;
    const step = historyKeyOf(e);
    if (step === null) return;
    e.preventDefault();
    if (step === 'undo') history.undo();
    else history.redo();
  });
}
