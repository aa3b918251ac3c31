// Draws one panel of the 3D view on a Surface (the screen's canvas, the SVG and PNG exports):
// polylines and points, all projected with one Projector, drawn back to front in depth slices
// (painter's algorithm) so that nearer pieces are drawn over farther ones, with depth cueing: nearer
// lines are wider and more opaque. Curves get a thin halo of the background colour, so where a near
// strand crosses a far one the far one visibly passes behind.

import type { PathSink, Surface, TextStyle } from '../draw/surface';
import { apply, type Projector, type Vec3 } from './projection';
import type { Polyline } from './scene';
import { AXES } from './scene';

export interface LineStyle {
  readonly color: string;
  /** Line width in CSS pixels at the depth of the scene's centre. */
  readonly width: number;
  readonly alpha: number;
  readonly dash?: readonly number[];
  /** Cut a gap into whatever lies behind (curves yes, wireframes no). */
  readonly halo?: boolean;
}

export interface PanelLayer {
  /** What it is ('context', 'refined'): the class of its paths in an SVG. */
  readonly name?: string;
  /** Drawn in one style; a wireframe is many polylines in one layer. */
  readonly lines: readonly Polyline[];
  readonly style: LineStyle;
}

export interface PanelPoints {
  /** Flat [x0, y0, z0, ...]. */
  readonly coords: ArrayLike<number>;
  readonly color: string;
  readonly radius: number;
}

export interface PanelContent {
  readonly layers: readonly PanelLayer[];
  readonly points?: PanelPoints;
  readonly label: string;
  readonly background: string;
}

/**
 * Depth slices. Segments are drawn slice by slice from the back; within a slice, layer by layer in
 * their given order (context, exact curve, control polygon, refined curve, points). Twenty slices
 * keep strands that cross at different depths correctly ordered while the whole panel costs a few
 * hundred stroke calls, not one per segment.
 */
const SLICES = 20;

/** 0 at the back of the bounding sphere, 1 at the front. */
function nearness(depth: number): number {
  return Math.max(0, Math.min(1, (depth + 1) / 2));
}

function sliceOf(depth: number): number {
  return Math.min(SLICES - 1, Math.floor(nearness(depth) * SLICES));
}

export function cueWidth(width: number, depth: number): number {
  return width * (0.45 + 0.9 * nearness(depth));
}

export function cueAlpha(alpha: number, depth: number): number {
  return alpha * (0.3 + 0.7 * nearness(depth));
}

/**
 * Projects flat world coordinates into flat screen triples x, y, depth; a point that has no finite
 * triple (behind the eye in perspective, or not a number) gets x NaN, and is skipped.
 */
function projectAll(coords: ArrayLike<number>, projector: Projector): Float64Array {
  const n = coords.length / 3;
  const out = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const q = projector.project([coords[3 * i], coords[3 * i + 1], coords[3 * i + 2]]);
    // One test for the three: a sum is finite only if each term is (and Infinity - Infinity is NaN).
    out[3 * i] = Number.isFinite(q.x + q.y + q.depth) ? q.x : Number.NaN;
    out[3 * i + 1] = q.y;
    out[3 * i + 2] = q.depth;
  }
  return out;
}

/**
 * One layer's segments sorted into depth slices, as runs: consecutive segments of a polyline that
 * fall in the same slice stay one subpath (fewer caps and joins to rasterise). Each slice is flat
 * [x, y, x, y, ..., NaN, x, y, ...], NaN starting a new run.
 */
function sliceLayer(layer: PanelLayer, projector: Projector, minStep: number): number[][] {
  const slices: number[][] = Array.from({ length: SLICES }, () => []);
  for (const line of layer.lines) {
    const p = projectAll(line.coords, projector);
    const n = p.length / 3;
    const edges = line.closed ? n : n - 1;
    let previous = -1; // slice of the previous segment, if it ended where this one starts
    // The last vertex written and the run's pending end: a vertex within minStep (half a pixel on a
    // canvas, 0 in an SVG) of the last one written is skipped (a dense level is drawn at screen
    // resolution), never a run's end.
    let lx = Number.NaN;
    let ly = Number.NaN;
    let pending = false;
    const flush = (slice: number[], x: number, y: number): void => {
      slice.push(x, y);
      lx = x;
      ly = y;
      pending = false;
    };
    for (let i = 0; i < edges; i++) {
      const j = i + 1 === n ? 0 : i + 1;
      if (!Number.isFinite(p[3 * i]) || !Number.isFinite(p[3 * j])) {
        if (pending && previous >= 0) flush(slices[previous], p[3 * i], p[3 * i + 1]);
        previous = -1;
        continue;
      } // behind the eye
      const k = sliceOf((p[3 * i + 2] + p[3 * j + 2]) / 2);
      const slice = slices[k];
      if (k !== previous) {
        if (pending && previous >= 0) flush(slices[previous], p[3 * i], p[3 * i + 1]);
        if (slice.length > 0) slice.push(NaN);
        flush(slice, p[3 * i], p[3 * i + 1]);
      }
      const x = p[3 * j];
      const y = p[3 * j + 1];
      if (Math.abs(x - lx) + Math.abs(y - ly) >= minStep) flush(slice, x, y);
      else pending = true;
      previous = k;
    }
    if (pending && previous >= 0) {
      const last = line.closed ? 0 : n - 1;
      flush(slices[previous], p[3 * last], p[3 * last + 1]);
    }
  }
  return slices;
}

