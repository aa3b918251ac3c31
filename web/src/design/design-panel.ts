// "Your scheme": whether the views draw the family or the editor's mask, the mask's parameter
// (slider and exact value), its smoothness against the parameter, and the library of schemes.

import { type LibraryScheme, schemeLibrary } from '../core/library';
import type { Actions } from '../state/actions';
import { maskName } from '../state/mask-name';
import { type AppState, drawnMask, type UserMaskSpec } from '../state/state';
import type { Store } from '../state/store';
import { h, NoticeSlot, setProp, setText } from '../ui/dom';
import { setSource } from './design-actions';
import { LibrarySection } from './library-section';
import { libraryMatch, type ParameterRange, rangeFor, referencesFor } from './parameter-range';
import { ParameterSection } from './parameter-section';
import { SweepSection } from './sweep/sweep-section';
import './design.css';

function library(): LibraryScheme[] {
  try {
    return schemeLibrary();
  } catch {
    return [];
  }
}

export class DesignPanel {
  readonly el: HTMLElement;
  private readonly draw = h('input', { type: 'checkbox', 'data-testid': 'mask-draw' });
  private readonly drawn = h('p', { class: 'subtle', 'data-testid': 'drawn-scheme' });
  private readonly notice: NoticeSlot;
  private readonly parameter: ParameterSection;
  private readonly sweep: SweepSection;
  private range: ParameterRange;
  private match: LibraryScheme | undefined;
  private shownMask: UserMaskSpec | null | undefined = undefined;

  constructor(store: Store, actions: Actions) {
    const s = store.get();
    this.match = s.userMask ? libraryMatch(s.userMask, library()) : undefined;
    this.range = rangeFor(this.match, s.paramValue);
    this.parameter = new ParameterSection(
      actions,
      () => this.range,
      (r) => {
        this.range = r;
        this.update(store.get());
      },
    );
    this.sweep = new SweepSection(
      actions,
      () => this.range,
      () => referencesFor(this.match),
    );
    this.draw.addEventListener('change', () => {
      const why = setSource(actions, this.draw.checked ? 'mask' : 'family');
      this.notice.set(why);
      if (why) this.draw.checked = !this.draw.checked;
    });
    const yours = h(
      'section',
      { class: 'panel-section design', 'data-testid': 'design' },
      h('h2', { text: 'Your scheme' }),
      h('label', { class: 'check' }, this.draw, ' Draw the mask of the editor in every view'),
      this.drawn,
      this.parameter.el,
      this.sweep.el,
    );
    this.notice = new NoticeSlot(yours);
    const lib = new LibrarySection(actions, (p) => {
      this.match = p;
      if (p.parameter) this.range = { lo: p.parameter.low, hi: p.parameter.high };
      this.update(store.get());
    });
    this.el = h('div', { class: 'design-panel' }, yours, lib.el);
    store.subscribe((st) => this.update(st));
    this.update(s);
  }

  update(s: AppState): void {
    if (s.userMask !== this.shownMask) {
      const first = this.shownMask === undefined;
      this.shownMask = s.userMask;
      const match = s.userMask ? libraryMatch(s.userMask, library()) : undefined;
      if (!first && match !== this.match) {
        this.match = match;
        this.range = rangeFor(match, s.paramValue);
      }
    }
    this.draw.checked = s.source === 'mask' && s.userMask !== null;
    setProp(this.draw, 'disabled', s.userMask === null);
    const mask = drawnMask(s);
    setText(
      this.drawn,
      mask
        ? `Every view draws ${maskName(mask)}.`
        : `Every view draws the ${s.points}-point scheme with a = ${s.arity}.`,
    );
    this.parameter.update(s);
    this.sweep.update(s);
  }
}

export function mountDesignPanel(el: HTMLElement, store: Store, actions: Actions): DesignPanel {
  const p = new DesignPanel(store, actions);
  el.append(p.el);
  return p;
}
