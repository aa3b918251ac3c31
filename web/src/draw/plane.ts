// The 2D picture: the control polygons, every shown level in its own style, the comparison and the
// old/new marks, drawn on any Surface (screen canvas, SVG export, PNG export). Plain data in:
// nothing here reads the state or the DOM.

import { curveCatmullRom, curveCatmullRomClosed, line } from 'd3-shape';
import { isOldPoint } from '../core/old-points';
import type { Hidden, Shape } from '../state/plane';
import {
  COMPARE_STYLE,
  CONTROL_STYLE,
  levelStyle,
  NEW_MARK,
  NEW_MARK_RADIUS,
  OLD_MARK,
  OLD_MARK_HALF,
  strokeOf,
} from './styles';
import type { PathSink, Surface } from './surface';

/** World -> screen: (x + k wx, y - k wy), y up in the world. */
export interface View {
  readonly k: number;
  readonly x: number;
  readonly y: number;
}

export const toScreen = (v: View, wx: number, wy: number): [number, number] => [v.x + v.k * wx, v.y - v.k * wy];
export const toWorld = (v: View, sx: number, sy: number): [number, number] => [(sx - v.x) / v.k, (v.y - sy) / v.k];

/** Most last-level points that still get old/new marks. */
export const MARK_LIMIT = 20_000;
export const MARK_SPACING_PX = 7;

export interface Scene {
  readonly width: number;
  readonly height: number;
  readonly view: View;
  readonly closed: boolean;
  readonly arity: number;
  /** The chosen level L. */
  readonly levels: number;
  readonly hide: Hidden;
  /** Per shape, levels 0..L (flat x,y): every point, or (see `counts`) the ones the screen shows. */
  readonly shapes: readonly (readonly Float64Array[])[];
  /**
   * Per shape and level, the points of the full level when `shapes` holds fewer (reduced to this
   * screen, to within half a pixel, by the worker): drawn as they are, counted as the full level.
   */
  readonly counts?: readonly (readonly number[])[];
  /** Second scheme at level L, per shape (flat), when comparing with a scheme. */
  readonly compare: readonly Float64Array[] | null;
  /** Control shapes, when comparing with Catmull-Rom. */
  readonly catmullRom: readonly Shape[] | null;
  /**
   * Which points of level L are old (kept from level L-1): those whose index is this modulo the
   * arity; null when the scheme keeps none (an approximating mask: every point is new). Absent: 0,
   * the family's (core/old-points.ts finds it for a mask).
   */
  readonly oldPoints?: number | null;
}

/**
 * Adds a polyline in screen coordinates to a path; returns how many vertices it drew. A vertex
 * closer than `minStep` pixels (Manhattan) to the last one drawn is skipped, the last vertex never.
 */
export function tracePolyline(sink: PathSink, c: Float64Array, v: View, closed: boolean, minStep = 0.5): number {
  const n = c.length >> 1;
  if (n === 0) return 0;
  let lx = v.x + v.k * c[0];
  let ly = v.y - v.k * c[1];
  sink.moveTo(lx, ly);
  let drawn = 1;
  for (let i = 1; i < n; i++) {
    const x = v.x + v.k * c[2 * i];
    const y = v.y - v.k * c[2 * i + 1];
    if (Math.abs(x - lx) + Math.abs(y - ly) >= minStep || i === n - 1) {
      sink.lineTo(x, y);
      lx = x;
      ly = y;
      drawn++;
    }
  }
  if (closed && n > 2) sink.closePath();
  return drawn;
}

/** Points of shape `s`'s level `l` (of the full level, when the scene holds a reduced one). */
function pointCount(scene: Scene, s: number, l: number): number {
  return scene.counts?.[s]?.[l] ?? (scene.shapes[s][l]?.length ?? 0) >> 1;
}

/** Vertices of level l over all shapes. */
function levelCount(scene: Scene, l: number): number {
  let n = 0;
  for (let s = 0; s < scene.shapes.length; s++) n += pointCount(scene, s, l);
  return n;
}

/** One path through level l of every shape. */
function drawLevel(surface: Surface, scene: Scene, l: number, cls: string): void {
  const style = l === 0 ? CONTROL_STYLE : levelStyle(l, scene.levels);
  const trace = (p: PathSink): void => {
    scene.shapes.forEach((s, i) => {
      const c = s[l];
      if (!c) return;
      // A reduced level is at screen resolution already: drawn point for point.
      const reduced = pointCount(scene, i, l) !== c.length >> 1;
      tracePolyline(p, c, scene.view, scene.closed, reduced ? 0 : surface.minStep);
    });
  };
  surface.path(strokeOf(style), trace, { class: cls, data: { level: l, 'point-count': levelCount(scene, l) } });
}

