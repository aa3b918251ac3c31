// Presets: the paper's figures and a few more, one click each.

import type { AppState } from '../../state/state';
import { h, NoticeSlot, setProp } from '../../ui/dom';
import type { PlaneActions } from '../plane-actions';
import { PRESETS } from '../presets';
import { type Section, section } from './parts';

export class PresetsSection implements Section {
  readonly el: HTMLElement;
  readonly notice: NoticeSlot;
  private readonly box = h('div', { class: 'presets' });

  constructor(actions: PlaneActions) {
    for (const p of PRESETS) {
      const b = h('button', { type: 'button', 'data-preset': p.id, 'data-testid': `preset-${p.id}`, title: p.note });
      b.textContent = p.label;
      b.addEventListener('click', () => this.notice.set(actions.preset(p.id)));
      this.box.append(b);
    }
    this.el = section('Presets', this.box);
    this.notice = new NoticeSlot(this.el);
  }

  update(s: AppState): void {
    for (const b of this.box.querySelectorAll('button')) setProp(b, 'disabled', s.lock.includes('preset'));
  }
}
