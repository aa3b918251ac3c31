import { describe, expect, it } from 'vitest';
import {
  drawScene,
  nearestVertex,
  type Scene,
  toScreen,
  toWorld,
  tracePolyline,
  type View,
} from '../../src/draw/plane';
import { svgStringSurface } from '../../src/draw/svg-surface';
import { NO_HIDDEN } from '../../src/state/plane';

function recorder() {
  const calls: [string, number, number][] = [];
  return {
    calls,
    ctx: {
      moveTo: (x: number, y: number) => calls.push(['M', x, y]),
      lineTo: (x: number, y: number) => calls.push(['L', x, y]),
      closePath: () => calls.push(['Z', 0, 0]),
    } as unknown as CanvasRenderingContext2D,
  };
}

describe('canvas rendering', () => {
  const view: View = { k: 100, x: 10, y: 500 };

  it('maps world to screen with y up, and back', () => {
    expect(toScreen(view, 1, 2)).toEqual([110, 300]);
    expect(toWorld(view, 110, 300)).toEqual([1, 2]);
  });

  it('decimates a dense polyline to screen resolution and keeps its last vertex', () => {
    const n = 1_000_000;
    const c = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) {
      c[2 * i] = (i / (n - 1)) * 5; // 500 px long
      c[2 * i + 1] = Math.sin(i) * 1e-4; // jitter far below a pixel
    }
    const { ctx, calls } = recorder();
    const drawn = tracePolyline(ctx, c, view, false);
    expect(drawn).toBeLessThan(1100);
    expect(drawn).toBeGreaterThan(900);
    expect(calls[0][0]).toBe('M');
    const last = calls[calls.length - 1];
    expect(last[1]).toBeCloseTo(510, 6);
  });

  it('keeps every vertex when they are pixels apart, and closes closed polygons', () => {
    const c = new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);
    const { ctx, calls } = recorder();
    expect(tracePolyline(ctx, c, view, true)).toBe(4);
    expect(calls.map((x) => x[0]).join('')).toBe('MLLLZ');
  });

  it('finds the nearest vertex within a tolerance in pixels', () => {
    const c = new Float64Array([0, 0, 1, 0, 1, 1]);
    expect(nearestVertex(c, view, 112, 501, 5).index).toBe(1);
    expect(nearestVertex(c, view, 160, 450, 5).index).toBe(-1);
  });
});

describe('old and new marks', () => {
  // A closed level of 8 points on a circle of radius 3, 100 px a unit: far enough apart to be marked.
  const ring = Float64Array.from({ length: 16 }, (_, j) => 3 * (j % 2 ? Math.sin : Math.cos)((Math.PI * (j >> 1)) / 4));
  const scene = (oldPoints?: number | null): Scene => ({
    width: 800,
    height: 800,
    view: { k: 100, x: 400, y: 400 },
    closed: true,
    arity: 2,
    levels: 1,
    hide: NO_HIDDEN,
    shapes: [[ring.filter((_, j) => j % 4 < 2), ring]],
    compare: null,
    catmullRom: null,
    ...(oldPoints === undefined ? {} : { oldPoints }),
  });
  /** The squares (4 sides, 2 of them `h`) and circles (2 arcs) of the marks. */
  const marks = (s: Scene) => {
    const surface = svgStringSurface();
    drawScene(surface, s);
    const svg = surface.markup();
    const d = (cls: string): string | null =>
      new RegExp(`<path class="${cls}"[^>]* d="([^"]*)"`).exec(svg)?.[1] ?? null;
    const squares = d('old-points')?.match(/h/g)?.length;
    return {
      hasOld: svg.includes('old-points'),
      squares: (squares ?? 0) / 2,
      circles: (d('new-points')?.match(/A/g)?.length ?? 0) / 2,
    };
  };

  it('the family (no residue given): every a-th point is old', () => {
    expect(marks(scene())).toEqual({ hasOld: true, squares: 4, circles: 4 });
  });

  it('a shifted interpolatory mask: the squares follow its residue', () => {
    const surface = svgStringSurface();
    drawScene(surface, scene(1));
    const d = /<path class="old-points"[^>]* d="M([-\d.]+) ([-\d.]+)/.exec(surface.markup());
    // The first square is point 1's (at 45°), its corner half a square (2.5 px) up and left.
    const [x, y] = [400 + 300 * Math.SQRT1_2, 400 - 300 * Math.SQRT1_2];
    expect([Number(d?.[1]), Number(d?.[2])]).toEqual([expect.closeTo(x - 2.5, 1), expect.closeTo(y - 2.5, 1)]);
  });

  it('an approximating mask keeps no point: no squares at all, every point a circle', () => {
    expect(marks(scene(null))).toEqual({ hasOld: false, squares: 0, circles: 8 });
  });
});
