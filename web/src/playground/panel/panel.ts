// The side panel: the scheme controls, then the 2D playground's sections (presets, layers,
// comparison, the Fig. 3 overlay, readouts and import). Each section reads the state to show it and
// sends requests to the actions; a refused request is explained in place.

import { type SchemeInfo, schemeInfo } from '../../core/schemes';
import type { AppState } from '../../state/state';
import { h } from '../../ui/dom';
import type { PlaneActions } from '../plane-actions';
import { CompareSection } from './compare-section';
import { Fig3Section } from './fig3-section';
import { ImportSection } from './import-section';
import { LayersSection } from './layers-section';
import { PresetsSection } from './presets-section';
import { ReadoutsSection } from './readouts-section';
import { SchemeSection } from './scheme-section';

export class Panel {
  readonly el: HTMLElement;
  private readonly scheme: SchemeSection;
  private readonly presets: PresetsSection;
  private readonly layers: LayersSection;
  private readonly compare: CompareSection;
  private readonly fig3: Fig3Section;
  private readonly readouts = new ReadoutsSection();
  private readonly importer: ImportSection;
  /** The 2D sections with controls, each shown from the state alone (no call to the core). */
  private readonly controls: readonly { update(s: AppState): void }[];

  constructor(actions: PlaneActions) {
    this.scheme = new SchemeSection(actions);
    this.presets = new PresetsSection(actions);
    this.layers = new LayersSection(actions);
    this.compare = new CompareSection(actions);
    this.fig3 = new Fig3Section(actions);
    this.importer = new ImportSection(actions);
    this.controls = [this.presets, this.layers, this.compare, this.fig3, this.importer];
    const plane = [this.presets, this.layers, this.compare, this.fig3, this.readouts, this.importer];
    // Everything but the scheme belongs to the 2D playground; other views hide it (body[data-view]).
    for (const sec of plane) sec.el.classList.add('only-2d');
    this.el = h('div', { id: 'controls', class: 'controls' }, this.scheme.el, ...plane.map((sec) => sec.el));
  }

  /**
   * Every control shows `s`, without asking the core (the scheme's name and the readouts wait for
   * `update`): called as soon as the panel is on the page. A handler sends what its fields show, so
   * a field used before it showed the link sent a placeholder with it (the scheme's points option
   * N = 2, the comparison's "nothing"), and a locked control was live until then.
   */
  showControls(s: AppState): void {
    this.scheme.update(s, null);
    for (const sec of this.controls) sec.update(s);
  }

  update(s: AppState): void {
    // Sections hidden outside the 2D view drop their notices: a hidden `notice` would duplicate the shown view's.
    if (s.view !== '2d') {
      const notices = [this.presets, this.compare, this.fig3, this.importer].map((sec) => sec.notice);
      for (const n of [...notices, this.scheme.levelsNotice]) n.set(null);
    }
    let info: SchemeInfo | null = null;
    try {
      // Kept by core/schemes.ts for the last scheme: a drag asks on every change.
      info = schemeInfo(s.points, s.arity);
    } catch {
      info = null;
    }
    this.scheme.update(s, info);
    for (const sec of this.controls) sec.update(s);
    this.readouts.update(s, info);
  }
}
