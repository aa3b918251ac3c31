// The 3D view's panels as one SVG / PNG picture: what space-picture.ts makes from a state and the
// export draws through the screen's own drawPanel.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync, Scheme } from '../../../core-rs/pkg/asub.js';
import { canvasSurface } from '../../src/draw/canvas-surface';
import { recordingSurface } from '../../src/draw/recording-surface';
import type { Paint, PathSink, Surface, Tag, TextStyle } from '../../src/draw/surface';
import { svgStringSurface } from '../../src/draw/svg-surface';
import { exportFileName } from '../../src/export/names';
import { buildSvg3d, pictureDesc, pictureTitle } from '../../src/export/scene3d';
import type { SchemeFactory } from '../../src/space/geometry';
import { apply, transpose, viewRotation } from '../../src/space/projection';
import { defaultFrames, drawSpacePicture, type PanelFrame, spacePicture } from '../../src/space/space-picture';
import { presetState, type SpaceViewState } from '../../src/space/state';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

const wasmFactory: SchemeFactory = (points, arity) => {
  const scheme = new Scheme(points, arity);
  return { name: scheme.name(), refine: (c, l) => scheme.refine(c, 3, l, true), dispose: () => scheme.free() };
};

/** Fig. 5: Viviani's curve from 8 samples, the ternary 3-point scheme. */
const fig5 = (levels: number[], more: Partial<SpaceViewState> = {}): SpaceViewState => ({
  ...presetState('viviani'),
  samples: 8,
  points: 3,
  arity: 3,
  levels,
  ...more,
});

/** The <g class="panel"> elements of an SVG, each with its level and inner markup. */
function panels(svg: string): { level: number; count: number; body: string }[] {
  const out: { level: number; count: number; body: string }[] = [];
  const re = /<g class="panel" data-level="(\d+)" data-point-count="(\d+)"[^>]*>/g;
  const starts = [...svg.matchAll(re)];
  starts.forEach((m, i) => {
    const end = i + 1 < starts.length ? starts[i + 1].index : svg.length;
    out.push({ level: Number(m[1]), count: Number(m[2]), body: svg.slice(m.index, end) });
  });
  return out;
}

/** Edges drawn by the paths of a class: each subpath of k vertices draws k - 1 (SVG "M x yL x y x y"). */
function edges(body: string, cls: string): number {
  let n = 0;
  for (const m of body.matchAll(new RegExp(`<path class="${cls}"[^>]* d="([^"]*)"`, 'g'))) {
    for (const sub of m[1].split('M').filter((x) => x.length > 0)) {
      const numbers = sub.match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? [];
      n += numbers.length / 2 - 1;
    }
  }
  return n;
}

