// "Your scheme": whether the views draw the family or the editor's mask, the mask's parameter
// (slider and exact value), its smoothness against the parameter, and the library of schemes.

import type { LibraryScheme } from '../core/library';
import type { Actions } from '../state/actions';
import { maskName } from '../state/mask-name';
import { type AppState, drawnMask, type UserMaskSpec } from '../state/state';
import type { Store } from '../state/store';
import { h, NoticeSlot, setProp, setText } from '../ui/dom';
import { setParamRange, setSource } from './design-actions';
import { LibrarySection } from './library-section';
import { libraryMatch, libraryOrNone, type ParameterRange, referencesFor, shownRange } from './parameter-range';
import { ParameterSection } from './parameter-section';
import { SweepSection } from './sweep/sweep-section';
import './design.css';

export class DesignPanel {
  readonly el: HTMLElement;
  private readonly draw = h('input', { type: 'checkbox', 'data-testid': 'mask-draw' });
  private readonly drawn = h('p', { class: 'subtle', 'data-testid': 'drawn-scheme' });
  private readonly notice: NoticeSlot;
  private readonly parameter: ParameterSection;
  private readonly sweep: SweepSection;
  /** The library scheme the typed mask is (its published values are marked on the sweep), by mask. */
  private match: { mask: UserMaskSpec | null; scheme: LibraryScheme | undefined } = { mask: null, scheme: undefined };

  constructor(
    private readonly store: Store,
    actions: Actions,
  ) {
    const s = store.get();
    // The range is the state's (a link carries it): the one set, or the mask's default.
    const range = (): ParameterRange => shownRange(this.store.get());
    this.parameter = new ParameterSection(actions, range, (r) => setParamRange(actions, r));
    this.sweep = new SweepSection(actions, range, () => referencesFor(this.libraryScheme(this.store.get())));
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
    // A scheme loaded from the library brings its range with it (loadMask clears the one set).
    const lib = new LibrarySection(actions, () => this.update(store.get()));
    this.el = h('div', { class: 'design-panel' }, yours, lib.el);
    store.subscribe((st) => this.update(st));
    this.update(s);
  }

  /** The library scheme the state's mask is, if any (looked up once per mask). */
  private libraryScheme(s: AppState): LibraryScheme | undefined {
    if (s.userMask !== this.match.mask) {
      const scheme = s.userMask ? libraryMatch(s.userMask, libraryOrNone()) : undefined;
      this.match = { mask: s.userMask, scheme };
    }
    return this.match.scheme;
  }

  update(s: AppState): void {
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
