// Exports of a drawn mask (src=mask): every file says what is drawn, not the family behind it, and
// the family's files stay byte for byte as they were.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, Scheme } from '../../../core-rs/pkg/asub.js';
import { parse } from '../../src/app/url-state';
import { trimmedUserMask } from '../../src/core/family-mask';
import { drawingSchemeOf } from '../../src/core/schemes';
import { curve3dFromState, type MaskSource, scene2dFromState } from '../../src/export/from-state';
import { maskExportFileName, maskSlug, maskTableFileName, valueSlug } from '../../src/export/names';
import { pointsJson } from '../../src/export/points';
import { described, maskName, maskTableFile } from '../../src/export/subject';
import { buildSvg } from '../../src/export/svg';
import { type AppState, drawnMask, type MaskAtValue } from '../../src/state/state';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const schemeOf = (n: number, a: number): Scheme => new Scheme(n, a);
const exact = (m: MaskAtValue) => trimmedUserMask(m, m.value);
/** As the export panel refines a drawn mask. */
const maskOf: MaskSource = (m) => {
  const scheme = drawingSchemeOf(0, 0, m);
  return { refine: (c, dim, levels, closed) => scheme.refine(c, dim, levels, closed), name: () => maskName(m) };
};

const CHAIKIN = 'view=2d&lv=3&closed=1&p=0,0;3,0;3,3;0,3&um=1/4,3/4,3/4,1/4&ua=2&src=mask';
const TENSION = 'view=2d&lv=2&closed=1&p=0,0;3,0;3,3;0,3&um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&pv=1/16&src=mask';
const state = (query: string): AppState => {
  const { state: s, ignored } = parse(query);
  expect(ignored).toEqual([]);
  return s;
};
const maskIn = (s: AppState): MaskAtValue => {
  const m = drawnMask(s);
  if (!m) throw new Error('no mask drawn');
  return m;
};

describe('file names of a drawn mask', () => {
  it('name the arity, and a parameter by its name and a value safe in a file name', () => {
    const chaikin = maskIn(state(CHAIKIN));
    expect(maskSlug(chaikin)).toBe('mask-a2');
    expect(maskExportFileName(chaikin, 3, 'svg')).toBe('mask-a2-L3.svg');
    expect(maskTableFileName(chaikin, 'csv')).toBe('mask-a2-table.csv');
    const tension = maskIn(state(TENSION));
    expect(maskExportFileName(tension, 2, 'json')).toBe('mask-a2-w1_16-L2.json');
    expect(maskSlug({ ...tension, value: '-0.05' })).toBe('mask-a2-wm0p05');
    expect(valueSlug('3e-2')).toBe('3em2');
    expect(valueSlug('+1/3')).toBe('1_3');
    expect(maskSlug({ ...tension, value: `${'9'.repeat(99)}` }).length).toBe('mask-a2-'.length + 40);
  });
});

describe('what the files say', () => {
  it('points JSON: the mask arity, points null, and the exact mask', () => {
    const s = state(CHAIKIN);
    const about = described(s, maskName(maskIn(s)), exact);
    const j = JSON.parse(pointsJson(about.meta(3, true), { dim: 2, shapes: [Float64Array.from([0, 1])] }));
    expect(j.scheme).toBe('your mask (a = 2)');
    expect(j.points).toBeNull();
    expect(j.arity).toBe(2);
    expect(j.mask).toEqual({
      arity: 2,
      first: -1,
      coefficients: ['1/4', '3/4', '3/4', '1/4'],
      parameter: null,
      typed: { coefficients: ['1/4', '3/4', '3/4', '1/4'], first: null },
    });
    expect(about.file(3, 'csv')).toBe('mask-a2-L3.csv');
  });
  it('a parameter: its name and value, and the coefficients at that value', () => {
    const s = state(TENSION);
    const meta = described(s, maskName(maskIn(s)), exact).meta(2, true);
    expect(meta.scheme).toBe('your mask (a = 2, w = 1/16)');
    expect(meta.mask?.parameter).toEqual({ name: 'w', value: '1/16' });
    expect(meta.mask?.coefficients).toEqual(['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16']);
    expect(meta.mask?.first).toBe(-3);
  });
  it('the family: the same fields as before, and no mask field', () => {
    const s = state('view=2d&pts=3&a=3&lv=4&closed=1&um=1/4,3/4,3/4,1/4&ua=2');
    const about = described(s, 'ternary 3-point', exact);
    const json = pointsJson(about.meta(4, true), { dim: 2, shapes: [Float64Array.from([0, 1])] });
    expect(json).toBe(
      '{"scheme":"ternary 3-point","points":3,"arity":3,"level":4,"closed":true,"dimension":2,"counts":[1],' +
        '"shapes":[\n[[0,1]]\n]}\n',
    );
    expect(about.file(4, 'svg')).toBe('ternary-3pt-L4.svg');
  });
});