/** The panel's label, top left. */
const LABEL: TextStyle = { fill: '#1d2330', size: 13, family: 'system-ui, sans-serif', italic: false, baseline: 'top' };

/**
 * Draws a panel of `width` x `height` (CSS pixels) on `surface`: its background, the depth slices
 * from the back, the axes triad and the label. A canvas surface skips vertices under half a pixel
 * apart; an SVG one (minStep 0) keeps every vertex.
 */
export function drawPanel(
  surface: Surface,
  content: PanelContent,
  projector: Projector,
  width: number,
  height: number,
): void {
  surface.path({ fill: content.background }, (p) => p.rect(0, 0, width, height), { class: 'background' });
  const layers = content.layers.map((layer) => sliceLayer(layer, projector, surface.minStep));
  const pointSlices: number[][] = Array.from({ length: SLICES }, () => []);
  if (content.points) {
    const p = projectAll(content.points.coords, projector);
    // A nudge forward keeps each point over the segments that meet at it.
    for (let i = 0; i < p.length / 3; i++)
      if (!Number.isNaN(p[3 * i])) pointSlices[sliceOf(p[3 * i + 2] + 0.02)].push(p[3 * i], p[3 * i + 1]);
  }

  for (let k = 0; k < SLICES; k++) {
    const depth = ((k + 0.5) / SLICES) * 2 - 1;
    content.layers.forEach((layer, i) => {
      if (layers[i][k].length > 0) drawSegments(surface, layer, layers[i][k], depth, content.background);
    });
    if (content.points && pointSlices[k].length > 0)
      drawPoints(surface, content.points, pointSlices[k], depth, content.background);
  }

  drawTriad(surface, projector, height);
  surface.text(8, 8, content.label, LABEL, { class: 'label' });
}

/** Traces runs [x, y, x, y, ..., NaN, x, y, ...]: each run one subpath. */
const traceRuns =
  (runs: number[]) =>
  (p: PathSink): void => {
    let start = true;
    for (let s = 0; s < runs.length; s += 2) {
      if (Number.isNaN(runs[s])) {
        start = true;
        s -= 1;
        continue;
      }
      if (start) p.moveTo(runs[s], runs[s + 1]);
      else p.lineTo(runs[s], runs[s + 1]);
      start = false;
    }
  };

function drawSegments(surface: Surface, layer: PanelLayer, runs: number[], depth: number, background: string): void {
  const style = layer.style;
  const width = cueWidth(style.width, depth);
  const paint = {
    stroke: style.color,
    width,
    opacity: cueAlpha(style.alpha, depth),
    dash: style.dash,
    cap: style.dash ? ('butt' as const) : ('round' as const),
    halo: style.halo ? { stroke: background, width: width + 3 } : undefined,
  };
  surface.path(paint, traceRuns(runs), layer.name ? { class: layer.name } : undefined);
}

function drawPoints(surface: Surface, style: PanelPoints, points: number[], depth: number, background: string): void {
  const radius = cueWidth(style.radius, depth);
  const paint = { fill: style.color, fillOpacity: cueAlpha(1, depth), stroke: background, width: 1.2 };
  surface.path(
    paint,
    (p) => {
      for (let s = 0; s < points.length; s += 2) {
        p.moveTo(points[s] + radius, points[s + 1]);
        p.arc(points[s], points[s + 1], radius, 0, 2 * Math.PI);
      }
    },
    { class: 'points' },
  );
}

const TRIAD_LABEL: Omit<TextStyle, 'fill'> = {
  size: 11,
  family: 'system-ui, sans-serif',
  italic: false,
  anchor: 'middle',
  baseline: 'middle',
};

/** The axes triad in the lower-left corner: rotation only, so it reads the same at any zoom. */
function drawTriad(surface: Surface, projector: Projector, height: number): void {
  const ox = 34,
    oy = height - 34,
    length = 24;
  const axes = AXES.map((axis) => ({ ...axis, view: apply(projector.rotation, axis.direction as Vec3) }));
  axes.sort((a, b) => a.view[2] - b.view[2]);
  surface.group({ class: 'triad' }, () => {
    for (const { label, view, color } of axes) {
      const x = ox + length * view[0],
        y = oy - length * view[1];
      const opacity = cueAlpha(1, view[2]);
      const line = { stroke: color, width: cueWidth(1.8, view[2]), opacity, cap: 'round' as const };
      surface.path(line, (p) => {
        p.moveTo(ox, oy);
        p.lineTo(x, y);
      });
      const at = [ox + (length + 8) * view[0], oy - (length + 8) * view[1]];
      surface.text(at[0], at[1], label, { ...TRIAD_LABEL, fill: color, opacity });
    }
  });
}
