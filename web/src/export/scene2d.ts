// What the 2D view shows, as plain data: enough to draw the same picture into an SVG or a PNG.

import type { Fig3Overlay } from '../draw/fig3';
import { viewForBox } from '../draw/fit';
import type { Scene } from '../draw/plane';
import type { ViewBox } from '../state/plane';

export { viewForBox };
export type Box = ViewBox;

/**
 * The canvas renderer's scene, with the world box in place of the screen transform, plus what
 * only the exports draw (the Fig. 3 construction, titles).
 */
export interface Scene2d extends Omit<Scene, 'view'> {
  /** The world rectangle [x0, y0, x1, y1] shown, fitted and centred as the playground does. */
  readonly viewBox: Box;
  /** The Fig. 3 overlay (ternary 3-point only), or null. */
  readonly fig3: Fig3Overlay | null;
  /** "ternary 3-point" (the core's name), "your mask (a = 2)". */
  readonly schemeName: string;
  /** "The ternary 3-point scheme, level 4", "Your mask (a = 2), level 3". */
  readonly title: string;
}

/** The drawing's scene for the same picture. */
export function canvasScene(s: Scene2d): Scene {
  return { ...s, view: viewForBox(s.width, s.height, s.viewBox) };
}

/** Refined points at level L over all shapes (what the SVG's level-L path holds). */
export function finestCount(s: Scene2d): number {
  let n = 0;
  for (const sh of s.shapes) n += (sh[s.levels]?.length ?? 0) >> 1;
  return n;
}
