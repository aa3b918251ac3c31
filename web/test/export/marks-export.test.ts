// The SVG export marks old points as the screen does: only where the drawn scheme keeps them.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { parse } from '../../src/app/url-state';
import { drawingSchemeOf, drawnOldPoints, schemeOf } from '../../src/core/schemes';
import { type MaskSource, scene2dFromState } from '../../src/export/from-state';
import { maskName } from '../../src/export/subject';
import { buildSvg } from '../../src/export/svg';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

/** The export panel's mask source. */
const maskOf: MaskSource = (m) => {
  const scheme = drawingSchemeOf(0, 0, m);
  return {
    refine: (c, dim, levels, closed) => scheme.refine(c, dim, levels, closed),
    name: () => maskName(m),
    oldPoints: (level, closed) => drawnOldPoints(m, level, closed),
  };
};

const svgOf = (query: string): string =>
  buildSvg(scene2dFromState(parse(query).state, { width: 900, height: 600 }, schemeOf, maskOf));
/** How many squares the old-point marks draw (each square is one `v`). */
const squares = (svg: string): number =>
  (/<path class="old-points"[^>]* d="([^"]*)"/.exec(svg)?.[1] ?? '').split('v').length - 1;

const TESTER = 'view=2d&closed=1&p=0,0;4,3;8.5,0.8;4.5,-3&ua=2&src=mask';

describe('old-point marks in the SVG export', () => {
  it('Chaikin’s mask keeps no point: no old-point squares at level 1 or 2', () => {
    for (const lv of [1, 2]) {
      const svg = svgOf(`${TESTER}&lv=${lv}&um=1/4,3/4,3/4,1/4`);
      expect(svg).toContain('class="new-points"');
      expect(svg).not.toContain('old-points');
    }
  });

  it('the 4-point mask keeps every second point: 8 squares of 16 at level 2', () => {
    const svg = svgOf(`${TESTER}&lv=2&um=-1/16,0,9/16,1,9/16,0,-1/16`);
    expect(squares(svg)).toBe(8);
  });

  it('the family, as before: 8 squares of 16 at level 2 with the 4-point binary scheme', () => {
    const svg = svgOf('view=2d&closed=1&p=0,0;4,3;8.5,0.8;4.5,-3&pts=4&a=2&lv=2');
    expect(squares(svg)).toBe(8);
  });
});
