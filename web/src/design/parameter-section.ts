// The shape parameter's controls: a slider over the range and the value typed exactly. The slider's
// steps are exact (1000 equal steps of the range), so that it lands on 1/16 in [-1/16, 1/4].

import type { Actions, Refusal } from '../state/actions';
import type { AppState } from '../state/state';
import { maskParameter, paramValueProblem } from '../state/state';
import { h, NoticeSlot, setProp, setText } from '../ui/dom';
import { add, rationalText, readRational, scale, sub, toNumber } from '../ui/rational';
import { setParamValue } from './design-actions';
import { type ParameterRange, readRange } from './parameter-range';

/** Steps of the slider across the range. */
const SLIDER_STEPS = 1000;

export class ParameterSection {
  readonly el: HTMLElement;
  readonly loIn: HTMLInputElement;
  readonly hiIn: HTMLInputElement;
  private readonly nameEl = h('span', { class: 'param-name', 'data-testid': 'param-name' });
  private readonly slider: HTMLInputElement;
  private readonly valueIn: HTMLInputElement;
  private readonly notice: NoticeSlot;

  constructor(
    private readonly actions: Actions,
    private readonly range: () => ParameterRange,
    onRange: (r: ParameterRange) => Refusal,
  ) {
    this.slider = h('input', {
      type: 'range',
      min: 0,
      max: SLIDER_STEPS,
      step: 1,
      'data-testid': 'param-slider',
      'aria-label': 'Parameter value (slider)',
    });
    this.valueIn = h('input', {
      type: 'text',
      size: 12,
      'data-testid': 'param-value',
      'aria-label': 'Parameter value',
    });
    this.loIn = h('input', { type: 'text', size: 7, 'data-testid': 'param-lo', 'aria-label': 'Range from' });
    this.hiIn = h('input', { type: 'text', size: 7, 'data-testid': 'param-hi', 'aria-label': 'Range to' });
    this.slider.addEventListener('input', () => this.fromSlider());
    this.valueIn.addEventListener('change', () => this.typed());
    this.valueIn.addEventListener('keydown', (e) => {
      if (e.key === 'Enter') this.typed();
    });
    // The range is the state's (URL `pr`): the action judges it as the link's reader does.
    for (const input of [this.loIn, this.hiIn])
      input.addEventListener('change', () => this.notice.set(onRange({ lo: this.loIn.value, hi: this.hiIn.value })));
    this.el = h(
      'div',
      { class: 'param-control', 'data-testid': 'param-control', hidden: true },
      h('label', { class: 'param-row' }, this.nameEl, ' = ', this.valueIn),
      this.slider,
      h('div', { class: 'param-row subtle' }, h('label', {}, 'range ', this.loIn), h('label', {}, ' to ', this.hiIn)),
    );
    this.notice = new NoticeSlot(this.el);
  }

  private fromSlider(): void {
    const r = readRange(this.range());
    if (!r) return;
    const i = BigInt(this.slider.valueAsNumber);
    const value = rationalText(add(r.lo, scale(sub(r.hi, r.lo), i, BigInt(SLIDER_STEPS))));
    this.valueIn.value = value;
    this.notice.set(setParamValue(this.actions, value, { live: true }));
  }

  private typed(): void {
    const text = this.valueIn.value;
    const why = setParamValue(this.actions, text);
    this.notice.set(why);
    // A value the core refused gives way to the one still drawn (the notice quotes it); text that
    // is not a value stays, to be corrected.
    if (why && paramValueProblem(text.trim().replace(/^\+/, '')) === null) {
      this.valueIn.value = this.actions.store.get().paramValue ?? '';
    }
  }

  update(s: AppState): void {
    const name = s.userMask ? maskParameter(s.userMask.coefficients) : null;
    const has = !!name?.ok && name.value !== null;
    setProp(this.el, 'hidden', !has);
    if (!has || !name?.ok) return;
    setText(this.nameEl, name.value ?? '');
    const r = this.range();
    this.loIn.value = r.lo;
    this.hiIn.value = r.hi;
    if (document.activeElement !== this.valueIn) this.valueIn.value = s.paramValue ?? '';
    const read = readRange(r);
    const v = s.paramValue === null ? null : readRational(s.paramValue);
    if (read && v && document.activeElement !== this.slider) {
      const t = (toNumber(v) - toNumber(read.lo)) / (toNumber(read.hi) - toNumber(read.lo));
      this.slider.value = String(Math.round(Math.max(0, Math.min(1, t)) * SLIDER_STEPS));
    }
    if (s.paramValue === null) this.notice.set(`Give ${name.value} a value (type it, or move the slider).`);
    else if (this.notice.message?.startsWith('Give ')) this.notice.set(null);
  }
}
