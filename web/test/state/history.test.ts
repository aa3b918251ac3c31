import { describe, expect, it } from 'vitest';
import { emptyHistory, LIMIT, record, redo, undo } from '../../src/state/history';
import { DEFAULT_STATE } from '../../src/state/state';
import { Store } from '../../src/state/store';

describe('history', () => {
  it('undoes and redoes in order', () => {
    let h = emptyHistory<number>();
    h = record(h, 1);
    h = record(h, 2); // now at 3
    const u1 = undo(h, 3)!;
    expect(u1.state).toBe(2);
    const u2 = undo(u1.history, 2)!;
    expect(u2.state).toBe(1);
    expect(undo(u2.history, 1)).toBeNull();
    const r1 = redo(u2.history, 1)!;
    expect(r1.state).toBe(2);
    const r2 = redo(r1.history, 2)!;
    expect(r2.state).toBe(3);
    expect(redo(r2.history, 3)).toBeNull();
  });

  it('a new change clears the redo stack', () => {
    let h = record(emptyHistory<number>(), 1);
    h = undo(h, 2)!.history;
    h = record(h, 1);
    expect(redo(h, 5)).toBeNull();
  });

  it('coalesces changes with the same key close in time', () => {
    let h = emptyHistory<number>();
    h = record(h, 0, 'move', 0);
    h = record(h, 1, 'move', 500);
    h = record(h, 2, 'move', 900);
    expect(h.past).toEqual([0]);
    h = record(h, 3, 'move', 5000); // too late: a new step
    expect(h.past).toEqual([0, 3]);
    h = record(h, 4, 'other', 5001);
    expect(h.past).toEqual([0, 3, 4]);
  });

  it('keeps at most LIMIT steps', () => {
    let h = emptyHistory<number>();
    for (let i = 0; i < LIMIT + 20; i++) h = record(h, i);
    expect(h.past).toHaveLength(LIMIT);
    expect(h.past[h.past.length - 1]).toBe(LIMIT + 19);
  });
});

describe('store', () => {
  it('undo covers parameter changes but not the view box', () => {
    const store = new Store(DEFAULT_STATE, () => 0);
    store.set({ ...store.get(), arity: 5 });
    store.set({ ...store.get(), viewBox: [0, 0, 1, 1] });
    store.set({ ...store.get(), levels: 2 });
    expect(store.undo()).toBe(true);
    expect(store.get().levels).toBe(4);
    expect(store.get().viewBox).toEqual([0, 0, 1, 1]);
    expect(store.undo()).toBe(true);
    expect(store.get().arity).toBe(3);
    expect(store.undo()).toBe(false);
    expect(store.redo()).toBe(true);
    expect(store.get().arity).toBe(5);
  });

  it('a drag is one step', () => {
    let t = 0;
    const store = new Store(DEFAULT_STATE, () => t);
    store.checkpoint();
    for (let i = 0; i < 10; i++) {
      t += 16;
      store.set(
        {
          ...store.get(),
          shapes: [
            [
              [i, i],
              [1, 1],
              [2, 0],
            ],
          ],
        },
        { record: false },
      );
    }
    store.dropCheckpointIfUnchanged();
    store.undo();
    expect(store.get().shapes).toBe(DEFAULT_STATE.shapes);
    // A click without movement leaves no empty step.
    const s2 = new Store(DEFAULT_STATE);
    s2.checkpoint();
    s2.dropCheckpointIfUnchanged();
    expect(s2.canUndo()).toBe(false);
  });

  it('a press that changes nothing keeps the redo steps (a click on a point after an undo)', () => {
    const store = new Store(DEFAULT_STATE, () => 0);
    store.set({ ...store.get(), levels: 2 });
    store.undo();
    expect(store.canRedo()).toBe(true);
    store.checkpoint();
    expect(store.canUndo()).toBe(false); // nothing recorded before the document changes
    store.set({ ...store.get(), viewBox: [0, 0, 1, 1] }, { record: false });
    store.dropCheckpointIfUnchanged();
    expect(store.canRedo()).toBe(true);
    expect(store.redo()).toBe(true);
    expect(store.get().levels).toBe(2);
  });

  it('an undo in the middle of a drag: the rest of the drag is a step of its own', () => {
    const store = new Store(DEFAULT_STATE, () => 0);
    store.set({ ...store.get(), levels: 2 });
    store.checkpoint();
    store.set({ ...store.get(), closed: false }, { record: false });
    store.undo(); // back to the state before the drag
    expect(store.get().closed).toBe(DEFAULT_STATE.closed);
    store.set({ ...store.get(), fig3: { shape: 0, vertex: 1 } }, { record: false });
    store.dropCheckpointIfUnchanged();
    store.undo();
    expect(store.get().fig3).toBe(DEFAULT_STATE.fig3);
    expect(store.get().levels).toBe(2);
    store.undo();
    expect(store.get().levels).toBe(DEFAULT_STATE.levels);
  });

  it('tells its listeners what made each change, and what undo and redo would restore', () => {
    const store = new Store(DEFAULT_STATE, () => 0);
    const causes: string[] = [];
    store.subscribe((_s, _prev, cause) => causes.push(cause));
    expect(store.peek('undo')).toBeNull();
    store.set({ ...store.get(), levels: 2 });
    expect(store.peek('undo')?.levels).toBe(DEFAULT_STATE.levels);
    store.undo();
    expect(store.peek('redo')?.levels).toBe(2);
    store.redo();
    expect(causes).toEqual(['set', 'undo', 'redo']);
  });
});