function drawComparison(surface: Surface, scene: Scene): void {
  const { view, closed } = scene;
  const paint = strokeOf(COMPARE_STYLE, 0.9);
  const compare = scene.compare;
  if (compare) {
    const trace = (p: PathSink): void => {
      for (const c of compare) tracePolyline(p, c, view, closed, surface.minStep);
    };
    surface.path(paint, trace, { class: 'compare' });
  }
  const shapes = scene.catmullRom;
  if (shapes) {
    const trace = (p: PathSink): void => {
      // d3's line() draws to anything with the canvas path methods.
      const path = line<readonly [number, number]>()
        .x((q) => view.x + view.k * q[0])
        .y((q) => view.y - view.k * q[1])
        .curve(closed ? curveCatmullRomClosed.alpha(0.5) : curveCatmullRom.alpha(0.5))
        .context(p as unknown as CanvasRenderingContext2D);
      for (const s of shapes) if (s.length >= 2) path(s as [number, number][]);
    };
    surface.path(paint, trace, { class: 'compare catmull-rom' });
  }
}

/**
 * Old points (kept from level L-1: every a-th vertex, when the scheme keeps any) as dark squares,
 * new points as light circles.
 */
function drawMarks(surface: Surface, scene: Scene): void {
  const { view, arity, levels } = scene;
  const residue = scene.oldPoints === undefined ? 0 : scene.oldPoints;
  const each = (old: boolean, p: PathSink): void => {
    for (const s of scene.shapes) {
      const c = s[levels];
      if (!c) continue;
      const n = c.length >> 1;
      for (let i = 0; i < n; i++) {
        if (isOldPoint(i, arity, residue) !== old) continue;
        const x = view.x + view.k * c[2 * i];
        const y = view.y - view.k * c[2 * i + 1];
        if (old) p.rect(x - OLD_MARK_HALF, y - OLD_MARK_HALF, 2 * OLD_MARK_HALF, 2 * OLD_MARK_HALF);
        else {
          p.moveTo(x + NEW_MARK_RADIUS, y);
          p.arc(x, y, NEW_MARK_RADIUS, 0, 2 * Math.PI);
        }
      }
    }
  };
  surface.group({ class: 'marks' }, () => {
    surface.path(NEW_MARK, (p) => each(false, p), { class: 'new-points' });
    // An approximating mask moves every point: no square would be true.
    if (residue !== null) surface.path(OLD_MARK, (p) => each(true, p), { class: 'old-points' });
  });
}

/** The curves: control polygon, levels 1..L (each unless hidden), the comparison, the marks. */
export function drawScene(surface: Surface, scene: Scene): void {
  const { levels, hide } = scene;
  if (!hide.poly) drawLevel(surface, scene, 0, 'control-polygon');
  for (let l = 1; l <= levels; l++) {
    if (!hide.levels.includes(l)) drawLevel(surface, scene, l, l === levels ? 'refined-curve' : 'level');
  }
  drawComparison(surface, scene);
  if (levels >= 1 && !hide.marks && !hide.levels.includes(levels) && marksFit(scene)) drawMarks(surface, scene);
}

/**
 * Whether the old/new marks of the last level can be told apart on screen: not too many, and on
 * average at least MARK_SPACING_PX apart along the curve (zoom in to see them on a dense level).
 */
export function marksFit(scene: Scene): boolean {
  const { view, levels } = scene;
  const total = levelCount(scene, levels);
  // Counted first: measuring a million-point level just to refuse it cost tens of ms a frame.
  if (total === 0 || total > MARK_LIMIT) return false;
  let length = 0;
  for (const s of scene.shapes) {
    const c = s[levels];
    if (!c) continue;
    const n = c.length >> 1;
    for (let i = 1; i < n; i++) length += Math.hypot(c[2 * i] - c[2 * i - 2], c[2 * i + 1] - c[2 * i - 1]);
  }
  return (length * view.k) / total >= MARK_SPACING_PX;
}

/** Nearest vertex of c to the screen point (sx, sy) within tol pixels: its index, or -1. */
export function nearestVertex(
  c: Float64Array,
  v: View,
  sx: number,
  sy: number,
  tol: number,
): { index: number; d2: number } {
  let best = -1;
  let bestD = tol * tol;
  const n = c.length >> 1;
  for (let i = 0; i < n; i++) {
    const dx = v.x + v.k * c[2 * i] - sx;
    const dy = v.y - v.k * c[2 * i + 1] - sy;
    const d = dx * dx + dy * dy;
    if (d < bestD) {
      bestD = d;
      best = i;
    }
  }
  return { index: best, d2: bestD };
}
