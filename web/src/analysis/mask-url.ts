// The mask editor's part of the URL:
//
//   um      -1/16,0,9/16,1,9/16,0,-1/16 the coefficients (numbers, or expressions in one parameter)
//   ua      2                          its arity (default: the scheme's `a`)
//   uf      -3                         its first index (default: centred)
//
// Written only when a mask was typed; a hostile value never throws. A bad `ua` or `uf` costs only
// that field (its default is used, and the notice says so): the coefficients stay in the editor, to
// be corrected, as the README promises of a refused mask. Bad coefficients drop the mask.

import type { ScalingSlice, UserMaskSpec } from '../state/scaling';
import type { SchemeSlice } from '../state/scheme';
import type { Draft, Read, UrlCodec } from '../state/url-values';
import { checkCoefficient, MAX_COEFFICIENTS, readArity, readFirst } from './mask-input';

/** The link's mask, and one line per field that fell back to its default (`ua: ...; using a = 3`). */
export interface LinkMask {
  readonly mask: Read<UserMaskSpec>;
  readonly fallbacks: readonly string[];
}

/** The mask of `um` (required) with `ua` and `uf` (optional; undefined when absent), field by field. */
export function readLinkMask(
  um: string,
  ua: string | undefined,
  uf: string | undefined,
  fallbackArity: number,
): LinkMask {
  // A hand-written link's `+` arrives as a space (form encoding); the app writes it as %2B.
  const tokens = um.split(',').map((t) => t.trim().replace(/ +/g, '+'));
  const refused = (why: string): LinkMask => ({ mask: { ok: false, why }, fallbacks: [] });
  if (tokens.length > MAX_COEFFICIENTS) return refused(`more than ${MAX_COEFFICIENTS} coefficients`);
  for (let i = 0; i < tokens.length; i++) {
    const why = checkCoefficient(tokens[i]);
    if (why) return refused(`coefficient ${i + 1}: ${why}`);
  }
  const fallbacks: string[] = [];
  let arity = fallbackArity;
  if (ua !== undefined) {
    const a = readArity(ua);
    if (a.ok) arity = a.value;
    else fallbacks.push(`ua: ${a.why}; using a = ${fallbackArity}`);
  }
  let first: number | null = null;
  if (uf !== undefined) {
    const f = readFirst(uf);
    if (f.ok) first = f.value;
    else fallbacks.push(`uf: ${f.why}; using the default (centred)`);
  }
  const coefficients = tokens.map((t) => t.replace(/^\+/, ''));
  return { mask: { ok: true, value: { arity, coefficients, first } }, fallbacks };
}

/**
 * The editor's mask from `um` (required), `ua` and `uf` (optional; undefined when absent), all or
 * nothing: refused when any field is bad (the codec reads with `readLinkMask`, which keeps the rest).
 */
export function readUserMask(
  um: string,
  ua: string | undefined,
  uf: string | undefined,
  fallbackArity: number,
): Read<UserMaskSpec> {
  const r = readLinkMask(um, ua, uf, fallbackArity);
  if (!r.mask.ok || r.fallbacks.length === 0) return r.mask;
  return { ok: false, why: r.fallbacks[0].replace(/; using .*$/, '') };
}

type MaskUrlState = Pick<ScalingSlice, 'userMask'> & SchemeSlice;

export const maskCodec: UrlCodec<MaskUrlState> = {
  params: ['um', 'ua', 'uf'],
  read(raw, s: Draft<MaskUrlState>, ignored) {
    const um = raw.get('um');
    if (um === undefined) {
      for (const k of ['ua', 'uf']) if (raw.has(k)) ignored.push(`${k}: no mask (um) to go with it`);
      return;
    }
    const r = readLinkMask(um, raw.get('ua'), raw.get('uf'), s.arity);
    if (!r.mask.ok) {
      ignored.push(`um: ${r.mask.why}; using the default`);
      return;
    }
    s.userMask = r.mask.value;
    ignored.push(...r.fallbacks);
  },
  write(s) {
    if (!s.userMask) return [];
    const out: [string, string][] = [
      ['um', s.userMask.coefficients.join(',')],
      ['ua', String(s.userMask.arity)],
    ];
    if (s.userMask.first !== null) out.push(['uf', String(s.userMask.first)]);
    return out;
  },
};
