// The one name of a typed mask, as every view and export words it: the design panel, the readouts,
// the scheme panel, the scaling plot, the 3D view, the analysis panel and the files' titles and
// JSON `scheme` field. Built in one place so that they never drift apart again (they once said
// "value 1/16", "parameter 1/16" and nothing at all for the same mask).

import { type MaskAtValue, maskParameter } from './mask-scheme';

/** What a name needs of a mask: its arity, and its coefficients (for the parameter) with its value. */
export type NamedMask = Pick<MaskAtValue, 'arity' | 'coefficients' | 'value'>;

/**
 * The mask's name, lower case for the middle of a sentence:
 * - `your mask (a = 2)`: a mask without a parameter (Chaikin's `1/4, 3/4, 3/4, 1/4`);
 * - `your mask (a = 2, w = 1/16)`: the parameter `w` at the value drawn, as typed;
 * - `your mask (a = 2, w = ?)`: a parameter with no value yet (the core refuses to draw it, and
 *   the page says why; the name still tells that the mask has one);
 * - `your mask (a = 2)`: a mask with two parameters, which the core refuses (its message names
 *   them; the name does not guess).
 * A value given to a mask without a parameter is not shown: nothing in the mask depends on it.
 */
export function maskName(m: NamedMask): string {
  const p = maskParameter(m.coefficients);
  const value = p.ok && p.value !== null ? `, ${p.value} = ${m.value ?? '?'}` : '';
  return `your mask (a = ${m.arity}${value})`;
}

/** The same name at the start of a heading or a title: "Your mask (a = 2, w = 1/16)". */
export function maskTitle(m: NamedMask): string {
  return `Y${maskName(m).slice(1)}`;
}
