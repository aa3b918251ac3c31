// The 3D view's panels as one picture, for the SVG and PNG exports: plain data made from the
// state (the panels' levels refined in full here, the worker's reduced ones not wanted), laid out
// as on screen, and drawn on any Surface by the screen's own drawPanel.

import type { Surface } from '../draw/surface';
import type { AppState } from '../state/state';
import type { CurveKind } from './curves';
import { computeGeometry, type SchemeFactory, type SpaceGeometry } from './geometry';
import { BACKGROUND, pageData, panelContent, panelLabel, viewportOf } from './panels';
import { type Camera, makeProjector, type Viewport } from './projection';
import { drawPanel, type PanelContent } from './render';
import { contextWireframes } from './scene';
import { toSpaceState } from './slice';
import { cameraOf, curveSpec, type SpaceViewState, sanitizeState } from './state';
import { wasmSchemeFactory } from './view-handle';

/** Where a level's panel is in the picture, in CSS pixels (its canvas's place and size on screen). */
export interface PanelFrame {
  readonly level: number;
  readonly x: number;
  readonly y: number;
  readonly width: number;
  readonly height: number;
}

export interface PicturePanel {
  readonly level: number;
  readonly frame: PanelFrame;
  readonly content: PanelContent;
  /** The panel's viewport (the camera's fit to it), as on screen. */
  readonly viewport: Viewport;
  /** Points of the polygon it draws: the control points (level 0), the level's, or 0 (not refined). */
  readonly count: number;
}

export interface SpacePicture {
  readonly width: number;
  readonly height: number;
  readonly camera: Camera;
  readonly panels: readonly PicturePanel[];
  readonly curve: CurveKind;
  readonly samples: number;
  readonly levels: readonly number[];
  /** "ternary 3-point", "your mask (a = 2)". */
  readonly schemeName: string;
  readonly mask: boolean;
  /** Why nothing was refined (the panels then show the control polygon only), or null. */
  readonly schemeError: string | null;
  /** Refined points over all panels (what makes an SVG large). */
  readonly points: number;
}

/** The screen's panels when it has none to measure: two columns of 320 px, 8 px apart. */
const PANEL = 320;
const GAP = 8;

export function defaultFrames(levels: readonly number[]): PanelFrame[] {
  return [0, ...levels].map((level, i) => ({
    level,
    x: (i % 2) * (PANEL + GAP),
    y: Math.floor(i / 2) * (PANEL + GAP),
    width: PANEL,
    height: PANEL,
  }));
}

/** The page's geometry with every shown level within the budget refined here (the worker's too). */
function fullGeometry(state: SpaceViewState, makeScheme: SchemeFactory): SpaceGeometry {
  const g = computeGeometry(state, makeScheme);
  if (g.large.length === 0 || g.schemeError !== null) return g;
  const refined = new Map(g.refined);
  const scheme = makeScheme(state.points, state.arity, state.mask ?? null);
  try {
    for (const level of g.large) refined.set(level, scheme.refine(g.control, level));
  } finally {
    scheme.dispose();
  }
  return { ...g, refined, large: [] };
}

/**
 * The picture of `state`'s panels (level 0, then each shown level) at `frames` (one per panel, in
 * order; otherwise {@link defaultFrames}).
 */
export function spacePicture(
  state: SpaceViewState,
  frames: readonly PanelFrame[] | null,
  makeScheme: SchemeFactory = wasmSchemeFactory,
): SpacePicture {
  const wanted = [0, ...state.levels];
  const fits = frames !== null && frames.length === wanted.length && frames.every((f, i) => f.level === wanted[i]);
  const at = fits ? frames : defaultFrames(state.levels);
  const g = fullGeometry(state, makeScheme);
  const data = pageData(g);
  const options = { context: state.context ? contextWireframes(curveSpec(state)) : null, exact: state.exact };
  const panels = at.map((frame, i) => ({
    level: frame.level,
    frame,
    content: panelContent(frame.level, panelLabel(i, frame, g, data), g, options, data),
    viewport: viewportOf(frame, curveSpec(state)),
    count: data(frame.level)?.count ?? 0,
  }));
  return {
    width: Math.max(1, ...at.map((f) => Math.round(f.x + f.width))),
    height: Math.max(1, ...at.map((f) => Math.round(f.y + f.height))),
    camera: cameraOf(state),
    panels,
    curve: state.curve,
    samples: state.samples,
    levels: state.levels,
    schemeName: g.schemeName,
    mask: !!state.mask,
    schemeError: g.schemeError,
    points: panels.reduce((n, p) => n + (p.level > 0 ? p.count : 0), 0),
  };
}

/** The picture of the app's 3D view, checked as the view checks what it is given. */
export function spacePictureOf(
  s: AppState,
  frames: readonly PanelFrame[] | null,
  makeScheme: SchemeFactory = wasmSchemeFactory,
): SpacePicture {
  return spacePicture(sanitizeState(toSpaceState(s)).state, frames, makeScheme);
}

/** Draws the picture: white, then each panel as a group in its frame (`data-level`, `data-point-count`). */
export function drawSpacePicture(surface: Surface, picture: SpacePicture): void {
  surface.path({ fill: BACKGROUND }, (p) => p.rect(0, 0, picture.width, picture.height), { class: 'background' });
  for (const panel of picture.panels) {
    const { width, height } = panel.frame;
    const tag = { class: 'panel', data: { level: panel.level, 'point-count': panel.count }, frame: panel.frame };
    surface.group(tag, () =>
      drawPanel(surface, panel.content, makeProjector(picture.camera, panel.viewport), width, height),
    );
  }
}
