// The scheme: points N, arity a (shared by every view) and the 2D levels, with the scheme's name.

import type { SchemeInfo } from '../../core/schemes';
import { loweredLevelNote } from '../../state/actions';
import { maskName } from '../../state/mask-name';
import { type AppState, drawnMask, MAX_ARITY, MAX_LEVELS, MIN_ARITY } from '../../state/state';
import { h, NoticeSlot, setProp, setText } from '../../ui/dom';
import { holdsNumber, keptUnlessNumber, whenTypingPauses } from '../../ui/number-field';
import type { PlaneActions } from '../plane-actions';
import { pointsSelect, type Section, section } from './parts';

export class SchemeSection implements Section {
  readonly el: HTMLElement;
  readonly levelsNotice: NoticeSlot;
  private readonly pointsSel = pointsSelect('scheme-points', 'Points N');
  private readonly arityIn: HTMLInputElement;
  private readonly levelsIn: HTMLInputElement;
  private readonly schemeNotice: NoticeSlot;
  /** What a scheme change did to the 2D level, where that level is not shown. */
  private readonly levelChangeNotice: NoticeSlot;
  private readonly schemeName = h('p', { class: 'scheme-name', 'data-testid': 'scheme-name' });
  /** What the controls last showed, so that a refused value the user holds stays in place. */
  private shown: { points: number; arity: number; levels: number } | null = null;

  constructor(private readonly actions: PlaneActions) {
    const number = (testid: string, label: string, min: number, max: number): HTMLInputElement =>
      h('input', {
        type: 'number',
        min,
        max,
        step: 1,
        'data-testid': testid,
        'aria-label': label,
        inputmode: 'numeric',
      });
    this.arityIn = number('scheme-arity', 'Arity a', MIN_ARITY, MAX_ARITY);
    this.levelsIn = number('scheme-levels', 'Levels', 0, MAX_LEVELS);
    const grid = h(
      'div',
      { class: 'scheme-grid' },
      h('label', {}, h('span', { text: 'Points N' }), this.pointsSel),
      h('label', {}, h('span', { text: 'Arity a' }), this.arityIn),
      // The 3D view has its own levels (one panel each): this one is the 2D playground's.
      h('label', { class: 'only-2d' }, h('span', { text: 'Levels' }), this.levelsIn),
    );
    this.el = section('Scheme', grid, this.schemeName);
    this.schemeNotice = new NoticeSlot(this.el);
    this.levelChangeNotice = new NoticeSlot(this.el, 'info');
    this.levelsNotice = new NoticeSlot(this.el);
    // A new N goes with the scheme's arity when the arity field holds no number.
    this.pointsSel.addEventListener('change', () => {
      if (!holdsNumber(this.arityIn)) this.arityIn.value = String(this.actions.store.get().arity);
      this.onScheme(true);
    });
    // While typing, an empty field waits for the number; left empty or holding no number, the
    // field shows the scheme's value again and the notice says why.
    // Typed digits wait for a pause (see whenTypingPauses); a step of the spin buttons applies at once.
    const arityTyped = whenTypingPauses(this.arityIn, () => this.onScheme(false));
    this.arityIn.addEventListener('change', () => {
      arityTyped.cancel();
      this.onScheme(true);
    });
    const levelsTyped = whenTypingPauses(this.levelsIn, () => this.onLevels(false));
    this.levelsIn.addEventListener('change', () => {
      levelsTyped.cancel();
      this.onLevels(true);
    });
  }

  private onScheme(left: boolean): void {
    const empty = keptUnlessNumber(this.arityIn, 'Arity a', this.actions.store.get().arity, left);
    // Outside the 2D view its level is not shown: a scheme over the budget there lowers it.
    const lowerLevel = this.actions.store.get().view !== '2d';
    const change = empty
      ? null
      : this.actions.changeScheme(Number(this.pointsSel.value), Number(this.arityIn.value), lowerLevel);
    const r = empty ?? change?.refusal ?? null;
    this.schemeNotice.set(r);
    const lowered = change?.lowered;
    if (lowered) {
      this.levelChangeNotice.set(loweredLevelNote(lowered));
    }
    this.pointsSel.setAttribute('aria-invalid', String(r !== null && !empty));
    this.arityIn.setAttribute('aria-invalid', String(r !== null && !(empty && left)));
  }

  private onLevels(left: boolean): void {
    const empty = keptUnlessNumber(this.levelsIn, 'Levels', this.actions.store.get().levels, left);
    const r = empty ?? this.actions.setLevels(Number(this.levelsIn.value));
    this.levelsNotice.set(r);
    this.levelsIn.setAttribute('aria-invalid', String(r !== null && !(empty && left)));
  }

  update(s: AppState, info: SchemeInfo | null): void {
    // The controls show the state unless the user is holding a refused value there; a new level
    // lets go of it (its refusal counted the points at the old level).
    const shown = this.shown;
    if (!shown || shown.points !== s.points || shown.arity !== s.arity || shown.levels !== s.levels) {
      this.pointsSel.value = String(s.points);
      this.arityIn.value = String(s.arity);
      this.schemeNotice.set(null);
      this.levelChangeNotice.set(null);
      this.pointsSel.removeAttribute('aria-invalid');
      this.arityIn.removeAttribute('aria-invalid');
    }
    if (!shown || shown.levels !== s.levels) {
      this.levelsIn.value = String(s.levels);
      this.levelsNotice.set(null);
      this.levelsIn.removeAttribute('aria-invalid');
    }
    this.shown = { points: s.points, arity: s.arity, levels: s.levels };
    const lock = new Set(s.lock);
    // Written only where they change: this runs on every frame of a drag.
    setProp(this.pointsSel, 'disabled', lock.has('points'));
    setProp(this.arityIn, 'readOnly', lock.has('arity'));
    setProp(this.arityIn, 'disabled', lock.has('arity'));
    setProp(this.levelsIn, 'disabled', lock.has('levels'));
    // With `src=mask` every view draws the typed mask: naming the family alone misled.
    const mask = drawnMask(s);
    const family = info ? `The ${info.name} scheme` : '';
    const name = info?.name ?? 'family';
    setText(this.schemeName, mask ? `Every view draws ${maskName(mask)}, not the ${name} scheme.` : family);
  }
}
