// The application state: plain data, always valid, composed of one slice per feature (each in its
// own file of this folder, with its defaults and limits). Everything here lives in the URL
// (app/url-state.ts composes each feature's codec).

import { type ClassroomSlice, DEFAULT_CLASSROOM } from './classroom';
import { DEFAULT_MASK_SCHEME, type MaskSchemeSlice } from './mask-scheme';
import { DEFAULT_PLANE, type PlaneSlice } from './plane';
import { DEFAULT_SCALING, type ScalingSlice } from './scaling';
import { DEFAULT_SCHEME, type SchemeSlice } from './scheme';
import { DEFAULT_SPACE, type SpaceSlice } from './space';

export * from './classroom';
export * from './mask-scheme';
export * from './plane';
export * from './scaling';
export * from './scheme';
export * from './space';

export type AppState = SchemeSlice & PlaneSlice & SpaceSlice & ScalingSlice & ClassroomSlice & MaskSchemeSlice;

export const DEFAULT_STATE: AppState = {
  ...DEFAULT_SCHEME,
  ...DEFAULT_PLANE,
  ...DEFAULT_SPACE,
  ...DEFAULT_SCALING,
  ...DEFAULT_CLASSROOM,
  ...DEFAULT_MASK_SCHEME,
};

/**
 * The part of the state that undo/redo covers (the document): everything but the view, the view
 * box, the 3D camera, the scaling view's settings (the typed mask is the document's, with its
 * parameter's value and range) and the classroom's.
 */
export const DOC_KEYS = [
  'points',
  'arity',
  'levels',
  'closed',
  'shapes',
  'hide',
  'compare',
  'fig3',
  'curve',
  'samples',
  'phase',
  'r',
  'b',
  'levels3d',
  'controlPoints3d',
  'source',
  'paramValue',
  'paramRange',
  'userMask',
] as const satisfies readonly (keyof AppState)[];
export type DocKey = (typeof DOC_KEYS)[number];

/** Whether two states have the same document (fields compared by identity). */
export function sameDoc(a: AppState, b: AppState): boolean {
  return DOC_KEYS.every((k) => a[k] === b[k]);
}

/** `current` with the document of `snap`: what undo and redo restore. */
export function restoreDoc(current: AppState, snap: AppState): AppState {
  const out: Record<string, unknown> = { ...current };
  for (const k of DOC_KEYS) out[k] = snap[k];
  return out as unknown as AppState;
}
