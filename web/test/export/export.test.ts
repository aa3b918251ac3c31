// The export string builders: SVG, points CSV/JSON, OBJ, the mask tables, file names, share links.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, Scheme } from '../../../core-rs/pkg/asub.js';
import { curve3dFromState, refineShapes, scene2dFromState } from '../../src/export/from-state';
import { layoutCsv as maskCsv, layoutLatex as maskLatex } from '../../src/scaling/mask-export';
import { familyLayout } from '../../src/scaling/mask-layout';
import { latexFraction } from '../../src/ui/fraction';

// The export panel's mask tables are the analysis panel's (one layout, one LaTeX/CSV writer).
const maskTable = (points: number, arity: number, coefficients: string[], first: number) =>
  familyLayout(points, { arity, first, coefficients });

import { encode, parse } from '../../src/app/url-state';
import { iframeSnippet, pageBase, shareUrl } from '../../src/classroom/share-link';
import { tracePolyline } from '../../src/draw/plane';
import { SvgPath } from '../../src/draw/svg-path';
import { xmlEscape } from '../../src/draw/svg-surface';
import { exportFileName, maskFileName } from '../../src/export/names';
import { objPolyline } from '../../src/export/obj';
import { pointsCsv, pointsJson } from '../../src/export/points';
import { viewForBox } from '../../src/export/scene2d';
import { buildSvg } from '../../src/export/svg';
import { comparisonProblem } from '../../src/state/budget';
import { type AppState, DEFAULT_STATE } from '../../src/state/state';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const schemeOf = (n: number, a: number): Scheme => new Scheme(n, a);

/** Vertices in an SVG path's data: pairs of numbers. */
function vertices(d: string): number {
  return (d.match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).length / 2;
}

describe('file names', () => {
  it('are named after the scheme and level', () => {
    expect(exportFileName(3, 3, 4, 'svg')).toBe('ternary-3pt-L4.svg');
    expect(exportFileName(5, 5, 2, 'csv')).toBe('5-ary-5pt-L2.csv');
    expect(exportFileName(4, 2, 3, 'png')).toBe('binary-4pt-L3.png');
    expect(maskFileName(5, 3, 'tex')).toBe('ternary-5pt-mask.tex');
  });
});

describe('mask tables (Tables I and II)', () => {
  it('ternary 3-point: the weights of (22), rows 3k-1, 3k, 3k+1', () => {
    const s = schemeOf(3, 3);
    const t = maskTable(3, 3, s.coefficients(), s.firstIndex());
    expect(t.columns).toEqual([-1, 0, 1]);
    expect(t.rows).toEqual([-1, 0, 1]);
    expect(t.cells).toEqual([
      ['2/9', '8/9', '-1/9'],
      ['0', '1', '0'],
      ['-1/9', '8/9', '2/9'],
    ]);
    const tex = maskLatex(t, 'Weights of the ternary 3-point scheme');
    expect(tex).toContain('$\\lambda^{(n+1)}_{3k-1}$ & $\\frac{2}{9}$ & $\\frac{8}{9}$ & $-\\frac{1}{9}$ \\\\');
    expect(tex).toContain('\\begin{tabular}{c|ccc}');
    expect(tex).toContain('$\\lambda^{(n)}_{k+1}$');
    expect(maskCsv(t)).toBe(
      'new point,lambda_k-1,lambda_k,lambda_k+1\nlambda_3k-1,2/9,8/9,-1/9\nlambda_3k,0,1,0\nlambda_3k+1,-1/9,8/9,2/9\n',
    );
  });

  it('ternary 5-point: the weights of (23)', () => {
    const s = schemeOf(5, 3);
    const t = maskTable(5, 3, s.coefficients(), s.firstIndex());
    expect(t.columns).toEqual([-2, -1, 0, 1, 2]);
    expect(t.cells[0]).toEqual(['-7/243', '70/243', '70/81', '-35/243', '5/243']);
    expect(t.cells[2]).toEqual(['5/243', '-35/243', '70/81', '70/243', '-7/243']);
  });

  it('every row sums to 1 and the table has a rows for any a', () => {
    for (const [n, a] of [
      [3, 5],
      [5, 7],
      [4, 2],
      [6, 3],
      [3, 9],
    ] as const) {
      const s = schemeOf(n, a);
      const t = maskTable(n, a, s.coefficients(), s.firstIndex());
      expect(t.rows.length).toBe(a);
      for (const row of t.cells) {
        const sum = row.reduce((acc, w) => {
          const [p, q] = w.includes('/') ? w.split('/').map(Number) : [Number(w), 1];
          return acc + p / q;
        }, 0);
        expect(sum).toBeCloseTo(1, 12);
      }
    }
  });

  it('binary 4-point: rows 2k, 2k+1 over k-1..k+2 (Dyn-Levin-Gregory)', () => {
    const s = schemeOf(4, 2);
    const t = maskTable(4, 2, s.coefficients(), s.firstIndex());
    expect(t.columns).toEqual([-1, 0, 1, 2]);
    expect(t.cells).toEqual([
      ['0', '1', '0', '0'],
      ['-1/16', '9/16', '9/16', '-1/16'],
    ]);
  });

  it('LaTeX fractions', () => {
    expect(latexFraction('-1/9')).toBe('-\\frac{1}{9}');
    expect(latexFraction('1')).toBe('1');
  });
});

