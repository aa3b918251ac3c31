// Tables I/II and the factored symbol as LaTeX and CSV text, for the copy buttons.

import { maskTitle, type NamedMask } from '../state/mask-name';
import { latexFraction, offsetText } from '../ui/fraction';
import type { MaskLayout } from './mask-layout';

/** `λ^{(n+1)}_{3k+1}` as LaTeX. */
export const rowLatex = (arity: number, l: number): string => `\\lambda^{(n+1)}_{${offsetText(`${arity}k`, l)}}`;
export const columnLatex = (j: number): string => `\\lambda^{(n)}_{${offsetText('k', j)}}`;

/**
 * The caption of a typed mask's table, on the page and in its exported file alike: the mask's one
 * name (its parameter's value too: the table holds the weights at that value).
 */
export const userMaskCaption = (m: NamedMask): string => maskTitle(m);

/** A plain-LaTeX tabular (no packages) in the layout of Tables I and II. */
export function layoutLatex(t: MaskLayout, caption: string): string {
  const lines = [
    `% ${caption}: row ak+l, column k+j holds p_{l-aj} (Lian, (3)-(4)).`,
    `\\begin{tabular}{c|${'c'.repeat(t.columns.length)}}`,
    ` & ${t.columns.map((j) => `$${columnLatex(j)}$`).join(' & ')} \\\\`,
    '\\hline',
  ];
  t.rows.forEach((l, r) => {
    const cells = t.cells[r].map((w) => `$${latexFraction(w)}$`);
    lines.push(`$${rowLatex(t.arity, l)}$ & ${cells.join(' & ')} \\\\`);
  });
  lines.push('\\end{tabular}', '');
  return lines.join('\n');
}

function csvField(s: string): string {
  return /[",\n\r]/.test(s) ? `"${s.replace(/"/g, '""')}"` : s;
}

/** CSV with a header of coarse points; entries exact. */
export function layoutCsv(t: MaskLayout): string {
  const rows = [['new point', ...t.columns.map((j) => `lambda_${offsetText('k', j)}`)]];
  t.rows.forEach((l, r) => {
    rows.push([`lambda_${offsetText(`${t.arity}k`, l)}`, ...t.cells[r]]);
  });
  return `${rows.map((r) => r.map(csvField).join(',')).join('\n')}\n`;
}

/** One polynomial in z from exact coefficients, lowest degree `low` first: "1 - 2z + \frac{1}{3}z^{2}". */
export function polynomialLatex(coefficients: readonly string[], low = 0): string {
  const terms: string[] = [];
  coefficients.forEach((c, i) => {
    const neg = c.startsWith('-');
    const abs = neg ? c.slice(1) : c;
    if (/^0+(\/\d+)?$/.test(abs)) return;
    const k = low + i;
    const power = k === 0 ? '' : k === 1 ? 'z' : `z^{${k}}`;
    const mag = abs === '1' && power !== '' ? '' : latexFraction(abs);
    const term = `${mag}${power}`;
    terms.push(terms.length === 0 ? (neg ? `-${term}` : term) : `${neg ? '-' : '+'} ${term}`);
  });
  return terms.length === 0 ? '0' : terms.join(' ');
}

/** aP(z) = z^s ((1/a)(1 - z^a)/(1 - z))^N S(z) (Theorems 1 and 2), as LaTeX. */
export function symbolLatex(arity: number, points: number, shift: number, s: readonly string[]): string {
  const zs = shift === 0 ? '' : `z^{${shift}}`;
  const sPart = s.length === 1 && s[0] === '1' ? '' : ` \\left(${polynomialLatex(s)}\\right)`;
  return (
    `{}^{${arity}}P_{${points}}(z) = ${zs}\\left(\\frac{1}{${arity}}\\,\\frac{1 - z^{${arity}}}{1 - ` +
    `z}\\right)^{${points}}${sPart}`
  );
}
