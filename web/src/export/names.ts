// File names after the scheme: ternary-3pt-L4.svg, 5-ary-5pt-L2.csv, binary-4pt-L3.png; a drawn
// mask after its arity (and its parameter's value): mask-a2-L3.svg, mask-a2-w1_16-table.csv.

import { type MaskAtValue, maskParameter } from '../state/state';

/** "binary", "ternary", or "a-ary" (as the paper writes 5-ary). */
export function arityName(arity: number): string {
  if (arity === 2) return 'binary';
  if (arity === 3) return 'ternary';
  return `${arity}-ary`;
}

/** The scheme part of a file name: "ternary-3pt". */
export function schemeSlug(points: number, arity: number): string {
  return `${arityName(arity)}-${points}pt`;
}

/** A file's level, or levels: "4"; "1-2-4" for the 3D view's panels in one picture. */
export type Levels = number | readonly number[];

const levelSlug = (level: Levels): string => (typeof level === 'number' ? `${level}` : level.join('-'));

/** "ternary-3pt-L4.svg": the scheme, the level (or "L1-2-4", the levels), the extension. */
export function exportFileName(points: number, arity: number, level: Levels, ext: string): string {
  return `${schemeSlug(points, arity)}-L${levelSlug(level)}.${ext}`;
}

/** "ternary-3pt-mask.tex": the mask tables do not depend on a level. */
export function maskFileName(points: number, arity: number, ext: string): string {
  return `${schemeSlug(points, arity)}-mask.${ext}`;
}

/** Longest parameter part of a mask's file name (a name and value may be long; a file name should not). */
const MAX_PARAMETER_PART = 40;

/**
 * A parameter value in a file name, letters and digits only but still readable: "/" is "_", "." is
 * "p", "-" is "m" (so "1/16" is "1_16", "-0.05" is "m0p05", "3e-2" is "3em2"); anything else goes.
 */
export function valueSlug(value: string): string {
  const map: Record<string, string> = { '/': '_', '.': 'p', '-': 'm' };
  return [...value].map((c) => map[c] ?? (/[0-9A-Za-z]/.test(c) ? c : '')).join('');
}

/**
 * The file-name stem of a drawn mask: "mask-a2", and with a parameter its name and value,
 * "mask-a2-w1_16". Not its coefficients: a name stays short and the file says the mask inside.
 */
export function maskSlug(m: MaskAtValue): string {
  const p = maskParameter(m.coefficients);
  const name = p.ok ? p.value : null;
  if (name === null || m.value === null) return `mask-a${m.arity}`;
  return `mask-a${m.arity}-${`${name}${valueSlug(m.value)}`.slice(0, MAX_PARAMETER_PART)}`;
}

/** "mask-a2-L3.svg": a drawn mask's picture or points at a level. */
export function maskExportFileName(m: MaskAtValue, level: Levels, ext: string): string {
  return `${maskSlug(m)}-L${levelSlug(level)}.${ext}`;
}

/** "mask-a2-table.csv": a drawn mask's table (by phase, as Tables I and II). */
export function maskTableFileName(m: MaskAtValue, ext: string): string {
  return `${maskSlug(m)}-table.${ext}`;
}

/**
 * A plot's file-name stem: "ternary-3pt-phi" (one arity), "3pt-phi-a2-3-4" (several overlaid), with
 * "-d1" or "-d2" when the derivatives' panels are drawn; a drawn mask's "mask-a2-phi"; the smoothness
 * plot's "smoothness-against-arity" (the whole family's, whatever is drawn).
 */
export function plotFileStem(
  plot: { kind: 'phi' | 'smoothness'; arities: readonly number[] },
  points: number,
  deriv: number,
  mask: MaskAtValue | null,
): string {
  if (plot.kind === 'smoothness') return 'smoothness-against-arity';
  const panels = deriv > 0 ? `-d${deriv}` : '';
  if (mask) return `${maskSlug(mask)}-phi${panels}`;
  const [only, ...more] = plot.arities;
  if (only !== undefined && more.length === 0) return `${schemeSlug(points, only)}-phi${panels}`;
  return `${points}pt-phi-a${plot.arities.join('-')}${panels}`;
}