describe('points CSV and JSON', () => {
  const set = { dim: 2 as const, shapes: [Float64Array.from([0.1, 0.2, 1 / 3, -0]), Float64Array.from([5, 6])] };
  it('CSV: a header, then one row per point, shortest round-trip numbers', () => {
    const csv = pointsCsv(set);
    const lines = csv.trim().split('\n');
    expect(lines).toEqual(['shape,index,x,y', '0,0,0.1,0.2', `0,1,${1 / 3},0`, '1,0,5,6']);
    expect(Number(lines[2].split(',')[2])).toBe(1 / 3);
  });
  it('JSON parses and round-trips the numbers', () => {
    const j = JSON.parse(pointsJson({ scheme: 'ternary 3-point', points: 3, arity: 3, level: 1, closed: true }, set));
    expect(j.shapes).toEqual([
      [
        [0.1, 0.2],
        [1 / 3, 0],
      ],
      [[5, 6]],
    ]);
    expect(j.counts).toEqual([2, 1]);
    expect(j.level).toBe(1);
  });
});

describe('OBJ polyline', () => {
  it('v lines and one l element that closes the curve', () => {
    const obj = objPolyline(Float64Array.from([0, 0, 0, 1, 0, 0, 0, 1, 0.5]), true, 'viviani L1', ['made by asub']);
    const lines = obj.trim().split('\n');
    expect(lines[0]).toBe('# made by asub');
    expect(lines[1]).toBe('o viviani_L1');
    expect(lines.filter((l) => l.startsWith('v '))).toEqual(['v 0 0 0', 'v 1 0 0', 'v 0 1 0.5']);
    expect(lines.at(-1)).toBe('l 1 2 3 1');
    expect(
      objPolyline(Float64Array.from([0, 0, 0, 1, 0, 0]), false, 'x')
        .trim()
        .split('\n')
        .at(-1),
    ).toBe('l 1 2');
  });
  it('the 3D curve of Fig. 5: 8 Viviani points, level 4, 648 vertices', () => {
    const s: AppState = { ...DEFAULT_STATE, view: '3d', curve: 'viviani', samples: 8, levels3d: [1, 2, 4] };
    const c = curve3dFromState(s, schemeOf);
    expect(c.level).toBe(4);
    expect(c.coords.length / 3).toBe(8 * 81);
    const obj = objPolyline(c.coords, true, 'v');
    expect(obj.split('\n').filter((l) => l.startsWith('v ')).length).toBe(648);
    // Interpolatory: every 81st vertex is a control point, (r, 0, 0) first.
    expect([c.coords[0], c.coords[1], c.coords[2]]).toEqual([1, 0, -0]);
  });
});

