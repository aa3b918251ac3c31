// What an edit of the 3D view's controls or point table asks for, as plain data: the next state
// to commit, or the reason it was refused. No DOM.

import { CAMERA_PRESETS, type CameraPreset, curveCamera } from '../state/space';
import type { ControlEvent } from './controls';
import { resetCamera } from './projection';
import { cameraOf, presetState, type SpaceViewState, withCamera } from './state';

export type Edit = { readonly next: SpaceViewState } | { readonly refused: string };

const FIELD_NAMES = {
  samples: 'Samples n',
  phase: 'Phase',
  r: 'Radius r',
  b: 'Seam constant b',
  points: 'Scheme points N',
  arity: 'Arity a',
};

/** The state a control asks for. */
export function controlEdit(state: SpaceViewState, event: ControlEvent): Edit {
  switch (event.kind) {
    case 'curve': {
      if (event.value !== 'viviani' && event.value !== 'baseball')
        return { refused: `Unknown curve “${event.value}”.` };
      // The new curve as its figure shows it: its own camera, the projection kept.
      const camera = resetCamera(cameraOf(state), curveCamera(event.value));
      return { next: { ...presetState(event.value, camera), context: state.context, exact: state.exact } };
    }
    case 'number': {
      const text = event.text.trim();
      const value = text === '' ? NaN : Number(text);
      if (!Number.isFinite(value)) {
        const kept = state[event.field];
        return { refused: `${FIELD_NAMES[event.field]}: “${text.slice(0, 40)}” is not a number; kept ${kept}.` };
      }
      const next = { ...state, [event.field]: value };
      // A new sampling replaces edited points: they belonged to the old one.
      const resamples =
        event.field === 'samples' || event.field === 'phase' || event.field === 'r' || event.field === 'b';
      return { next: resamples ? { ...next, controlPoints: null } : next };
    }
    case 'level': {
      const levels = event.on ? [...state.levels, event.level] : state.levels.filter((l) => l !== event.level);
      if (levels.length === 0) return { refused: 'Keep at least one level shown.' };
      return { next: { ...state, levels: [...new Set(levels)].sort((a, b) => a - b) } };
    }
    case 'projection':
      return { next: { ...state, projection: event.value === 'persp' ? 'persp' : 'ortho' } };
    case 'flag':
      return { next: { ...state, [event.field]: event.on } };
    case 'reset-camera':
      return { next: withCamera(state, resetCamera(cameraOf(state), curveCamera(state.curve))) };
    case 'camera': {
      const preset = CAMERA_PRESETS[event.value as CameraPreset];
      if (!preset) return { refused: `Unknown camera “${event.value.slice(0, 40)}”.` };
      return { next: withCamera(state, resetCamera(cameraOf(state), preset)) };
    }
    case 'resample':
      return { next: { ...state, controlPoints: null } };
  }
}

/** Largest coordinate the point table takes: the scene is sized for curves of radius about 1. */
export const MAX_COORDINATE = 1e6;

/** The state an edit of one coordinate of the control-point table asks for. */
export function pointEdit(
  state: SpaceViewState,
  control: Float64Array,
  index: number,
  axis: 0 | 1 | 2,
  text: string,
): Edit {
  const value = text.trim() === '' ? NaN : Number(text);
  const coords = Array.from(control);
  if (!Number.isFinite(value) || Math.abs(value) > MAX_COORDINATE) {
    const kept = coords[3 * index + axis];
    const what = Number.isFinite(value) ? `is beyond ±${MAX_COORDINATE.toExponential()}` : 'is not a usable number';
    return { refused: `Point ${index}, ${'xyz'[axis]}: “${text.trim().slice(0, 40)}” ${what}; kept ${kept}.` };
  }
  coords[3 * index + axis] = value;
  return { next: { ...state, controlPoints: coords } };
}
