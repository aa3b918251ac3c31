// Renders a mask layout as the paper's Tables I and II (MathML in every cell), the factored symbol,
// and copy-as-LaTeX/CSV buttons with a text box when the clipboard is refused.

import { h } from '../ui/dom';
import { minusSign } from '../ui/format';
import { decimalText, isZeroText, offsetText } from '../ui/fraction';
import { layoutCsv, layoutLatex } from './mask-export';
import type { MaskLayout } from './mask-layout';
import { fractionMath, m, math, mi, mn, mo, mrow, subsup, sup } from './mathml';

/** Hidden from assistive technology: the header's text says the same. */
function shownOnly<E extends Element>(el: E): E {
  el.setAttribute('aria-hidden', 'true');
  return el;
}

export function maskTableElement(t: MaskLayout, caption: string, testid = 'mask-table'): HTMLTableElement {
  const table = h('table', { class: 'mask-table', 'data-testid': testid, 'data-arity': t.arity });
  table.append(h('caption', { text: caption }));
  // The corner names its row and its column for a screen reader; it stays blank on screen.
  const corner = h('th', { scope: 'col', class: 'corner' }, h('span', { class: 'visually-hidden', text: 'new point' }));
  const head = h('tr', {}, corner);
  for (const j of t.columns) {
    // The header's name as text too: not every reader (nor axe) reads MathML.
    const name = `coarse point λ ${offsetText('k', j)} of level n`;
    const th = h('th', { scope: 'col', 'data-column': j }, h('span', { class: 'visually-hidden', text: name }));
    th.append(shownOnly(math('inline', subsup('λ', offsetText('k', j), 'n'))));
    head.append(th);
  }
  table.append(h('thead', {}, head));
  const body = h('tbody');
  t.rows.forEach((l, r) => {
    const name = `new point λ ${offsetText(`${t.arity}k`, l)} of level n+1`;
    const th = h('th', { scope: 'row', 'data-row': l }, h('span', { class: 'visually-hidden', text: name }));
    th.append(shownOnly(math('inline', subsup('λ', offsetText(`${t.arity}k`, l), 'n+1'))));
    const tr = h('tr', { 'data-row': offsetText(`${t.arity}k`, l) }, th);
    t.cells[r].forEach((w, c) => {
      const zero = isZeroText(w);
      const td = h('td', {
        'data-value': w,
        'data-column': t.columns[c],
        class: zero ? 'zero' : undefined,
        title: `${w} ≈ ${decimalText(w)}`,
      });
      const cell = math('inline', fractionMath(w));
      // Full-size fractions, as in the paper's tables.
      cell.setAttribute('displaystyle', 'true');
      // Shown with "Show decimals" (the tab's class), for those who cannot hover for the title.
      td.append(cell, h('span', { class: 'decimal', 'data-testid': 'entry-decimal', text: minusSign(decimalText(w)) }));
      tr.append(td);
    });
    body.append(tr);
  });
  table.append(body);
  return table;
}

/** The polynomial Σ c_k z^k as MathML terms. */
function polynomialMath(coefficients: readonly string[]): MathMLElement {
  const row = mrow();
  coefficients.forEach((c, k) => {
    if (isZeroText(c)) return;
    const neg = c.startsWith('-');
    const abs = neg ? c.slice(1) : c;
    if (row.childNodes.length > 0) row.append(mo(neg ? '−' : '+'));
    else if (neg) row.append(mo('−'));
    if (abs !== '1' || k === 0) row.append(fractionMath(abs));
    if (k === 1) row.append(mi('z'));
    if (k > 1) row.append(sup(mi('z'), mn(String(k))));
  });
  return row;
}

/** 1 + z + ... + z^{a-1} = (1 - z^a)/(1 - z), written out up to a = 4, with an ellipsis after. */
function boxSumMath(arity: number): MathMLElement {
  const row = mrow(mn('1'));
  const term = (k: number): MathMLElement => (k === 1 ? mi('z') : sup(mi('z'), mn(String(k))));
  if (arity <= 4) for (let k = 1; k < arity; k++) row.append(mo('+'), term(k));
  else row.append(mo('+'), mi('z'), mo('+'), mo('⋯'), mo('+'), sup(mi('z'), mn(String(arity - 1))));
  return row;
}

/**
 * aP(z) = z^s ((1/a)(1 − z^a)/(1 − z))^N S(z) (Theorems 1 and 2), typeset with the geometric sum
 * written out, (1/a^N)(1 + z + ⋯ + z^{a−1})^N: no delimiter has to stretch around a fraction, which
 * needs a math font the page does not ship.
 */
export function symbolElement(arity: number, points: number, shift: number, s: readonly string[]): HTMLElement {
  const a = String(arity);
  const lhs = mrow(
    m('mmultiscripts', mi('P'), mn(String(points)), m('none'), m('mprescripts'), m('none'), mn(a)),
    mo('('),
    mi('z'),
    mo(')'),
  );
  const rhs = mrow();
  if (shift !== 0) rhs.append(sup(mi('z'), mrow(...(shift < 0 ? [mo('−'), mn(String(-shift))] : [mn(String(shift))]))));
  rhs.append(m('mfrac', mn('1'), sup(mn(a), mn(String(points)))));
  rhs.append(sup(mrow(mo('('), boxSumMath(arity), mo(')')), mn(String(points))));
  if (!(s.length === 1 && s[0] === '1')) rhs.append(mrow(mo('('), polynomialMath(s), mo(')')));
  const el = h('div', { class: 'symbol', 'data-testid': 'symbol', 'data-shift': shift, 'data-s': s.join(',') });
  const display = math('block', lhs, mo('='), rhs);
  display.setAttribute('displaystyle', 'true');
  el.append(display);
  return el;
}

/** A copy button: the clipboard, or a selected text box when the clipboard is refused. */
export function copyButton(
  label: string,
  testid: string,
  text: () => string,
  fallbackParent: HTMLElement,
): HTMLButtonElement {
  const b = h('button', { type: 'button', 'data-testid': testid, text: label });
  b.addEventListener('click', async () => {
    const value = text();
    fallbackParent.replaceChildren();
    try {
      await navigator.clipboard.writeText(value);
      fallbackParent.append(h('span', { class: 'copied', role: 'status', text: `${label}: copied` }));
    } catch {
      const box = h('textarea', {
        class: 'copy-fallback',
        'data-testid': 'copy-fallback',
        readonly: true,
        rows: 6,
        'aria-label': `${label} (press Ctrl+C)`,
      });
      box.value = value;
      fallbackParent.append(
        h('p', { class: 'subtle', text: 'The clipboard is not available here: press Ctrl+C to copy.' }),
        box,
      );
      box.focus();
      box.select();
    }
  });
  return b;
}

/** A table with its copy buttons. */
export function maskTableBlock(t: MaskLayout, caption: string, testid?: string): HTMLElement {
  const out = h('div', { class: 'copy-out' });
  const buttons = h(
    'div',
    { class: 'copy-buttons' },
    copyButton('Copy LaTeX', 'copy-latex', () => layoutLatex(t, caption), out),
    copyButton('Copy CSV', 'copy-csv', () => layoutCsv(t), out),
  );
  return h(
    'div',
    { class: 'mask-block' },
    h('div', { class: 'table-scroll' }, maskTableElement(t, caption, testid)),
    buttons,
    out,
  );
}
