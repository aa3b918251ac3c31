// Compare: overlay d3's Catmull-Rom, a second scheme of the family or the typed mask on the refined curve.

import { COMPARE_STYLE } from '../../draw/styles';
import { type AppState, type Compare, MAX_ARITY, MIN_ARITY } from '../../state/state';
import { h, NoticeSlot, setProp } from '../../ui/dom';
import { compareProblem } from '../compare-problem';
import type { PlaneActions } from '../plane-actions';
import { pointsSelect, type Section, section, swatch } from './parts';

export class CompareSection implements Section {
  readonly el: HTMLElement;
  readonly notice: NoticeSlot;
  /** Why the chosen comparison is not drawn now (see compareProblem), apart from a refused choice. */
  private readonly left: NoticeSlot;
  private readonly kind = h('select', { 'data-testid': 'compare-kind', 'aria-label': 'Compare with' });
  private readonly points = pointsSelect('compare-points', 'Points N of the second scheme');
  private readonly arity = h('input', {
    type: 'number',
    min: MIN_ARITY,
    max: MAX_ARITY,
    step: 1,
    'data-testid': 'compare-arity',
    'aria-label': 'Arity of the second scheme',
  });
  private readonly row: HTMLElement;

  constructor(private readonly actions: PlaneActions) {
    this.kind.append(
      h('option', { value: 'none', text: 'nothing' }),
      h('option', { value: 'catmull-rom', text: 'Catmull–Rom (d3-shape)' }),
      h('option', { value: 'scheme', text: 'another scheme' }),
      h('option', { value: 'mask', text: 'your mask (the editor’s)' }),
    );
    this.row = h(
      'div',
      { class: 'scheme-grid' },
      h('label', {}, h('span', { text: 'N' }), this.points),
      h('label', {}, h('span', { text: 'a' }), this.arity),
    );
    const overlay = h('label', { class: 'row' }, h('span', { text: 'Overlay ' }), this.kind, swatch(COMPARE_STYLE));
    this.el = section('Compare', overlay, this.row);
    this.notice = new NoticeSlot(this.el);
    this.left = new NoticeSlot(this.el, 'info');
    this.kind.addEventListener('change', () => this.onChange());
    this.points.addEventListener('change', () => this.onChange());
    this.arity.addEventListener('input', () => this.arity.value !== '' && this.onChange());
  }

  private onChange(): void {
    const kind = this.kind.value;
    let c: Compare = { kind: 'none' };
    if (kind === 'catmull-rom') c = { kind: 'catmull-rom' };
    if (kind === 'mask') c = { kind: 'mask' };
    if (kind === 'scheme') {
      if (this.arity.value === '') this.arity.value = '3';
      c = { kind: 'scheme', points: Number(this.points.value), arity: Number(this.arity.value) };
    }
    this.notice.set(this.actions.setCompare(c));
  }

  update(s: AppState): void {
    this.kind.value = s.compare.kind;
    setProp(this.row, 'hidden', s.compare.kind !== 'scheme');
    if (s.compare.kind === 'scheme') {
      this.points.value = String(s.compare.points);
      if (document.activeElement !== this.arity) this.arity.value = String(s.compare.arity);
    }
    setProp(this.kind, 'disabled', s.lock.includes('compare'));
    this.left.set(s.view === '2d' ? compareProblem(s) : null);
  }
}
