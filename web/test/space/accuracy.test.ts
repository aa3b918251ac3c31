import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, Scheme } from '../../../core-rs/pkg/asub.js';
import {
  accuracySteps,
  accuracyTable,
  type CurveLocator,
  goldenSection,
  makeCurveLocator,
  maxPolygonDistance,
  maxVertexDistance,
  SEARCHES_PER_STEP,
} from '../../src/space/accuracy';
import { type CurveSpec, curveFunction, sampleControlPoints, viviani } from '../../src/space/curves';
import {
  accuracyLevels,
  accuracyReadoutSteps,
  computeAccuracy,
  computeGeometry,
  type SchemeFactory,
} from '../../src/space/geometry';
import type { Vec3 } from '../../src/space/projection';
import { presetState } from '../../src/space/state';

const root = fileURLToPath(new URL('../../../', import.meta.url));

beforeAll(() => {
  initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

const wasmFactory: SchemeFactory = (points, arity) => {
  const scheme = new Scheme(points, arity);
  return { name: scheme.name(), refine: (c, l) => scheme.refine(c, 3, l, true), dispose: () => scheme.free() };
};

function refine(points: number, arity: number, coords: Float64Array, levels: number): Float64Array {
  const scheme = new Scheme(points, arity);
  try {
    return scheme.refine(coords, 3, levels, true);
  } finally {
    scheme.free();
  }
}

const VIVIANI: CurveSpec = { kind: 'viviani', r: 1, b: 0 };
const SEAM: CurveSpec = { kind: 'baseball', r: 1, b: 0.4 };

describe('golden-section search', () => {
  it('finds the minimum of a parabola', () => {
    expect(goldenSection((t) => (t - 0.3) ** 2, -1, 2)).toBeCloseTo(0.3, 7);
  });
});

describe('nearest point on the curve', () => {
  it('is exact for a circle: distance | |p| - 1 | in its plane', () => {
    const circle = (t: number): Vec3 => [Math.cos(t), Math.sin(t), 0];
    const locator = makeCurveLocator(circle, { gridSize: 64 });
    expect(locator.nearest([2, 0, 0]).distance).toBeCloseTo(1, 12);
    expect(locator.nearest([0.3 * Math.cos(2), 0.3 * Math.sin(2), 0]).distance).toBeCloseTo(0.7, 12);
    const n = locator.nearest([Math.cos(1.234) * 1.5, Math.sin(1.234) * 1.5, 0]);
    expect(n.distance).toBeCloseTo(0.5, 12);
    expect(n.t).toBeCloseTo(1.234, 8);
    // Off the plane: sqrt((rho - 1)^2 + z^2).
    expect(locator.nearest([0, 3, 4]).distance).toBeCloseTo(Math.hypot(2, 4), 12);
  });

  it("finds points pushed off Viviani's curve along its normal plane, at the known distance", () => {
    const at = curveFunction(VIVIANI);
    const locator = makeCurveLocator(at);
    for (const t of [0.3, 1.1, 2.0, 2.9, 4.4, 5.5]) {
      const p = at(t);
      // A direction normal to the tangent: the cylinder's normal (x - 1/2, y, 0) is, since the
      // curve lies on the cylinder. Small offsets keep p's nearest point at t.
      const d = 1e-3 + 0.01 * t;
      const nx = p[0] - 0.5,
        ny = p[1],
        len = Math.hypot(nx, ny);
      const q: Vec3 = [p[0] + (d * nx) / len, p[1] + (d * ny) / len, p[2]];
      const nearest = locator.nearest(q);
      expect(nearest.distance).toBeCloseTo(d, 9);
      expect(nearest.t).toBeCloseTo(t, 5);
    }
  });

  it('is not fooled by the vertex index: a shifted sampling is still on the curve', () => {
    const locator = makeCurveLocator(curveFunction(SEAM));
    const pts = sampleControlPoints(SEAM, 37, 0.123);
    expect(maxVertexDistance(locator, pts)).toBeLessThan(1e-9);
  });

  it("near Viviani's double point takes the nearer branch", () => {
    const locator = makeCurveLocator(curveFunction(VIVIANI));
    // (1 - d, 0, 0) is inside the sphere, at distance ~d from the crossing point.
    expect(locator.nearest([0.999, 0, 0]).distance).toBeCloseTo(0.001, 6);
    expect(locator.nearest(viviani(Math.PI, 1)).distance).toBeLessThan(1e-9);
  });

  it("measures a chord's sag in the polygon distance", () => {
    const circle = (t: number): Vec3 => [Math.cos(t), Math.sin(t), 0];
    const locator = makeCurveLocator(circle, { gridSize: 256 });
    const square = new Float64Array([1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0]);
    expect(maxVertexDistance(locator, square)).toBeLessThan(1e-12);
    // The middle of each side is at 1/sqrt 2 from the centre.
    expect(maxPolygonDistance(locator, square, true)).toBeCloseTo(1 - Math.SQRT1_2, 12);
  });
});

describe('accuracy of real refinement', () => {
  const levels = [0, 1, 2, 3, 4];
  const table = (spec: CurveSpec, n: number, points: number, arity: number) => {
    const control = sampleControlPoints(spec, n);
    return accuracyTable(
      makeCurveLocator(curveFunction(spec)),
      levels.map((level) => ({ level, coords: level === 0 ? control : refine(points, arity, control, level) })),
    );
  };

  for (const [name, spec, n, points] of [
    ['Viviani, ternary 3-point', VIVIANI, 8, 3],
    ['seam, ternary 5-point', SEAM, 16, 5],
  ] as const) {
    it(`${name}: the drawn polygon gets closer to the curve level by level, converging`, () => {
      const rows = table(spec, n, points, 3);
      expect(rows.map((r) => r.pointCount)).toEqual(levels.map((l) => n * 3 ** l));
      expect(rows[0].vertexError).toBeLessThan(1e-12); // interpolatory: control points are on the curve
      // Falls while the chords' sag dominates ...
      expect(rows[1].polygonError).toBeLessThan(rows[0].polygonError);
      expect(rows[2].polygonError).toBeLessThan(rows[1].polygonError);
      expect(rows[4].polygonError).toBeLessThan(rows[0].polygonError / 1.5);
      // ... then converges (geometrically) to the limit curve's distance from the exact one.
      const steps = rows.slice(1).map((r, i) => Math.abs(r.polygonError - rows[i].polygonError));
      for (let i = 1; i < steps.length; i++) expect(steps[i]).toBeLessThan(steps[i - 1]);
    });

    it(`${name}: vertex distances never shrink (old vertices stay) and settle at the limit curve`, () => {
      const rows = table(spec, n, points, 3);
      for (let i = 1; i < rows.length; i++)
        expect(rows[i].vertexError).toBeGreaterThanOrEqual(rows[i - 1].vertexError - 1e-15);
      expect(Math.abs(rows[4].vertexError - rows[3].vertexError)).toBeLessThan(0.05 * rows[4].vertexError);
    });
  }

  it('the error falls with denser sampling at the rate of the scheme (3-point: h^3, 5-point: h^5)', () => {
    const limitError = (spec: CurveSpec, n: number, points: number) =>
      maxVertexDistance(makeCurveLocator(curveFunction(spec)), refine(points, 3, sampleControlPoints(spec, n), 4));
    const v = [16, 32, 64].map((n) => limitError(VIVIANI, n, 3));
    const s = [32, 64].map((n) => limitError(SEAM, n, 5));
    // Doubling n divides the error by about 2^3 = 8 (Viviani) and 2^5 = 32 (seam).
    expect(v[0] / v[1]).toBeGreaterThan(5);
    expect(v[1] / v[2]).toBeGreaterThan(6);
    expect(s[0] / s[1]).toBeGreaterThan(16);
  });

  it('computeGeometry refines with the wasm core and reports every level up to the finest shown', () => {
    const g = computeGeometry(presetState('baseball'), wasmFactory);
    expect(g.schemeError).toBeNull();
    expect(g.schemeName).toMatch(/5-point/);
    expect([...g.refined.keys()]).toEqual([0, 1, 2, 3, 4]);
    expect(g.refined.get(4)!.length / 3).toBe(16 * 81);
    const rows = computeAccuracy(presetState('baseball'), g, wasmFactory);
    expect(rows.map((r) => r.level)).toEqual([0, 1, 2, 3, 4]);
    expect(rows[0].vertexError).toBeLessThan(1e-12);
  });

  it('levels too large for the page are refined for the readout, up to 200,000 points', () => {
    // 16 samples, 5-point a = 5: level 5 is 50,000 points, drawn by the worker, not the page.
    const state = { ...presetState('baseball'), points: 5, arity: 5, levels: [2, 5] };
    const g = computeGeometry(state, wasmFactory);
    expect([...g.refined.keys()]).toEqual([0, 1, 2]);
    expect(g.large).toEqual([5]);
    const levels = accuracyLevels(state, g, wasmFactory);
    expect(levels.map((l) => l.coords.length / 3)).toEqual([16, 80, 400, 2000, 10_000, 50_000]);
    expect(levels[2].coords).toBe(g.refined.get(2)); // the page's, not made again
    const scheme = new Scheme(5, 5);
    expect(levels[5].coords).toEqual(scheme.refine(g.control, 3, 5, true));
    scheme.free();
    // Past the readout's 200,000 points, the finest level reported is the finest within them.
    const over = { ...state, levels: [7] }; // 16 * 5^7 = 1,250,000 points
    const top = accuracyLevels(over, computeGeometry(over, wasmFactory), wasmFactory);
    expect(top.map((l) => l.level)).toEqual([0]);
  });

  it('the readout names the shown levels it leaves out, with their point counts', () => {
    // 16 samples, a = 5: level 6 is 250,000 points, over the readout's 200,000; level 2 is 400.
    const state = { ...presetState('baseball'), points: 5, arity: 5, levels: [2, 6] };
    const steps = accuracyReadoutSteps(state, computeGeometry(state, wasmFactory), wasmFactory);
    let r = steps.next();
    while (!r.done) r = steps.next();
    expect(r.value.rows.map((row) => row.level)).toEqual([0, 1, 2]);
    expect(r.value.unmeasured).toEqual([{ level: 6, pointCount: 250_000 }]);
    expect(r.value.size).toBe(state.r);
  });

  it('computeGeometry explains an invalid scheme instead of throwing', () => {
    const g = computeGeometry({ ...presetState('viviani'), arity: 4 }, wasmFactory);
    expect(g.schemeError).toMatch(/odd arity/);
    expect([...g.refined.keys()]).toEqual([0]);
  });

  it('the readout in steps searches at most 16 points a step, and gives the same table', () => {
    // A step is the least the 3D view's slices can do: 64 cold searches were 40 ms of a 12 ms slice.
    const locator = makeCurveLocator(curveFunction(VIVIANI));
    let searches = 0;
    const counting: CurveLocator = {
      nearest: (p) => {
        searches++;
        return locator.nearest(p);
      },
    };
    const levels = [{ level: 2, coords: refine(3, 3, sampleControlPoints(VIVIANI, 8), 2) }];
    const steps = accuracySteps(counting, levels);
    let most = 0;
    let before = 0;
    let r = steps.next();
    for (; !r.done; r = steps.next()) {
      most = Math.max(most, searches - before);
      before = searches;
    }
    expect(searches).toBe(2 * 72); // the vertices and the edges' midpoints
    expect(most).toBeLessThanOrEqual(SEARCHES_PER_STEP);
    expect(SEARCHES_PER_STEP).toBeLessThanOrEqual(16);
    expect(r.value).toEqual(accuracyTable(locator, levels));
  });
});
