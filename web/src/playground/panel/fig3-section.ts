// The Fig. 3 construction: which polygon and coarse vertex to show it at, and its formula.

import { fig3Problem } from '../../draw/fig3';
import type { AppState } from '../../state/state';
import { h, NoticeSlot, setText } from '../../ui/dom';
import { noNumber, whenTypingPauses } from '../../ui/number-field';
import type { PlaneActions } from '../plane-actions';
import { type Section, section } from './parts';

const FORMULA =
  'λ′₃ₖ₋₁ = 2/9 λₖ₋₁ + 7/9 λₖ + 1/9 (λₖ − λₖ₊₁) and λ′₃ₖ₊₁ = 7/9 λₖ + 2/9 λₖ₊₁ + 1/9 (λₖ − λₖ₋₁): a point ' +
  'on each edge at 2/9 from λₖ, moved by a ninth of the other edge.';
const OTHER_SCHEME = 'The construction is the ternary 3-point scheme’s (N = 3, a = 3); choose that scheme to see it.';

export class Fig3Section implements Section {
  readonly el: HTMLElement;
  readonly notice: NoticeSlot;
  /** Why the ticked construction is not drawn (fig3Problem), apart from a refused choice. */
  private readonly left: NoticeSlot;
  private readonly on = h('input', { type: 'checkbox', 'data-testid': 'fig3-toggle' });
  private readonly shape: HTMLInputElement;
  private readonly vertex: HTMLInputElement;
  private readonly note = h('p', { class: 'muted small' });

  constructor(private readonly actions: PlaneActions) {
    const number = (min: number, label: string, testid: string): HTMLInputElement =>
      h('input', { type: 'number', min, step: 1, value: 1, 'aria-label': label, 'data-testid': testid });
    this.shape = number(1, 'Polygon of the construction', 'fig3-shape');
    this.vertex = number(0, 'Coarse vertex k of the construction', 'fig3-vertex');
    const row = h(
      'label',
      { class: 'row' },
      this.on,
      h('span', { text: ' show it at polygon ' }),
      this.shape,
      h('span', { text: ' vertex k = ' }),
      this.vertex,
    );
    this.el = section('Fig. 3 construction', row, this.note);
    this.notice = new NoticeSlot(this.el);
    this.left = new NoticeSlot(this.el, 'info');
    this.on.addEventListener('change', () => this.onChange());
    // While typing, an empty field waits for the number; left empty or holding no number, it
    // shows the construction's value again and the notice says so (it asked for polygon 0, vertex 0).
    // Typed digits wait for a pause (see whenTypingPauses); a step of the spin buttons applies at once.
    for (const field of [this.shape, this.vertex]) {
      const typed = whenTypingPauses(field, () => this.on.checked && this.onChange(false));
      field.addEventListener('change', () => {
        typed.cancel();
        if (this.on.checked) this.onChange(true);
      });
    }
  }

  private onChange(left = true): void {
    const at = this.actions.store.get().fig3;
    const kept = { shape: String((at?.shape ?? 0) + 1), vertex: String(at?.vertex ?? 0) };
    const empty = this.on.checked
      ? (noNumber(this.shape, 'The polygon of the construction', kept.shape) ??
        noNumber(this.vertex, 'The coarse vertex k of the construction', kept.vertex))
      : null;
    if (empty && left) {
      this.shape.value = kept.shape;
      this.vertex.value = kept.vertex;
    }
    const r =
      empty ??
      (this.on.checked
        ? this.actions.setFig3({ shape: Number(this.shape.value) - 1, vertex: Number(this.vertex.value) })
        : this.actions.setFig3(null));
    this.notice.set(r);
  }

  update(s: AppState): void {
    this.on.checked = s.fig3 !== null;
    if (s.fig3) {
      if (document.activeElement !== this.shape) this.shape.value = String(s.fig3.shape + 1);
      if (document.activeElement !== this.vertex) this.vertex.value = String(s.fig3.vertex);
    }
    setText(this.note, s.points === 3 && s.arity === 3 ? FORMULA : OTHER_SCHEME);
    this.left.set(s.view === '2d' ? fig3Problem(s, s.shapes, s.fig3) : null);
  }
}
