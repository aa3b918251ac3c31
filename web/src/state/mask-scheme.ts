// Which scheme the views draw: the family's N-point a-ary scheme (`points`, `arity`), or the mask
// typed in the mask editor (`userMask`), with the value of its shape parameter when it has one.
// The parameter's name is found here without the core (as scheme.ts mirrors the family's rules), so
// that the link and the controls can label it; the core reads the expressions and stays the judge.

import type { Read } from './url-values';

/** `family`: the N-point a-ary scheme; `mask`: the editor's mask (URL `src=mask`). */
export type SchemeSource = 'family' | 'mask';

export interface MaskSchemeSlice {
  /** What the views draw (URL `src`); `mask` only while there is a mask. */
  readonly source: SchemeSource;
  /**
   * The value of the mask's parameter (URL `pv`) as exact text ("1/16", "0.0625", "-3e-2"), or null
   * (a mask without a parameter, or one whose value was not given: the core then names it).
   */
  readonly paramValue: string | null;
  /**
   * The range the parameter's slider spans and its sweep covers (URL `pr`), exact texts, or null:
   * the default for the mask (the library's range for one of its schemes, else one holding the
   * value). Set only while the mask has a parameter (the actions clear it with one that has none).
   */
  readonly paramRange: ParamRange | null;
}

/** A range of the parameter: two exact texts, `lo` below `hi`. */
export interface ParamRange {
  readonly lo: string;
  readonly hi: string;
}

export const DEFAULT_MASK_SCHEME: MaskSchemeSlice = { source: 'family', paramValue: null, paramRange: null };

/** Whether the mask has a shape parameter (one name; a mask with two is the core's to refuse). */
export function hasParameter(coefficients: readonly string[]): boolean {
  const p = maskParameter(coefficients);
  return p.ok && p.value !== null;
}

/** Longest parameter value read (the core refuses values whose substitution grows too large). */
export const MAX_PARAM_VALUE_LENGTH = 100;

/** "1/16", "-0.25", "3e-2", "+.5", "2/-3" is not: a rational written plainly (the core reads it exactly). */
const PARAM_VALUE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d{1,3})?(?:\/\d+(?:\.\d*)?)?$/i;

/** Why `text` is not a parameter value, or null. */
export function paramValueProblem(text: string): string | null {
  if (text.length === 0) return 'the value is empty';
  if (text.length > MAX_PARAM_VALUE_LENGTH) return `the value is longer than ${MAX_PARAM_VALUE_LENGTH} characters`;
  if (!PARAM_VALUE.test(text)) {
    const at = firstBadCharacter(text);
    return `character ${at + 1} (${JSON.stringify(text[at] ?? '')}) of the value: write a number, p/q or a decimal`;
  }
  if (/\/[0.]+$/.test(text)) return 'the value divides by zero';
  return null;
}

/** Index of the first character that cannot be part of a plain rational (0 when the shape is wrong). */
function firstBadCharacter(text: string): number {
  const i = text.search(/[^0-9eE+\-./]/);
  return Math.max(i, 0);
}

/** A typed mask with the value of its parameter: what the core builds and draws. */
export interface MaskAtValue {
  readonly arity: number;
  readonly coefficients: readonly string[];
  readonly first: number | null;
  readonly value: string | null;
}

interface DrawnParts extends MaskSchemeSlice {
  readonly arity: number;
  readonly userMask: {
    readonly arity: number;
    readonly coefficients: readonly string[];
    readonly first: number | null;
  } | null;
}

/** The mask the views draw, or null when they draw the family (`src=mask` needs a mask). */
export function drawnMask(s: DrawnParts): MaskAtValue | null {
  return s.source === 'mask' && s.userMask ? { ...s.userMask, value: s.paramValue } : null;
}

/** The arity of what is drawn: the mask's with `src=mask`, else the family's `a`. */
export function drawnArity(s: DrawnParts): number {
  return drawnMask(s)?.arity ?? s.arity;
}

/** A number (`12`, `.5`, `1.25e-3`) or a name (`w`, `mu`, `t_1`), in the core's expression grammar. */
const TOKEN = /(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?|[A-Za-z_][A-Za-z0-9_]*/g;

/** The parameter's name (null: the mask has none), or why the mask uses more than one. */
export function maskParameter(coefficients: readonly string[]): Read<string | null> {
  let name: string | null = null;
  for (let i = 0; i < coefficients.length; i++) {
    for (const m of coefficients[i].matchAll(TOKEN)) {
      const t = m[0];
      if (!/^[A-Za-z_]/.test(t)) continue;
      if (name === null) name = t;
      else if (t !== name) {
        return { ok: false, why: `coefficient ${i + 1} uses a second parameter ${t} (the mask has ${name})` };
      }
    }
  }
  return { ok: true, value: name };
}
