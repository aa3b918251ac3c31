// The scaling view's part of the URL:
//
//   tab     plot | mask | smooth       the tab (the plot, Tables I/II, the smoothness table)
//   sa      3,5                        arities overlaid in the scaling plot (besides `a`)
//   deriv   0 | 1 | 2                  derivatives (divided differences) under the plot
//   dec     1                          Tables I/II with each entry's decimal under it
//
// Each is written only when it differs from its default.

import type { ScalingSlice, ScalingTab } from '../state/scaling';
import { SCALING_TABS } from '../state/scaling';
import { MAX_ARITY, MIN_ARITY, type SchemeSlice, schemeProblem } from '../state/scheme';
import { type Draft, type Read, show, take, type UrlCodec } from '../state/url-values';

/** Most arities overlaid at once. */
export const MAX_OVERLAY = 6;

const quoted = (s: string): string => show(s, 24);

export function readTab(v: string): Read<ScalingTab> {
  return (SCALING_TABS as readonly string[]).includes(v)
    ? { ok: true, value: v as ScalingTab }
    : { ok: false, why: `${quoted(v)} is not one of ${SCALING_TABS.join(', ')}` };
}

export function readDeriv(v: string): Read<0 | 1 | 2> {
  if (v === '0' || v === '1' || v === '2') return { ok: true, value: Number(v) as 0 | 1 | 2 };
  return { ok: false, why: `${quoted(v)} is not 0, 1 or 2` };
}

/** Overlay arities for the `points`-point scheme: each must make a scheme with it. */
export function readScalingArities(v: string, points: number): Read<number[]> {
  if (v === '') return { ok: true, value: [] };
  const parts = v.split(',');
  if (parts.length > MAX_OVERLAY) return { ok: false, why: `more than ${MAX_OVERLAY} arities` };
  const set = new Set<number>();
  for (const t of parts) {
    if (!/^\d{1,7}$/.test(t)) return { ok: false, why: `${quoted(t)} is not a whole number` };
    const a = Number(t);
    if (a < MIN_ARITY || a > MAX_ARITY) return { ok: false, why: `${a} is outside ${MIN_ARITY}..${MAX_ARITY}` };
    const problem = schemeProblem(points, a);
    if (problem) return { ok: false, why: `a = ${a}: ${problem}` };
    set.add(a);
  }
  return { ok: true, value: [...set].sort((x, y) => x - y) };
}

export function readDecimals(v: string): Read<boolean> {
  if (v === '0' || v === '1') return { ok: true, value: v === '1' };
  return { ok: false, why: `${quoted(v)} is not 0 or 1` };
}

type ScalingUrlState = ScalingSlice & SchemeSlice;

export const scalingCodec: UrlCodec<ScalingUrlState> = {
  params: ['tab', 'sa', 'deriv', 'dec'],
  read(raw, s: Draft<ScalingUrlState>, ignored) {
    take(raw, ignored, 'tab', readTab, (v) => (s.tab = v));
    take(
      raw,
      ignored,
      'sa',
      (v) => readScalingArities(v, s.points),
      (v) => (s.scalingArities = v),
    );
    take(raw, ignored, 'deriv', readDeriv, (v) => (s.deriv = v));
    take(raw, ignored, 'dec', readDecimals, (v) => (s.decimals = v));
  },
  write(s) {
    const out: [string, string][] = [];
    if (s.tab !== 'plot') out.push(['tab', s.tab]);
    if (s.scalingArities.length > 0) out.push(['sa', s.scalingArities.join(',')]);
    if (s.deriv !== 0) out.push(['deriv', String(s.deriv)]);
    if (s.decimals) out.push(['dec', '1']);
    return out;
  },
};
