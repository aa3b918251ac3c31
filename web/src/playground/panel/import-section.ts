// Import points: paste CSV or JSON; nothing is replaced unless the whole text is valid.

import type { AppState } from '../../state/state';
import { h, NoticeSlot, setProp } from '../../ui/dom';
import type { PlaneActions } from '../plane-actions';
import { type Section, section } from './parts';

export class ImportSection implements Section {
  readonly el: HTMLElement;
  readonly notice: NoticeSlot;
  private readonly text = h('textarea', {
    rows: 5,
    'data-testid': 'import-text',
    'aria-label': 'Points to import, CSV or JSON',
    placeholder: '0,0\n1,0\n1,1\n0,1\n\n(blank line: next polygon)\nor JSON: [[0,0],[1,0],[1,1]]',
    spellcheck: 'false',
  });
  private readonly button = h('button', { type: 'button', 'data-testid': 'import-apply', text: 'Replace the points' });

  constructor(actions: PlaneActions) {
    this.el = section('Import points', this.text, this.button);
    this.notice = new NoticeSlot(this.el);
    this.button.addEventListener('click', () => {
      const r = actions.importText(this.text.value);
      this.notice.set(r);
      if (!r) this.text.value = '';
    });
  }

  update(s: AppState): void {
    const locked = s.lock.includes('edit');
    setProp(this.button, 'disabled', locked);
    setProp(this.text, 'disabled', locked);
  }
}
