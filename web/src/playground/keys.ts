// What a key press means in the playground, as plain data (the view carries it out).

import type { Pt } from '../state/plane';
import { roundTo } from '../ui/format';

export type PointKey = { kind: 'none' } | { kind: 'move'; to: Pt } | { kind: 'delete' } | { kind: 'release' };

const STEPS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

/** A key on a focused control point at `p`: arrows move it a pixel (Shift: ten) at zoom k. */
export function pointKeyAction(e: KeyboardEvent, p: Pt | undefined, k: number): PointKey {
  const step = STEPS[e.key];
  if (step) {
    if (!p) return { kind: 'none' };
    const px = e.shiftKey ? 10 : 1;
    const res = 0.5 / k;
    return { kind: 'move', to: [roundTo(p[0] + (step[0] * px) / k, res), roundTo(p[1] + (step[1] * px) / k, res)] };
  }
  if (e.key === 'Delete' || e.key === 'Backspace') return { kind: 'delete' };
  if (e.key === 'Escape') return { kind: 'release' };
  return { kind: 'none' };
}

/**
 * A key anywhere on the page: Delete (or Backspace) for a selected point on the stage. Undo and
 * redo are the page's, in every view (app/history-keys.ts).
 */
export function globalKeyAction(e: KeyboardEvent, hasSelection: boolean): 'none' | 'delete' {
  const t = e.target as HTMLElement;
  const onStage = t === document.body || t.closest?.('.stage');
  if ((e.key === 'Delete' || e.key === 'Backspace') && hasSelection && onStage) {
    // A focused point handles its own Delete.
    if (t.closest?.('[data-testid="control-point"]')) return 'none';
    return 'delete';
  }
  return 'none';
}
