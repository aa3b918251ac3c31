// The 3D view's face to the page: the handle a mounted view gives, its options, and the scheme
// factory it uses by default (the wasm core's drawing scheme).

import type { RefineService } from '../core/refine-client';
import { drawingSchemeOf, drawnOldPoints, schemeOf } from '../core/schemes';
import { maskName } from '../state/mask-name';
import type { SchemeFactory } from './geometry';
import type { SpaceViewState } from './state';

export interface SpaceViewHandle {
  update(state: SpaceViewState): void;
  /** Shows messages in the view's notice (e.g. why the page refused a change). */
  notify(messages: readonly string[]): void;
  /**
   * Shown (true) or hidden (false) inside a page with other views: a hidden view gives up the
   * test ids other views also use (`refined-curve`, `notice`) so that each stays unique.
   */
  setActive(active: boolean): void;
  destroy(): void;
}

export interface SpaceViewOptions {
  /** Defaults to the wasm core's Scheme. */
  readonly makeScheme?: SchemeFactory;
  /** Messages to show at mount, e.g. URL parameters that were ignored. */
  readonly notices?: readonly string[];
  /** The worker for panels too large for the page (default the page's shared one; null: none). */
  readonly client?: RefineService | null;
  /** Whether the view starts shown (default true). */
  readonly active?: boolean;
  /**
   * Put first in the controls' top row: the app's Undo and Redo buttons (the standalone page keeps
   * no history, and has none).
   */
  readonly tools?: HTMLElement;
  /**
   * Told when a drag of a control point starts (true) and ends (false): the app makes the whole
   * drag one undo step, however long it pauses.
   */
  readonly onPointDrag?: (dragging: boolean) => void;
}

export const wasmSchemeFactory: SchemeFactory = (points, arity, mask = null) => {
  // The core's cache owns the scheme: nothing to free here.
  const scheme = drawingSchemeOf(points, arity, mask);
  return {
    name: mask ? maskName(mask) : schemeOf(points, arity).name(),
    refine: (coords, levels) => scheme.refine(coords, 3, levels, true),
    dispose: () => undefined,
    // Closed, as the 3D curves are: any level tells whether the scheme keeps its points.
    interpolatory: drawnOldPoints(mask, 1, true) !== null,
  };
};
