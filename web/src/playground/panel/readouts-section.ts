// Readouts: the scheme's support and reproduction degree, the points per level and its mask (or,
// when a typed mask is drawn, that mask; its analysis is in the analysis panel).

import type { SchemeInfo } from '../../core/schemes';
import { maskName } from '../../state/mask-name';
import { type AppState, drawnArity, drawnMask, type MaskAtValue } from '../../state/state';
import { h } from '../../ui/dom';
import { formatCount, minusSign } from '../../ui/format';
import { countsPerLevel } from '../refiner';
import { type Section, section } from './parts';

function facts(info: SchemeInfo): HTMLElement {
  return h(
    'dl',
    { class: 'facts' },
    h('dt', { text: 'Scheme' }),
    h('dd', { 'data-testid': 'readout-name', text: info.name }),
    h('dt', { text: 'Support of φ' }),
    h('dd', { 'data-testid': 'readout-support', text: `[${info.support.map(minusSign).join(', ')}]` }),
    h('dt', { text: 'Reproduces' }),
    h('dd', { 'data-testid': 'readout-degree', text: `polynomials of degree ${info.reproductionDegree}` }),
  );
}

/** The drawn mask in place of the family's facts (its analysis is in the analysis panel). */
function maskFacts(mask: MaskAtValue): HTMLElement {
  return h(
    'dl',
    { class: 'facts' },
    h('dt', { text: 'Scheme' }),
    h('dd', { 'data-testid': 'readout-name', text: maskName(mask) }),
  );
}

function countsTable(s: AppState, counts: readonly number[]): HTMLElement {
  const head = h('tr', {}, h('th', { text: 'Level' }), h('th', { text: 'Points' }), h('th', { text: 'Per polygon' }));
  const body = h('tbody');
  counts.forEach((c, l) => {
    const per = s.shapes
      .map((sh) => (l === 0 ? sh.length : countsPerLevel([sh], drawnArity(s), l, s.closed)[l]))
      .join(' + ');
    body.append(
      h(
        'tr',
        { 'data-testid': 'level-count', 'data-level': l, 'data-count': c },
        h('td', { text: l === 0 ? '0 (control)' : String(l) }),
        h('td', { text: formatCount(c) }),
        h('td', { class: 'muted', text: s.shapes.length > 1 ? per : '' }),
      ),
    );
  });
  return h('table', { class: 'counts', 'data-testid': 'level-counts' }, h('thead', {}, head), body);
}

function maskDetails(info: SchemeInfo): HTMLElement {
  const n = info.coefficientCount;
  const shown = info.coefficients?.map(minusSign).join(', ') ?? `${n} coefficients (too many to list)`;
  return h(
    'details',
    { class: 'mask' },
    h('summary', { text: `Mask p_k, k = ${info.firstIndex} … ${info.firstIndex + n - 1}` }),
    h('p', { class: 'mono', 'data-testid': 'readout-mask', text: shown }),
  );
}

export class ReadoutsSection implements Section {
  readonly el: HTMLElement;
  private readonly readouts = h('div', { class: 'readouts', 'data-testid': 'readouts' });
  /** What the readouts were built for: they are rebuilt only when it changes. */
  private key = '';

  constructor() {
    this.el = section('Readouts', this.readouts);
  }

  update(s: AppState, info: SchemeInfo | null): void {
    const mask = drawnMask(s);
    const counts = countsPerLevel(s.shapes, drawnArity(s), s.levels, s.closed);
    const drawn = mask ? `mask:${mask.arity}:${mask.value}:${mask.coefficients.join(',')}` : '';
    const key = `${s.points},${s.arity},${s.closed}|${counts.join(',')}|${s.shapes.length}|${drawn}`;
    if (key === this.key) return;
    this.key = key;
    this.readouts.replaceChildren();
    if (mask) this.readouts.append(maskFacts(mask));
    else if (info) this.readouts.append(facts(info));
    this.readouts.append(countsTable(s, counts));
    if (info && !mask) this.readouts.append(maskDetails(info));
  }
}
