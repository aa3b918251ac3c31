// The 3D view's own state and the app's 3D slice hold the same fields under two names for two
// (levels / levels3d, controlPoints / controlPoints3d): the one mapping between them.

import type { SpaceSlice } from '../state/space';
import { type AppState, drawnMask } from '../state/state';
import type { SpaceViewState } from './state';

/** The app's 3D slice of a view state (the scheme is the app's own). */
export function sliceOf(v: SpaceViewState): SpaceSlice {
  return {
    curve: v.curve,
    samples: v.samples,
    phase: v.phase,
    r: v.r,
    b: v.b,
    levels3d: v.levels,
    yaw: v.yaw,
    pitch: v.pitch,
    zoom: v.zoom,
    projection: v.projection,
    context: v.context,
    exact: v.exact,
    controlPoints3d: v.controlPoints,
  };
}

/** The view state of a 3D slice with the scheme (points N, arity a). */
export function viewStateOf(s: SpaceSlice, points: number, arity: number): SpaceViewState {
  return {
    curve: s.curve,
    samples: s.samples,
    phase: s.phase,
    r: s.r,
    b: s.b,
    points,
    arity,
    levels: s.levels3d,
    yaw: s.yaw,
    pitch: s.pitch,
    zoom: s.zoom,
    projection: s.projection,
    context: s.context,
    exact: s.exact,
    controlPoints: s.controlPoints3d,
  };
}

/** The app's state as the 3D view sees it: its 3D slice, the scheme, the drawn mask (if any). */
export function toSpaceState(s: AppState): SpaceViewState {
  return { ...viewStateOf(s, s.points, s.arity), mask: drawnMask(s) };
}
