// The 3D view's panels, as Figs. 5 and 6 (a)-(d): the control polygon, then each shown level over
// it, every panel through the same camera. What each panel holds and how it is drawn.

import { canvasSurface } from '../draw/canvas-surface';
import { boundingRadius, type CurveSpec } from './curves';
import type { SpaceGeometry } from './geometry';
import { type Camera, makeProjector, type Projector, type Viewport } from './projection';
import { drawPanel, type PanelContent, type PanelLayer } from './render';
import type { Polyline } from './scene';

export interface Panel {
  readonly figure: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  /** 0 for the control polygon. */
  readonly level: number;
}

export const BACKGROUND = '#ffffff';
const PANEL_LETTERS = 'abcdefgh';

/** What the panels draw besides the geometry. */
export interface PanelOptions {
  readonly context: readonly Polyline[] | null;
  readonly exact: boolean;
}

/** Makes one panel per level (0 first), keeping the current ones when the levels did not change. */
export function ensurePanels(
  panels: readonly Panel[],
  levels: readonly number[],
  host: HTMLElement,
  attach: (canvas: HTMLCanvasElement) => void,
): Panel[] {
  const wanted = [0, ...levels];
  if (panels.length === wanted.length && panels.every((p, i) => p.level === wanted[i])) return [...panels];
  for (const p of panels) p.figure.remove();
  return wanted.map((level) => {
    const figure = document.createElement('figure');
    figure.className = 'space-panel';
    const canvas = document.createElement('canvas');
    canvas.tabIndex = 0;
    canvas.dataset.level = String(level);
    attach(canvas);
    figure.append(canvas);
    host.append(figure);
    return { figure, canvas, level };
  });
}

/** A panel's refined polygon: every point (refined on the page) or, from the worker, the ones its screen shows. */
export interface PanelPoints {
  /** Flat x, y, z. */
  readonly coords: Float64Array;
  /** Points of the full level. */
  readonly count: number;
}

/** The polygons of the panels, by level (level 0: the control polygon; levels not refined: none). */
export type PanelData = (level: number) => PanelPoints | undefined;

/** The levels refined on the page, as panel data. */
export const pageData =
  (g: SpaceGeometry): PanelData =>
  (level) => {
    const coords = g.refined.get(level);
    return coords ? { coords, count: coords.length / 3 } : undefined;
  };

export function panelLabel(
  index: number,
  p: Pick<Panel, 'level'>,
  g: SpaceGeometry,
  data: PanelData = pageData(g),
): string {
  const letter = PANEL_LETTERS[index] ?? '?';
  if (p.level === 0) return `(${letter}) control polygon, ${g.control.length / 3} points`;
  const refined = data(p.level);
  return refined
    ? `(${letter}) level ${p.level}, ${refined.count} points`
    : `(${letter}) level ${p.level}: not refined`;
}

/** The projector of a canvas: the camera fitted to the curve's bounding sphere. */
/**
 * The CSS size of each panel canvas, read once per frame (before anything is written to the page):
 * reading it after a write would make the browser lay the page out again, at every read.
 */
export class PanelSizes {
  private readonly sizes = new WeakMap<HTMLCanvasElement, { width: number; height: number }>();

  /** Reads the sizes of `canvases` now. */
  measure(canvases: readonly HTMLCanvasElement[]): void {
    for (const canvas of canvases) {
      const width = canvas.clientWidth || 320;
      this.sizes.set(canvas, { width, height: canvas.clientHeight || width });
    }
  }

  /** The last size read, or undefined if never (without reading it). */
  known(canvas: HTMLCanvasElement): { width: number; height: number } | undefined {
    return this.sizes.get(canvas);
  }

  /** The last size read (read now if never). */
  of(canvas: HTMLCanvasElement): { width: number; height: number } {
    if (!this.sizes.has(canvas)) this.measure([canvas]);
    return this.sizes.get(canvas) as { width: number; height: number };
  }
}

/** The viewport of a canvas of `size`: its CSS size and the curve's bounding sphere. */
export function viewportOf(size: { width: number; height: number }, curve: CurveSpec): Viewport {
  return { width: size.width, height: size.height, center: [0, 0, 0], radius: boundingRadius(curve) };
}

export function projectorFor(size: { width: number; height: number }, camera: Camera, curve: CurveSpec): Projector {
  return makeProjector(camera, viewportOf(size, curve));
}

/** What the panel of `level` draws: the layers back to front in each depth slice, the points. */
export function panelContent(
  level: number,
  label: string,
  g: SpaceGeometry,
  o: PanelOptions,
  data: PanelData,
): PanelContent {
  const layers: PanelLayer[] = [];
  if (o.context)
    layers.push({ name: 'context', lines: o.context, style: { color: '#8d96aa', width: 0.75, alpha: 0.32 } });
  if (o.exact) {
    layers.push({
      name: 'exact',
      lines: [{ coords: g.exact, closed: true }],
      style: { color: '#e0892f', width: 1.3, alpha: 0.85 },
    });
  }
  const control = { coords: g.control, closed: true };
  if (level === 0)
    layers.push({ name: 'control', lines: [control], style: { color: '#1d2330', width: 1.7, alpha: 1, halo: true } });
  else {
    layers.push({ name: 'control', lines: [control], style: { color: '#7b8090', width: 1, alpha: 0.9, dash: [5, 4] } });
    const refined = data(level);
    if (refined) {
      const style = { color: '#2a5bd7', width: 1.9, alpha: 1, halo: true };
      layers.push({ name: 'refined', lines: [{ coords: refined.coords, closed: true }], style });
    }
  }
  return { layers, points: { coords: g.control, color: '#1d2330', radius: 3.2 }, label, background: BACKGROUND };
}

/** Draws the panels `which` (default all) of `panels` at the canvas's own size (times the device pixel ratio). */
export function drawPanels(
  panels: readonly Panel[],
  g: SpaceGeometry,
  o: PanelOptions,
  projector: (canvas: HTMLCanvasElement) => Projector,
  sizes: PanelSizes,
  data: PanelData = pageData(g),
  which: readonly Panel[] = panels,
): void {
  const ratio = window.devicePixelRatio || 1;
  which.forEach((p) => {
    const i = panels.indexOf(p);
    const { width, height } = sizes.of(p.canvas);
    if (p.canvas.width !== Math.round(width * ratio) || p.canvas.height !== Math.round(height * ratio)) {
      p.canvas.width = Math.round(width * ratio);
      p.canvas.height = Math.round(height * ratio);
    }
    const ctx = p.canvas.getContext('2d');
    if (!ctx) return;
    ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
    const content = panelContent(p.level, panelLabel(i, p, g, data), g, o, data);
    ctx.save();
    drawPanel(canvasSurface(ctx), content, projector(p.canvas), width, height);
    ctx.restore();
  });
}
