import { describe, expect, it } from 'vitest';
import { REDO_TITLE, UNDO_TITLE, undoTitle } from '../../src/ui/undo-buttons';

describe('undo button titles', () => {
  it('name the shortcut, and what a step would change out of sight', () => {
    expect(undoTitle(UNDO_TITLE, null)).toBe('Undo (Ctrl+Z)');
    expect(undoTitle(REDO_TITLE, 'the 3D control points (3D curves)')).toBe(
      'Redo (Ctrl+Shift+Z): changes the 3D control points (3D curves), which this view does not show',
    );
  });
});