describe('mask tables of a drawn mask', () => {
  it("CSV: Chaikin's mask by phase, after lines naming its first index", () => {
    const m = maskIn(state(CHAIKIN));
    const file = maskTableFile(m, exact(m), 'csv');
    expect(file.name).toBe('mask-a2-table.csv');
    expect(file.text.split('\n')).toEqual([
      '# your mask (a = 2): arity 2, first index -1, coefficients 1/4, 3/4, 3/4, 1/4',
      'new point,lambda_k-1,lambda_k,lambda_k+1',
      'lambda_2k,1/4,3/4,0',
      'lambda_2k+1,0,3/4,1/4',
      '',
    ]);
  });
  it('LaTeX: the caption of the table on the page, and the parameter and the mask as typed', () => {
    const m = maskIn(state(TENSION));
    const file = maskTableFile(m, exact(m), 'tex');
    expect(file.name).toBe('mask-a2-w1_16-table.tex');
    const lines = file.text.split('\n');
    expect(lines[0]).toBe(
      '% your mask (a = 2, w = 1/16): arity 2, first index -3, coefficients -1/16, 0, 9/16, 1, 9/16, 0, -1/16',
    );
    expect(lines[1]).toBe('% as typed: first index centred, coefficients -w, 0, 1/2+w, 1, 1/2+w, 0, -w, w = 1/16');
    expect(lines[2]).toMatch(/^% Your mask \(a = 2, w = 1\/16\): row ak\+l/);
    expect(file.text).toContain('$-\\frac{1}{16}$ & $\\frac{9}{16}$ & $\\frac{9}{16}$ & $-\\frac{1}{16}$ \\\\');
    expect(file.text).not.toContain('\\frac{2}{9}');
  });
});

describe('titles', () => {
  it('SVG: "Your mask (a = 2), level 3", the family as before', () => {
    const svg = buildSvg(scene2dFromState(state(CHAIKIN), { width: 300, height: 200 }, schemeOf, maskOf));
    expect(svg).toContain('<title>Your mask (a = 2), level 3</title>');
    const family = state('view=2d&pts=3&a=3&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
    const scene = scene2dFromState(family, { width: 300, height: 200 }, schemeOf, maskOf);
    expect(scene.title).toBe('The ternary 3-point scheme, level 2');
  });
  it('3D: the drawn mask refines the curve, and its phrase has no "the ... scheme"', () => {
    const s: AppState = { ...state(CHAIKIN), view: '3d', curve: 'viviani', samples: 8, levels3d: [1, 2] };
    const curve = curve3dFromState(s, schemeOf, maskOf);
    expect(curve.phrase).toBe('your mask (a = 2)');
    // Chaikin doubles a closed polygon's points each level (the family's ternary scheme triples them).
    expect(curve.coords.length / 3).toBe(8 * 4);
    const family = curve3dFromState({ ...s, source: 'family' }, schemeOf, maskOf);
    expect(family.phrase).toBe('the ternary 3-point scheme');
  });
});
