// The scaling view's table tab: the paper's Tables I/II for the family (with the factored symbol)
// and the typed mask's table by phase. It leads with what every view draws: with `src=mask` the
// drawn mask's table comes first and the family follows under a heading that says it is the paper's
// family, for comparison (the tab once opened on "Table I: weights of the 3-ary 3-point scheme" while
// the side panel said every view drew the mask).

import { familyMask, trimmedUserMask } from '../core/family-mask';
import { maskErrorAt } from '../core/schemes';
import { maskName } from '../state/mask-name';
import { type AppState, drawnMask } from '../state/state';
import { h } from '../ui/dom';
import { symbolLatex, userMaskCaption } from './mask-export';
import { familyLayout, familyRows, maskLayout, maskRows } from './mask-layout';
import { copyButton, maskTableBlock, symbolElement } from './mask-table-view';

/** Most table rows shown (the first and last half); a = 1001 has a thousand phases. */
const MAX_TABLE_ROWS = 41;

const ROMAN: Record<number, string> = { 3: 'Table I', 5: 'Table II' };

const HOW_TO_READ =
  'Row ak + l is the new point, column k + j the coarse point; the entry is p_{l−aj}. Hover an entry, or show ' +
  'the decimals, for its value as a decimal.';

/** The rows shown: all of them, or the first and last MAX_TABLE_ROWS/2. */
function shownRows(rows: number[]): { rows: number[]; cut: number } {
  if (rows.length <= MAX_TABLE_ROWS) return { rows, cut: 0 };
  const half = Math.floor(MAX_TABLE_ROWS / 2);
  return { rows: [...rows.slice(0, half), ...rows.slice(-half)], cut: rows.length - 2 * half };
}

const cutNote = (cut: number, all: number): HTMLElement | null =>
  cut ? h('p', { class: 'subtle', text: `${cut} middle rows of ${all} are not shown.` }) : null;

const heading = (text: string, testid: string): HTMLElement =>
  h('h2', { class: 'tab-heading', 'data-testid': testid, text });

function symbolCopy(arity: number, points: number, shift: number, sCoeffs: readonly string[]): HTMLElement {
  const out = h('div', { class: 'copy-out' });
  return h(
    'div',
    {},
    h(
      'div',
      { class: 'copy-buttons' },
      copyButton('Copy symbol as LaTeX', 'copy-symbol', () => symbolLatex(arity, points, shift, sCoeffs), out),
    ),
    out,
  );
}

/** Table I or II (any a) of the family's N-point scheme, and its factored symbol: two sections. */
function familySections(points: number, arity: number): HTMLElement[] {
  const fam = familyMask(points, arity);
  const all = familyRows(points, arity);
  const { rows, cut } = shownRows(all);
  const layout = familyLayout(points, fam.mask);
  const shown = cut ? { ...layout, ...maskLayout(fam.mask, rows, layout.columns) } : layout;
  const title =
    `${ROMAN[points] ? `${ROMAN[points]}: w` : 'W'}eights of the ${arity}-ary ` + `${points}-point subdivision scheme`;
  const table = h('section', {}, maskTableBlock(shown, title), cutNote(cut, all.length));
  const symbol = h(
    'section',
    {},
    // A second-level heading (the page has its h1), styled as the smaller one it was.
    h('h2', { class: 'symbol-heading', text: 'The factored symbol (Theorems 1 and 2)' }),
    symbolElement(arity, points, fam.shift, fam.s),
    h('p', {
      class: 'subtle',
      text:
        `That is z^s ((1/a)(1 − z^a)/(1 − z))^N S(z) with s = ${fam.shift}, since (1 − z^a)/(1 − z) = 1 ` +
        `+ z + ⋯ + z^(a−1).`,
    }),
    h('p', {
      class: 'subtle',
      'data-testid': 'symbol-s',
      text: `S(z) coefficients, lowest degree first: ${fam.s.join(', ')}`,
    }),
    symbolCopy(arity, points, fam.shift, fam.s),
  );
  return [table, symbol];
}

/** The typed mask's table at the parameter's value, or null when the core refuses the mask. */
function userMaskSection(s: AppState, lead: HTMLElement | null): HTMLElement | null {
  const m = s.userMask;
  if (!m || maskErrorAt(m, s.paramValue) !== null) return null;
  const um = trimmedUserMask(m, s.paramValue);
  const all = maskRows(um);
  const ur = shownRows(all);
  const caption = userMaskCaption({ ...m, value: s.paramValue });
  return h(
    'section',
    { 'data-testid': 'user-mask-section' },
    lead,
    maskTableBlock(maskLayout(um, ur.rows), caption, 'user-mask-table'),
    cutNote(ur.cut, all.length),
  );
}

/** The tab's sections, what is drawn first. */
export function maskTabContent(s: AppState): HTMLElement[] {
  const howToRead = h('p', { class: 'subtle', text: HOW_TO_READ });
  const drawn = drawnMask(s);
  if (drawn) {
    const mine = userMaskSection(s, howToRead);
    return [
      ...(mine ? [mine] : []),
      heading(
        `For comparison, the paper's family (not drawn): the ${s.arity}-ary ${s.points}-point scheme`,
        'family-heading',
      ),
      ...familySections(s.points, s.arity),
    ];
  }
  const [table, symbol] = familySections(s.points, s.arity);
  table.prepend(howToRead);
  const typed = userMaskSection(s, null);
  if (!typed || !s.userMask) return [table, symbol];
  const name = maskName({ ...s.userMask, value: s.paramValue });
  const note = `For comparison, the mask in the editor, ${name} (not drawn)`;
  return [table, symbol, heading(note, 'user-mask-heading'), typed];
}