describe('SVG', () => {
  it('the view fits the box, centred, like the playground', () => {
    expect(viewForBox(200, 100, [0, 0, 10, 10])).toEqual({ k: 10, x: 50, y: 100 });
  });
  it('path data: M, L, Z and one pair per vertex', () => {
    const path = new SvgPath();
    tracePolyline(path, Float64Array.from([0, 0, 1, 0, 1, 1]), { k: 10, x: 0, y: 100 }, true, 0);
    const d = path.toString();
    expect(d).toBe('M0 100L10 100 10 90Z');
    expect(vertices(d)).toBe(3);
  });
  it('Fig. 4 at level 4: the level-4 path has 1620 vertices, levels keep their styles', () => {
    const s: AppState = { ...DEFAULT_STATE, levels: 4, hide: { poly: false, marks: false, levels: [3] } };
    const scene = scene2dFromState(s, { width: 800, height: 600 }, schemeOf);
    const svg = buildSvg(scene);
    const path = (level: number): string => {
      const m = new RegExp(`<path[^>]*data-level="${level}"[^>]*d="([^"]*)"`).exec(svg);
      return m ? m[1] : '';
    };
    expect(vertices(path(4))).toBe(1620);
    expect(svg).toMatch(/<path class="refined-curve" data-level="4" data-point-count="1620"/);
    expect(vertices(path(0))).toBe(20);
    expect(vertices(path(1))).toBe(60);
    expect(path(3)).toBe(''); // hidden
    expect(svg).toContain('stroke-dasharray="5 4"'); // the control polygon's dash
    expect((svg.match(/<g class="control-points">(<circle [^>]*\/>)*/)?.[0].match(/<circle /g) ?? []).length).toBe(20);
    expect(svg.startsWith('<?xml')).toBe(true);
  });
  it('Fig. 3: the construction overlay is in the SVG, and level 1 has 12 vertices', () => {
    const s = parse('view=2d&pts=3&a=3&lv=1&closed=1&p=0,0;4,3;8.5,0.8;4.5,-3&f3=0,1&vb=-0.6,-0.8,9.1,3.8').state;
    const svg = buildSvg(scene2dFromState(s, { width: 900, height: 500 }, schemeOf));
    expect(svg).toMatch(/<path class="refined-curve" data-level="1" data-point-count="12"/);
    expect(svg).toContain('<g class="fig3"');
    expect(svg).toContain('λ′₂</text>');
    expect((svg.match(/class="f3-arrow"/g) ?? []).length).toBe(2); // the two ninth-steps' arrowheads
    expect((svg.match(/class="f3-new"/g) ?? []).length).toBe(2);
  });
  it('a comparison over the budget is left out, as the picture leaves it out, and the reason named', () => {
    // 20 closed points: the 7-ary comparison at level 7 makes 20 * 7^7 points, the drawn ternary
    // scheme 20 * 3^7. The export refused the whole file ("refusing to make 16470860 points").
    const over: AppState = { ...DEFAULT_STATE, levels: 7, compare: { kind: 'scheme', points: 3, arity: 7 } };
    expect(comparisonProblem(over)).toBe(
      'The comparison is not drawn. Level 7 would make 16,470,860 points, over the budget of 10,000,000: choose ' +
        'fewer levels, a smaller arity or fewer points.',
    );
    const scene = scene2dFromState(over, { width: 800, height: 600 }, schemeOf);
    expect(scene.compare).toBeNull();
    expect(buildSvg(scene)).toMatch(/data-level="7" data-point-count="43740"/);
    const fits: AppState = { ...over, compare: { kind: 'scheme', points: 3, arity: 5 } };
    expect(comparisonProblem(fits)).toBeNull();
    const compared = scene2dFromState(fits, { width: 800, height: 600 }, schemeOf).compare ?? [];
    expect(compared.reduce((n, c) => n + c.length / 2, 0)).toBe(20 * 5 ** 7);
  });
  it('escapes text', () => {
    expect(xmlEscape('<a & "b">')).toBe('&lt;a &amp; &quot;b&quot;&gt;');
  });
  it('one level at a time gives the same points as refining in one go', () => {
    const sh = [
      [
        [0, 0],
        [3, 0],
        [3, 3],
        [0, 3],
      ] as [number, number][],
    ];
    const lv = refineShapes(sh, schemeOf(5, 3), 3, true);
    const direct = schemeOf(5, 3).refine(Float64Array.from([0, 0, 3, 0, 3, 3, 0, 3]), 2, 3, true);
    expect(Array.from(lv[0][3])).toEqual(Array.from(direct));
  });
});

describe('share links', () => {
  it('the link carries embed and locks and parses back', async () => {
    const url = await shareUrl(
      'https://example.org/sub/asub/',
      DEFAULT_STATE,
      { embed: true, lock: ['points', 'arity'] },
      (s) => `?${encode(s)}`,
    );
    expect(url.startsWith('https://example.org/sub/asub/?view=2d&')).toBe(true);
    const back = parse(new URL(url).search);
    expect(back.ignored).toEqual([]);
    expect(back.state.embed).toBe(true);
    expect(back.state.lock).toEqual(['points', 'arity']);
  });
  it('the page base drops query and hash', () => {
    expect(pageBase('https://h/sub/asub/index.html?x=1#y')).toBe('https://h/sub/asub/index.html');
  });
  it('the iframe snippet escapes its attributes', () => {
    const s = iframeSnippet('https://h/?a=1&b="2"', 400, 300, 'asub <3>');
    expect(s).toBe(
      '<iframe src="https://h/?a=1&amp;b=&quot;2&quot;" width="400" height="300" title="asub &lt;3&gt;" ' +
        'style="border:0;max-width:100%" loading="lazy"></iframe>',
    );
  });
});
