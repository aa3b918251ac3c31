// From the app state to the plain data the exporters take. The scheme is passed in (the wasm core's
// Scheme in the page, anything with the same refine in tests), so this stays free of the DOM.

import { flatten, pushLevels } from '../core/levels';
import { fig3Overlay, fig3Points } from '../draw/fig3';
import { drawnBounds, fitBox } from '../draw/fit';
import { sampleControlPoints } from '../space';
import { comparisonProblem } from '../state/budget';
import { type AppState, drawnArity, drawnMask, type MaskAtValue, refinable, type Shape } from '../state/state';
import type { PointSet } from './points';
import type { Scene2d } from './scene2d';
import { schemePhrase, titleCase } from './subject';

/** The part of the core's Scheme the exports use. */
export interface RefiningScheme {
  refine(coords: Float64Array, dim: number, levels: number, closed: boolean): Float64Array;
  name(): string;
  /** Which points of level `level` are old (the Scene's `oldPoints`); absent: the family's, 0. */
  oldPoints?(level: number, closed: boolean): number | null;
}

export type SchemeSource = (points: number, arity: number) => RefiningScheme;
/** The typed mask as a scheme (when the state draws it, `src=mask`). */
export type MaskSource = (mask: MaskAtValue) => RefiningScheme;

/**
 * What the state draws: the mask when it draws one (and a maker is given), else the family's scheme;
 * with its words for a sentence ("the ternary 3-point scheme", "your mask (a = 2)").
 */
function drawnScheme(
  s: AppState,
  schemeOf: SchemeSource,
  maskOf: MaskSource | null,
): { scheme: RefiningScheme; phrase: string } {
  const mask = drawnMask(s);
  const scheme = mask && maskOf ? maskOf(mask) : schemeOf(s.points, s.arity);
  return { scheme, phrase: schemePhrase(scheme.name(), !!(mask && maskOf)) };
}

/** Levels 0..L of each shape, made as the playground makes them ({@link pushLevels}). */
export function refineShapes(
  shapes: readonly Shape[],
  scheme: RefiningScheme,
  levels: number,
  closed: boolean,
): Float64Array[][] {
  return shapes.map((shape) => {
    const out = [flatten(shape)];
    if (refinable(shape.length, closed)) pushLevels(scheme, out, 2, levels, closed);
    return out;
  });
}

/** What the picture draws, for fitting an export that has no view box of its own. */
function drawnForExport(s: AppState, shapes: Float64Array[][], compare: Float64Array[] | null) {
  const overlay = fig3Overlay(s, s.shapes, s.fig3);
  return {
    shapes,
    levels: s.levels,
    hiddenLevels: s.hide.levels,
    compare,
    extra: [...s.shapes.flat(), ...(overlay ? fig3Points(overlay) : [])],
  };
}

export function scene2dFromState(
  s: AppState,
  size: { width: number; height: number },
  schemeOf: SchemeSource,
  maskOf: MaskSource | null = null,
): Scene2d {
  const { scheme, phrase } = drawnScheme(s, schemeOf, maskOf);
  const shapes = refineShapes(s.shapes, scheme, s.levels, s.closed);
  let compare: Float64Array[] | null = null;
  // Left out as the picture leaves it out (over the budget), not refused: the export is what is shown.
  const fits = comparisonProblem(s) === null;
  if (s.compare.kind === 'scheme' && fits) {
    const other = schemeOf(s.compare.points, s.compare.arity);
    compare = refineShapes(s.shapes, other, s.levels, s.closed)
      .map((x) => x[s.levels])
      .filter((x): x is Float64Array => !!x);
  }
  if (s.compare.kind === 'mask' && s.userMask && maskOf && fits) {
    compare = refineShapes(s.shapes, maskOf({ ...s.userMask, value: s.paramValue }), s.levels, s.closed)
      .map((x) => x[s.levels])
      .filter((x): x is Float64Array => !!x);
  }
  return {
    width: Math.max(1, Math.round(size.width)),
    height: Math.max(1, Math.round(size.height)),
    viewBox: s.viewBox ?? fitBox(drawnBounds(drawnForExport(s, shapes, compare))),
    closed: s.closed,
    arity: maskOf ? drawnArity(s) : s.arity,
    levels: s.levels,
    hide: s.hide,
    shapes,
    compare,
    catmullRom: s.compare.kind === 'catmull-rom' ? s.shapes : null,
    oldPoints: scheme.oldPoints ? scheme.oldPoints(s.levels, s.closed) : 0,
    fig3: fig3Overlay(s, s.shapes, s.fig3),
    schemeName: scheme.name(),
    title: `${titleCase(phrase)}, level ${s.levels}`,
  };
}

/** The 2D points at the chosen level, one entry per shape (unrefinable shapes as they are). */
export function points2d(scene: Scene2d): PointSet {
  return { dim: 2, shapes: scene.shapes.map((sh) => sh[scene.levels] ?? sh[0]) };
}

/** The 3D control polygon of the state: edited points, or n samples of the chosen curve. */
export function controlPoints3d(s: AppState): Float64Array {
  if (s.controlPoints3d) return Float64Array.from(s.controlPoints3d);
  return sampleControlPoints({ kind: s.curve, r: s.r, b: s.b }, s.samples, (s.phase * Math.PI) / 180);
}

export interface Curve3d {
  /** The finest shown level. */
  readonly level: number;
  /** Flat x,y,z of the closed refined polygon. */
  readonly coords: Float64Array;
  readonly schemeName: string;
  /** "the ternary 3-point scheme", "your mask (a = 2)": for a header. */
  readonly phrase: string;
}

/** The 3D view's finest panel: the closed control polygon refined max(L) times. */
export function curve3dFromState(s: AppState, schemeOf: SchemeSource, maskOf: MaskSource | null = null): Curve3d {
  const level = Math.max(...s.levels3d);
  const { scheme, phrase } = drawnScheme(s, schemeOf, maskOf);
  return { level, coords: scheme.refine(controlPoints3d(s), 3, level, true), schemeName: scheme.name(), phrase };
}
