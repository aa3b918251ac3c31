import { describe, expect, it } from 'vitest';
import {
  changedParts,
  DOC_PARTS,
  historyOutlook,
  unseenParts,
  unseenStepText,
  viewsShowing,
} from '../../src/state/doc-parts';
import { DEFAULT_STATE, DOC_KEYS } from '../../src/state/state';
import { Store } from '../../src/state/store';

const moved3d = { ...DEFAULT_STATE, controlPoints3d: [0, 0, 1, 1, 0, 0, 0, 1, 0] };
const moved2d = {
  ...DEFAULT_STATE,
  shapes: [
    [
      [0, 0],
      [1, 0],
      [1, 1],
    ],
  ] as const,
};

describe('the parts of the document', () => {
  it('every field undo covers is in exactly one part', () => {
    const keys = DOC_PARTS.flatMap((p) => p.keys);
    expect([...keys].sort()).toEqual([...DOC_KEYS].sort());
  });

  it('a 3D edit is seen in the 3D view only; the scheme in every view; the level in 2D and scaling', () => {
    expect(changedParts(DEFAULT_STATE, moved3d).map((p) => p.name)).toEqual(['the 3D control points']);
    expect(unseenParts(DEFAULT_STATE, moved3d, '3d')).toEqual([]);
    expect(unseenParts(DEFAULT_STATE, moved3d, '2d').map((p) => p.name)).toEqual(['the 3D control points']);
    expect(unseenParts(DEFAULT_STATE, moved3d, 'scaling')).toHaveLength(1);
    const scheme = { ...DEFAULT_STATE, arity: 5 };
    for (const view of ['2d', '3d', 'scaling'] as const) expect(unseenParts(DEFAULT_STATE, scheme, view)).toEqual([]);
    const level = { ...DEFAULT_STATE, levels: 2 };
    expect(unseenParts(DEFAULT_STATE, level, '3d').map((p) => p.name)).toEqual(['the level']);
    expect(unseenParts(DEFAULT_STATE, level, 'scaling')).toEqual([]);
    expect(viewsShowing(unseenParts(DEFAULT_STATE, level, '3d'))).toEqual(['2d', 'scaling']);
  });

  it('the camera and the view box are no part of it', () => {
    const moved = { ...DEFAULT_STATE, yaw: 12, viewBox: [0, 0, 1, 1] as const, view: '3d' as const };
    expect(changedParts(DEFAULT_STATE, moved)).toEqual([]);
  });

  it('the notice says what changed, where it shows, and how to get it back', () => {
    const parts = unseenParts(DEFAULT_STATE, { ...moved2d, closed: !DEFAULT_STATE.closed }, '3d');
    expect(unseenStepText('undo', parts, '3d')).toBe(
      'Undo took back a change to the 2D control points and open or closed polygons (2D playground), ' +
        'which this view does not show. Redo (Ctrl+Shift+Z) brings it back.',
    );
    const level = unseenParts(DEFAULT_STATE, { ...DEFAULT_STATE, levels: 1 }, '3d');
    expect(unseenStepText('redo', level, '3d')).toBe(
      'Redo brought back a change to the level (2D playground and Scaling functions), which this view does not ' +
        'show. Undo (Ctrl+Z) takes it back again.',
    );
  });

  it('the outlook of the history from each view', () => {
    const store = new Store(DEFAULT_STATE, () => 0);
    expect(historyOutlook(store, '3d')).toEqual({ canUndo: false, canRedo: false, undoUnseen: null, redoUnseen: null });
    store.set(moved2d);
    expect(historyOutlook(store, '2d').undoUnseen).toBeNull();
    expect(historyOutlook(store, '3d')).toEqual({
      canUndo: true,
      canRedo: false,
      undoUnseen: 'the 2D control points (2D playground)',
      redoUnseen: null,
    });
    store.undo();
    expect(historyOutlook(store, 'scaling').redoUnseen).toBe('the 2D control points (2D playground)');
    expect(historyOutlook(store, 'scaling').canUndo).toBe(false);
  });
});
