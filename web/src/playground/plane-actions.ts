// The 2D playground's actions that need its own modules (presets, the import parser); the rest of
// what the controls ask for is in state/actions.ts. Each returns the reason it refused, or null.

import { Actions } from '../state/actions';
import { budgetProblem, type Refusal } from '../state/budget';
import { LOCK_LABELS, lockConflicts } from '../state/locks';
import { drawnArity } from '../state/state';
import { importPoints } from './import-points';
import { applyPreset, findPreset } from './presets';

export class PlaneActions extends Actions {
  preset(id: string): Refusal {
    if (this.locked('preset')) return 'Presets are locked in this link.';
    const p = findPreset(id);
    if (!p) return `No preset ${JSON.stringify(id)}.`;
    // The paper's figures are drawn by the paper's schemes: a preset draws the family again
    // (unless the link locks the mask).
    const figure = applyPreset(this.s, p);
    const next = this.locked('mask') ? figure : { ...figure, source: 'family' as const };
    const locked = lockConflicts(this.s, next);
    if (locked.length)
      return `This preset would change ${locked.map((l) => LOCK_LABELS[l]).join(' and ')}, locked in this link.`;
    this.store.set(next);
    return null;
  }

  /** Replaces all points with pasted CSV or JSON; nothing changes unless the whole text is valid. */
  importText(text: string): Refusal {
    if (this.locked('edit')) return 'Editing the points is locked in this link.';
    const r = importPoints(text);
    if (!r.ok) return `Nothing imported. ${r.error}`;
    const closed = r.closed ?? this.s.closed;
    if (closed !== this.s.closed && this.locked('closed'))
      return `Nothing imported: the text says ${closed ? 'closed' : 'open'}, and open/closed is locked in this link.`;
    const budget = budgetProblem(r.shapes, drawnArity(this.s), this.s.levels, closed);
    if (budget) return `Nothing imported. ${budget}`;
    this.store.set({ ...this.s, shapes: r.shapes, closed, fig3: null, viewBox: null });
    return null;
  }
}
