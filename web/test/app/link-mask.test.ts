// A link's mask the core refuses to draw: the family is drawn, one ignored line says why (numbers
// shortened), the mask stays for the editor; a mask the core draws is left as it is.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { drawableLink } from '../../src/app/link-mask';
import { parse } from '../../src/app/url-state';

const root = fileURLToPath(new URL('../../../', import.meta.url));
beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const S = 'view=2d&lv=3&closed=1&p=0,0;3,0;3,3;0,3';
const TENSION = 'um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&uf=-3&src=mask';

describe('drawableLink', () => {
  it('draws the family instead of a mask the core refuses, saying why once, and keeps the mask', () => {
    const cases: [string, RegExp][] = [
      ['um=1,1,1&ua=2&src=mask', /^src: This mask cannot be drawn: .*sum to 3, not to the arity 2/],
      [TENSION, /^src: This mask cannot be drawn: .*parameter w and no value/],
      [`${TENSION}&pv=1e308`, /^src: At w = 1e308 the mask's weights are too large .* overflow/],
      ['um=1e400,1&ua=2&src=mask', /^src: This mask cannot be drawn: .*sum to 1\.00000000000…e400, not to the arity 2/],
    ];
    for (const [q, line] of cases) {
      const read = parse(`${S}&${q}`);
      expect(read.state.source, q).toBe('mask');
      const out = drawableLink(read);
      expect(out.state.source, q).toBe('family');
      expect(out.maskRefused, q).toBe(true);
      expect(out.state.userMask, q).toBe(read.state.userMask);
      expect(out.state.paramValue, q).toBe(read.state.paramValue);
      expect(out.ignored, q).toHaveLength(read.ignored.length + 1);
      const said = out.ignored[out.ignored.length - 1];
      expect(said, q).toMatch(line);
      expect(said, q).toContain('Drawing the 3-point scheme with a = 3 instead; the mask stays in the editor.');
      expect(said.length, q).toBeLessThan(400);
    }
  });

  it('lowers the levels to the budget of the family when the mask had a smaller arity', () => {
    const out = drawableLink(parse(`view=2d&lv=14&closed=1&p=0,0;3,0;3,3;0,3&um=1,1,1&ua=2&src=mask`));
    expect(out.state.source).toBe('family');
    expect(out.state.levels).toBeLessThan(14);
    expect(out.ignored.at(-1)).toContain(`at level ${out.state.levels} (level 14 is over the point budget with it)`);
  });

  it('leaves a link whose mask the core draws, or that draws the family, as it was', () => {
    for (const q of [`${TENSION}&pv=1/16`, 'um=1/4,3/4,3/4,1/4&ua=2&uf=-1&src=mask', 'um=1,1,1&ua=2']) {
      const read = parse(`${S}&${q}`);
      const out = drawableLink(read);
      expect(out.state, q).toBe(read.state);
      expect(out.ignored, q).toBe(read.ignored);
      expect(out.maskRefused, q).toBe(false);
    }
  });
});