describe('the 3D panels as an SVG', () => {
  it('has a group per panel, with every refined vertex of Fig. 5 at level 1 (24 points, closed)', () => {
    const picture = spacePicture(fig5([1]), null, wasmFactory);
    const svg = buildSvg3d(picture, drawSpacePicture);
    const ps = panels(svg);
    expect(ps.map((p) => [p.level, p.count])).toEqual([
      [0, 8],
      [1, 24],
    ]);
    // Closed polygons: as many edges as points, none skipped for being under half a pixel.
    expect(edges(ps[1].body, 'refined')).toBe(24);
    expect(edges(ps[0].body, 'control')).toBe(8);
    expect(edges(ps[1].body, 'control')).toBe(8);
    expect(ps[1].body).toContain('>(b) level 1, 24 points</text>');
    expect(ps[0].body).toContain('>(a) control polygon, 8 points</text>');
    // Each panel has its triad and its clip.
    for (const p of ps) {
      expect(p.body.match(/<g class="triad">/g)).toHaveLength(1);
      expect(p.body).toMatch(/<clipPath id="clip-\d+"><rect width="320" height="320"\/><\/clipPath>/);
    }
    expect(svg).not.toMatch(/NaN|Infinity/);
    expect(svg).toContain("<title>Viviani's curve, 8 control points: the ternary 3-point scheme, level 1</title>");
    expect(svg).toMatch(/<desc>Made with asub\. Camera: yaw -?[\d.]+°, pitch -?[\d.]+°, zoom 1, orthographic/);
    expect(svg).toContain('Panels: control polygon (8 points), level 1 (24 points).</desc>');
  });

  it('lays the panels out as given (two columns by default) and refines the levels 2 and 4 in full', () => {
    const picture = spacePicture(fig5([1, 2, 4]), null, wasmFactory);
    expect(picture.panels.map((p) => p.frame)).toEqual(defaultFrames([1, 2, 4]));
    expect([picture.width, picture.height]).toEqual([648, 648]);
    const ps = panels(buildSvg3d(picture, drawSpacePicture));
    expect(ps.map((p) => p.count)).toEqual([8, 24, 72, 648]);
    expect(ps.map((p) => edges(p.body, 'refined'))).toEqual([0, 24, 72, 648]);
    expect(ps[3].body).toContain('transform="translate(328 328)"');
    // What the SVG_WARN_POINTS warning counts: the levels' points.
    expect(picture.points).toBe(24 + 72 + 648);
    const frames: PanelFrame[] = [0, 1, 2, 4].map((level, i) => ({ level, x: i * 210, y: 0, width: 200, height: 150 }));
    const row = spacePicture(fig5([1, 2, 4]), frames, wasmFactory);
    expect([row.width, row.height]).toEqual([830, 150]);
    // Frames for other levels than shown are not used.
    expect(spacePicture(fig5([1, 2]), frames, wasmFactory).panels.map((p) => p.frame)).toEqual(defaultFrames([1, 2]));
  });

  it('says the camera in its description and the levels in its name', () => {
    const picture = spacePicture(
      fig5([1, 2], { yaw: 12.5, pitch: -20, zoom: 1.5, projection: 'persp' }),
      null,
      wasmFactory,
    );
    expect(pictureDesc(picture)).toContain('Camera: yaw 12.5°, pitch -20°, zoom 1.5, perspective projection.');
    expect(pictureTitle(picture)).toBe("Viviani's curve, 8 control points: the ternary 3-point scheme, levels 1, 2");
    expect(exportFileName(3, 3, picture.levels, 'svg')).toBe('ternary-3pt-L1-2.svg');
    expect(exportFileName(3, 3, 4, 'obj')).toBe('ternary-3pt-L4.obj');
  });

  it('stays a valid picture with a control point behind the eye (perspective)', () => {
    const base = fig5([1], { projection: 'persp', context: false });
    const control = Array.from(spacePicture(base, null, wasmFactory).panels[0].content.points?.coords ?? []);
    // Ten radii toward the viewer: behind the eye, which is 3.5 radii out.
    const toward = apply(transpose(viewRotation(base.yaw, base.pitch)), [0, 0, 10]);
    control.splice(0, 3, ...toward);
    const picture = spacePicture({ ...base, controlPoints: control }, null, wasmFactory);
    const svg = buildSvg3d(picture, drawSpacePicture);
    expect(svg).not.toMatch(/NaN|Infinity/);
    const ps = panels(svg);
    expect(ps.map((p) => p.count)).toEqual([8, 24]);
    // The edges at the point behind the eye are left out, the others drawn.
    const drawn = edges(ps[0].body, 'control');
    expect(drawn).toBeGreaterThan(0);
    expect(drawn).toBeLessThan(8);
    // Its point is left out too: 7 circles of the 8 (two half arcs each).
    expect((ps[0].body.match(/<path class="points"[^>]* d="([^"]*)"/g) ?? []).join('').match(/A/g)).toHaveLength(14);
  });
});

describe('the 3D panels when the scheme refines nothing', () => {
  it('are the control polygon in every panel, and say why', () => {
    const refusing: SchemeFactory = () => {
      throw new Error('No such scheme: N = 2 is even');
    };
    const picture = spacePicture(fig5([1, 2]), null, refusing);
    const svg = buildSvg3d(picture, drawSpacePicture);
    expect(picture.schemeError).toBe('No such scheme: N = 2 is even');
    expect(panels(svg).map((p) => [p.level, p.count])).toEqual([
      [0, 8],
      [1, 0],
      [2, 0],
    ]);
    expect(svg).toContain('>(c) level 2: not refined</text>');
    expect(svg).toContain('Nothing refined: No such scheme: N = 2 is even.</desc>');
    expect(svg).not.toMatch(/NaN|Infinity/);
  });
});

/** A surface that logs each call (kind, paint or style, tag) and, for a path, its vertex count. */
function logger(minStep: number): Surface & { log: string[]; vertices: number } {
  const log: string[] = [];
  const counter = { vertices: 0 };
  const sink: PathSink = {
    moveTo: () => void counter.vertices++,
    lineTo: () => void counter.vertices++,
    bezierCurveTo: () => undefined,
    closePath: () => undefined,
    arc: () => undefined,
    rect: () => undefined,
  };
  const self = {
    minStep,
    log,
    get vertices() {
      return counter.vertices;
    },
    path(p: Paint, trace: (s: PathSink) => void, tag?: Tag) {
      log.push(`path ${JSON.stringify(p)} ${JSON.stringify(tag ?? {})}`);
      trace(sink);
    },
    circle: (x: number, y: number, r: number, p: Paint) => void log.push(`circle ${x} ${y} ${r} ${JSON.stringify(p)}`),
    text: (x: number, y: number, t: string, s: TextStyle) => void log.push(`text ${x} ${y} ${t} ${JSON.stringify(s)}`),
    group(tag: Tag, body: () => void) {
      log.push(`group ${JSON.stringify(tag)}`);
      body();
      log.push('end');
    },
  };
  return self;
}

/** A 2D context that logs its drawing calls (the screen's canvas, without pixels). */
function mockContext(): { ctx: CanvasRenderingContext2D; calls: string[] } {
  const calls: string[] = [];
  const state: Record<string | symbol, unknown> = {};
  const ctx = new Proxy(state, {
    get: (t, k) => (k in t ? t[k] : (..._args: unknown[]) => void calls.push(String(k))),
    set: (t, k, v) => {
      t[k] = v;
      return true;
    },
  });
  return { ctx: ctx as unknown as CanvasRenderingContext2D, calls };
}

describe('one drawing for the screen and the exports', () => {
  it('makes the same calls on a canvas surface and on an SVG one (the SVG keeping every vertex)', () => {
    const picture = spacePicture(fig5([1, 2, 4]), null, wasmFactory);
    const canvas = recordingSurface(0.5);
    drawSpacePicture(canvas.surface, picture);
    const svg = recordingSurface(0);
    drawSpacePicture(svg.surface, picture);
    const onCanvas = logger(0.5);
    for (const call of canvas.calls) call(onCanvas);
    const inSvg = logger(0);
    for (const call of svg.calls) call(inSvg);
    expect(inSvg.log.length).toBeGreaterThan(100);
    expect(inSvg.log).toEqual(onCanvas.log);
    expect(inSvg.vertices).toBeGreaterThanOrEqual(onCanvas.vertices);
    // Replayed on an SVG surface, the recorded calls give the SVG drawn directly.
    const direct = svgStringSurface();
    drawSpacePicture(direct, picture);
    const replayed = svgStringSurface();
    for (const call of svg.calls) call(replayed);
    expect(replayed.markup()).toBe(direct.markup());
  });

  it('strokes on the canvas what the SVG has as stroked paths, and clips each panel', () => {
    const picture = spacePicture(fig5([1, 2]), null, wasmFactory);
    const { ctx, calls } = mockContext();
    drawSpacePicture(canvasSurface(ctx), picture);
    const svg = buildSvg3d(picture, drawSpacePicture);
    const stroked = (svg.match(/<path [^>]*stroke="(?!none)[^"]+"/g) ?? []).length;
    const filled = (svg.match(/<path [^>]*fill="(?!none)[^"]+"/g) ?? []).length;
    expect(calls.filter((c) => c === 'stroke').length).toBe(stroked);
    expect(calls.filter((c) => c === 'fill').length).toBe(filled);
    expect(calls.filter((c) => c === 'clip').length).toBe(3);
    expect(calls.filter((c) => c === 'fillText').length).toBe((svg.match(/<text /g) ?? []).length);
    expect(calls.filter((c) => c === 'save').length).toBe(calls.filter((c) => c === 'restore').length);
  });
});
