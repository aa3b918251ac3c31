// What an export describes: the family's N-point a-ary scheme, or the mask the views draw
// (`src=mask`). Titles, headers, file names and the JSON's fields all come from here, so that a file
// never names the family while it holds a drawn mask's points.

import { layoutCsv, layoutLatex, maskLayout, userMaskCaption } from '../scaling';
import { maskName } from '../state/mask-name';
import { type AppState, drawnMask, type MaskAtValue, maskParameter } from '../state/state';
import { exportFileName, type Levels, maskExportFileName, maskTableFileName } from './names';
import type { MaskFields, PointsMeta } from './points';

/** A typed mask as the core refines it: trimmed, its parameter substituted (exact texts). */
export interface DrawnMask {
  readonly arity: number;
  readonly first: number;
  readonly coefficients: readonly string[];
}

/** The parameter's name, or null (none, or a mask the core will refuse, which then names why). */
function parameterName(m: MaskAtValue): string | null {
  const p = maskParameter(m.coefficients);
  return p.ok ? p.value : null;
}

/**
 * "your mask (a = 2)", "your mask (a = 2, w = 1/16)": the JSON's `scheme`, and a title's words (the
 * name every view gives the drawn mask).
 */
export { maskName } from '../state/mask-name';

/** The scheme in a sentence: "the ternary 3-point scheme", but "your mask (a = 2)" as it is. */
export function schemePhrase(name: string, isMask: boolean): string {
  return isMask ? name : `the ${name} scheme`;
}

/** The phrase at the start of a title: "The ternary 3-point scheme", "Your mask (a = 2)". */
export function titleCase(phrase: string): string {
  return phrase.charAt(0).toUpperCase() + phrase.slice(1);
}

export function maskFields(m: MaskAtValue, drawn: DrawnMask): MaskFields {
  const name = parameterName(m);
  return {
    arity: drawn.arity,
    first: drawn.first,
    coefficients: [...drawn.coefficients],
    parameter: name === null ? null : { name, value: m.value },
    typed: { coefficients: [...m.coefficients], first: m.first },
  };
}

/**
 * Lines saying which mask a table file holds (the table shows the weights, not the first index or
 * the parameter): the exact mask refined, then, when it differs or has a parameter, the mask as typed.
 */
export function maskNotes(m: MaskAtValue, drawn: DrawnMask): string[] {
  const out = [
    `${maskName(m)}: arity ${drawn.arity}, first index ${drawn.first}, coefficients ${drawn.coefficients.join(', ')}`,
  ];
  const name = parameterName(m);
  const same =
    m.coefficients.length === drawn.coefficients.length && m.coefficients.every((c, i) => c === drawn.coefficients[i]);
  if (name !== null || !same) {
    const first = m.first === null ? 'centred' : `${m.first}`;
    const value = name === null ? '' : `, ${name} = ${m.value ?? '(no value)'}`;
    out.push(`as typed: first index ${first}, coefficients ${m.coefficients.join(', ')}${value}`);
  }
  return out;
}

/** What the files of a picture or its points are named after and say: the drawn mask, or the family. */
export interface Described {
  /** A level's file, or the levels' ("ternary-3pt-L1-2-4.svg", the 3D view's panels). */
  file(level: Levels, ext: string): string;
  meta(level: number, closed: boolean): PointsMeta;
}

/** `drawnOf`: the core's exact mask (trimmed, parameter substituted); asked only when a mask is drawn. */
export function described(s: AppState, schemeName: string, drawnOf: (m: MaskAtValue) => DrawnMask): Described {
  const m = drawnMask(s);
  if (!m) {
    return {
      file: (level, ext) => exportFileName(s.points, s.arity, level, ext),
      meta: (level, closed) => ({ scheme: schemeName, points: s.points, arity: s.arity, level, closed }),
    };
  }
  // The family's N means nothing for a mask; the key stays (null) and `mask` says what was refined.
  const mask = maskFields(m, drawnOf(m));
  return {
    file: (level, ext) => maskExportFileName(m, level, ext),
    meta: (level, closed) => ({ scheme: schemeName, points: null, arity: m.arity, level, closed, mask }),
  };
}

/** Comment lines ahead of a table: `% ` in LaTeX, `# ` in CSV. */
const commented = (lines: readonly string[], mark: string): string =>
  lines.map((l) => `${mark} ${l.replace(/[\r\n]+/g, ' ')}\n`).join('');

/**
 * A drawn mask's table file: the table the copy buttons under it give (every row: the page shows
 * at most 41 of a large arity's), after comment lines with what the table leaves out (the first
 * index, the parameter's value, the mask as typed).
 */
export function maskTableFile(m: MaskAtValue, drawn: DrawnMask, ext: 'tex' | 'csv'): { name: string; text: string } {
  const table = maskLayout(drawn);
  const notes = maskNotes(m, drawn);
  const text =
    ext === 'tex'
      ? commented(notes, '%') + layoutLatex(table, userMaskCaption(m))
      : commented(notes, '#') + layoutCsv(table);
  return { name: maskTableFileName(m, ext), text };
}
