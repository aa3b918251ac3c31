// The link's choice of what the views draw:
//
//   src     mask          draw the mask of `um`/`ua`/`uf` in every view (default: the family `pts`/`a`)
//   pv      1/16          the value of the mask's parameter (exact: a number, p/q or a decimal)
//   pr      0,1/8         the range of the parameter's slider and sweep (exact ends; default: the
//                         library's range for one of its schemes, else one that holds the value)
//
// Read after the mask editor's codec (it needs the mask) and before the 2D playground's, which counts
// the point budget with the arity of what is drawn. A hostile value never throws.

import type { AppState } from '../state/state';
import { hasParameter, maskParameter, paramValueProblem } from '../state/state';
import { type Draft, show, type UrlCodec } from '../state/url-values';
import { rangeProblem } from './range-problem';

type DesignUrlState = Pick<AppState, 'source' | 'paramValue' | 'paramRange' | 'userMask'>;

/** A value as the link holds it: a hand-written `+` (a space after form decoding) dropped. */
const plain = (t: string): string => t.trim().replace(/^\+/, '');

/** Reads `pr` into the draft, or says why it is ignored (the default range is used then). */
function readRangeParam(pr: string, s: Draft<DesignUrlState>, ignored: string[]): void {
  if (!s.userMask) {
    ignored.push('pr: no mask (um) to go with it');
    return;
  }
  if (!hasParameter(s.userMask.coefficients)) {
    ignored.push('pr: the mask has no parameter');
    return;
  }
  const ends = pr.split(',');
  const range = ends.length === 2 ? { lo: plain(ends[0]), hi: plain(ends[1]) } : null;
  const problem = range ? rangeProblem(range) : 'write the two ends of the range as lo,hi';
  if (problem || !range) ignored.push(`pr: ${show(pr)}: ${problem}; using the default range`);
  else s.paramRange = range;
}

export const designCodec: UrlCodec<DesignUrlState> = {
  params: ['src', 'pv', 'pr'],
  read(raw, s: Draft<DesignUrlState>, ignored) {
    const src = raw.get('src');
    if (src !== undefined) {
      if (src === 'family') s.source = 'family';
      else if (src !== 'mask') ignored.push(`src: ${show(src)} is not one of family, mask; drawing the family`);
      else if (!s.userMask) ignored.push('src: no mask (um) to draw; drawing the family');
      else s.source = 'mask';
    }
    const pr = raw.get('pr');
    if (pr !== undefined) readRangeParam(pr, s, ignored);
    const pv = raw.get('pv');
    if (pv === undefined) return;
    const problem = paramValueProblem(pv);
    const name = s.userMask ? maskParameter(s.userMask.coefficients) : null;
    if (problem) ignored.push(`pv: ${show(pv)}: ${problem}; no value`);
    else if (!s.userMask) ignored.push('pv: no mask (um) to go with it');
    else if (name?.ok && name.value === null) ignored.push('pv: the mask has no parameter');
    else s.paramValue = pv.replace(/^\+/, '');
  },
  write(s) {
    const out: [string, string][] = [];
    if (s.source === 'mask' && s.userMask) out.push(['src', 'mask']);
    if (s.userMask && s.paramValue !== null) out.push(['pv', s.paramValue]);
    if (s.userMask && s.paramRange && hasParameter(s.userMask.coefficients)) {
      out.push(['pr', `${s.paramRange.lo},${s.paramRange.hi}`]);
    }
    return out;
  },
};
