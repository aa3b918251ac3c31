// A comparison or a Fig. 3 construction that draws nothing says why, from the state a link gives.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { parse } from '../../src/app/url-state';
import { fig3Problem } from '../../src/draw/fig3';
import { compareProblem, pictureRefusal } from '../../src/playground/compare-problem';
import { Refiner, refinePicture } from '../../src/playground/refiner';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const S = 'view=2d&lv=3&closed=1&p=0,0;3,0;3,3;0,3';
const TENSION = 'um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&uf=-3';
const state = (q: string) => parse(q).state;

describe('compareProblem', () => {
  it('cmp=mask with no mask in the editor', () => {
    expect(compareProblem(state(`${S}&cmp=mask`))).toMatch(
      /^The comparison is not drawn: the mask editor holds no mask/,
    );
  });

  it('cmp=mask with a parameter value the core refuses: the picture carries the core’s reason', () => {
    const s = state(`${S}&${TENSION}&cmp=mask&pv=1e300`);
    // Refused when refining (the weights would overflow the coordinates), not from the state.
    expect(compareProblem(s)).toBeNull();
    const picture = refinePicture(new Refiner({ client: null }), s);
    expect(picture.error).toBeUndefined();
    expect(picture.compare).toEqual([]);
    expect(pictureRefusal(picture)).toMatch(/^The comparison is not drawn: the core refused your mask\. coordinates/);
    // The levels' own refusal comes first; nothing to say when all is drawn.
    expect(pictureRefusal({ error: 'x', compareError: 'y' })).toBe('The core refused: x');
    const fine = refinePicture(new Refiner({ client: null }), state(`${S}&${TENSION}&cmp=mask&pv=1/16`));
    expect(fine.compare?.length).toBe(1);
    expect(pictureRefusal(fine)).toBeNull();
  });

  it('says nothing when the comparison is drawn, or none is chosen', () => {
    expect(compareProblem(state(`${S}&${TENSION}&cmp=mask&pv=1/16`))).toBeNull();
    expect(compareProblem(state(`${S}&cmp=4,2`))).toBeNull();
    expect(compareProblem(state(`${S}&${TENSION}&pv=1e300`))).toBeNull();
  });

  it('keeps the point budget’s reason', () => {
    const s = state(`${S}&lv=6&cmp=3,1001`);
    expect(compareProblem(s)).toMatch(/^The comparison is not drawn\. /);
  });
});

describe('fig3Problem', () => {
  it('src=mask: the construction is the family’s ternary rule', () => {
    const s = state(`${S}&um=1/4,3/4,3/4,1/4&ua=2&src=mask&f3=0,1`);
    expect(fig3Problem(s, s.shapes, s.fig3)).toMatch(/^The construction is not drawn: the views draw your mask/);
  });

  it('another scheme of the family', () => {
    const s = state(`${S}&pts=4&a=2&f3=0,1`);
    expect(fig3Problem(s, s.shapes, s.fig3)).toMatch(/ternary 3-point scheme’s \(N = 3, a = 3\)/);
  });

  it('nothing to say when it is drawn or not asked for', () => {
    const drawn = state(`${S}&pts=3&a=3&f3=0,1`);
    expect(fig3Problem(drawn, drawn.shapes, drawn.fig3)).toBeNull();
    const none = state(`${S}&um=1/4,3/4,3/4,1/4&ua=2&src=mask`);
    expect(fig3Problem(none, none.shapes, none.fig3)).toBeNull();
  });
});
