// The one mutable thing: the current state, its undo history, and who to tell when it changes.

import { canRedo, canUndo, emptyHistory, type History, record, redo as redoH, undo as undoH } from './history';
import { type AppState, restoreDoc, sameDoc } from './state';

export interface SetOptions {
  /** Put the previous state on the undo stack (default true when the document changed). */
  readonly record?: boolean;
  /** Coalescing key: changes with the same key close together are one undo step. */
  readonly key?: string;
}

/** What made a change: a set (an edit, or a change outside the document), an undo or a redo. */
export type ChangeCause = 'set' | 'undo' | 'redo';

export type Listener = (state: AppState, prev: AppState, cause: ChangeCause) => void;

export class Store {
  private history: History<AppState> = emptyHistory();
  private listeners: Listener[] = [];
  /**
   * The step a gesture opened (checkpoint): the state before it, recorded with the gesture's first
   * change of the document, so that a press that changes nothing (a click on a point after an
   * undo) leaves the redo steps alone.
   */
  private open: { before: AppState; recorded: boolean } | null = null;

  /** Vets every change (set, undo, redo): returns the state to keep, or `prev` to refuse. */
  private guard: (next: AppState, prev: AppState) => AppState = (next) => next;

  constructor(
    private state: AppState,
    private now: () => number = () => performance.now(),
  ) {}

  /** Installs the guard (the locks of a shared link, state/locks.ts). */
  setGuard(guard: (next: AppState, prev: AppState) => AppState): void {
    this.guard = guard;
  }

  get(): AppState {
    return this.state;
  }

  set(wanted: AppState, opts: SetOptions = {}): void {
    const prev = this.state;
    const next = this.guard(wanted, prev);
    if (next === prev) return;
    if (!sameDoc(prev, next)) {
      if (this.open && !this.open.recorded) {
        this.history = record(this.history, this.open.before, null, this.now());
        this.open.recorded = true;
      } else if (opts.record !== false) this.history = record(this.history, prev, opts.key ?? null, this.now());
    }
    this.state = next;
    this.emit(prev, 'set');
  }

  /**
   * Starts an undo step without changing anything (a drag: the step is the state before it, and
   * the drag's changes, set with `record: false`, fall into it). Nothing is recorded until the
   * document changes.
   */
  checkpoint(): void {
    this.open = { before: this.state, recorded: false };
  }

  /** Ends the step the last checkpoint opened, leaving no step when nothing changed after it. */
  dropCheckpointIfUnchanged(): void {
    const open = this.open;
    this.open = null;
    if (open && !open.recorded) return;
    const last = this.history.past[this.history.past.length - 1];
    if (last && sameDoc(last, this.state)) this.history = { ...this.history, past: this.history.past.slice(0, -1) };
  }

  undo(): boolean {
    return this.travel(undoH(this.history, this.state), 'undo');
  }

  redo(): boolean {
    return this.travel(redoH(this.history, this.state), 'redo');
  }

  /** The state the next undo (or redo) goes back (or forward) to, before the guard; null if none. */
  peek(direction: 'undo' | 'redo'): AppState | null {
    const stack = direction === 'undo' ? this.history.past : this.history.future;
    return stack[stack.length - 1] ?? null;
  }

  /** Moves to the state undo or redo found (if any), through the lock guard. */
  private travel(r: { state: AppState; history: History<AppState> } | null, cause: ChangeCause): boolean {
    if (!r) return false;
    const prev = this.state;
    this.history = r.history;
    this.state = this.guard(restoreDoc(prev, r.state), prev);
    // An undo in the middle of a drag: the rest of the drag is a step of its own from here.
    if (this.open) this.open = { before: this.state, recorded: false };
    if (this.state !== prev) this.emit(prev, cause);
    return true;
  }

  canUndo(): boolean {
    return canUndo(this.history);
  }

  canRedo(): boolean {
    return canRedo(this.history);
  }

  subscribe(fn: Listener): () => void {
    this.listeners.push(fn);
    return () => {
      this.listeners = this.listeners.filter((l) => l !== fn);
    };
  }

  private emit(prev: AppState, cause: ChangeCause): void {
    for (const l of this.listeners) l(this.state, prev, cause);
  }
}
