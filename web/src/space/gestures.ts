// Pointer and keyboard gestures on a 3D panel: a drag turns the camera, a drag that starts on a
// control point moves it in the view plane, the wheel and a pinch zoom, arrow keys turn.

import { curveCamera } from '../state/space';
import { clampZoom, orbit, type Projector, resetCamera, zoomByWheel } from './projection';
import { cameraOf, type SpaceViewState, withCamera } from './state';

/** Pixels within which a press grabs a control point instead of turning the camera. */
const GRAB_RADIUS = 9;

/**
 * A drag's angles unrounded and what the view kept of them: the view keeps hundredths of a degree
 * (tidyCamera), and a slow drag's sub-pixel moves taken from the kept angles each rounded to none
 * (100 moves of 0.01 px turned the camera by 0 degrees, not 0.4).
 */
interface Turned {
  readonly exact: { readonly yaw: number; readonly pitch: number };
  readonly kept: { readonly yaw: number; readonly pitch: number };
}

type Gesture =
  | { kind: 'orbit'; id: number; x: number; y: number; turned?: Turned }
  | {
      kind: 'point';
      id: number;
      index: number;
      x0: number;
      y0: number;
      start: readonly number[];
      depth: number;
      projector: Projector;
    }
  | { kind: 'pinch'; distance: number; zoom: number };

/** What a gesture needs of the view. */
export interface GestureHost {
  state(): SpaceViewState;
  control(): Float64Array;
  projector(canvas: HTMLCanvasElement): Projector;
  /** A change of the document (a moved point, a reset camera). */
  commit(next: SpaceViewState): void;
  /** A change of the camera only: redraw, no re-refinement. */
  commitCamera(next: SpaceViewState): void;
  /** A control point is being dragged (true) or was let go (false). */
  dragging(on: boolean): void;
}

/** The control point nearest to (x, y) on screen within GRAB_RADIUS; on a tie the one in front. */
function grab(projector: Projector, control: Float64Array, x: number, y: number): { index: number; depth: number } {
  let best = -1;
  let bestDistance = GRAB_RADIUS;
  let depth = 0;
  for (let i = 0; i < control.length / 3; i++) {
    const q = projector.project([control[3 * i], control[3 * i + 1], control[3 * i + 2]]);
    const d = Math.hypot(q.x - x, q.y - y);
    // Prefer the nearest on screen; on a tie (Viviani's double point) the one in front.
    if (d < bestDistance || (best >= 0 && d === bestDistance && q.depth > depth)) {
      best = i;
      bestDistance = d;
      depth = q.depth;
    }
  }
  return { index: best, depth };
}

const TURNS: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, -1],
  ArrowDown: [0, 1],
};

/** Arrow keys turn (Shift: faster), + and − zoom, 0 resets the camera. */
function onKey(e: KeyboardEvent, host: GestureHost): void {
  const state = host.state();
  const step = e.shiftKey ? 15 : 5;
  if (e.key in TURNS) {
    const [dx, dy] = TURNS[e.key];
    host.commitCamera(withCamera(state, orbit(cameraOf(state), dx * step, dy * step, 1)));
  } else if (e.key === '+' || e.key === '=') host.commitCamera({ ...state, zoom: clampZoom(state.zoom * 1.25) });
  else if (e.key === '-' || e.key === '_') host.commitCamera({ ...state, zoom: clampZoom(state.zoom / 1.25) });
  else if (e.key === '0') host.commit(withCamera(state, resetCamera(cameraOf(state), curveCamera(state.curve))));
  else return;
  e.preventDefault();
}

/** Carries a gesture on as pointer `id` moves to `at` (`spread`: the two fingers' distance). */
function move(
  gesture: Gesture,
  id: number,
  at: { x: number; y: number },
  spread: number | null,
  host: GestureHost,
): Gesture {
  const state = host.state();
  if (gesture.kind === 'pinch' && spread !== null) {
    host.commitCamera({ ...state, zoom: clampZoom((gesture.zoom * spread) / gesture.distance) });
  } else if (gesture.kind === 'orbit' && id === gesture.id) {
    const t = gesture.turned;
    const held = t !== undefined && t.kept.yaw === state.yaw && t.kept.pitch === state.pitch;
    const from = held ? { ...cameraOf(state), ...t.exact } : cameraOf(state);
    const { yaw, pitch } = orbit(from, at.x - gesture.x, at.y - gesture.y);
    host.commitCamera(withCamera(state, { ...from, yaw, pitch }));
    const kept = host.state();
    return {
      ...gesture,
      x: at.x,
      y: at.y,
      turned: { exact: { yaw, pitch }, kept: { yaw: kept.yaw, pitch: kept.pitch } },
    };
  } else if (gesture.kind === 'point' && id === gesture.id) {
    const delta = gesture.projector.unprojectDelta(at.x - gesture.x0, at.y - gesture.y0, gesture.depth);
    const coords = [...gesture.start];
    for (let k = 0; k < 3; k++) coords[3 * gesture.index + k] += delta[k];
    host.commit({ ...state, controlPoints: coords });
  }
  return gesture;
}

export function attachGestures(canvas: HTMLCanvasElement, host: GestureHost): void {
  const pointers = new Map<number, { x: number; y: number }>();
  let gesture: Gesture | null = null;
  const local = (e: PointerEvent | WheelEvent): { x: number; y: number } => {
    const box = canvas.getBoundingClientRect();
    return { x: e.clientX - box.left, y: e.clientY - box.top };
  };
  const spread = (): number => {
    const [a, b] = [...pointers.values()];
    return Math.hypot(a.x - b.x, a.y - b.y);
  };

  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 && e.pointerType === 'mouse') return;
    canvas.focus();
    try {
      canvas.setPointerCapture(e.pointerId);
    } catch {
      // Not an active pointer (a synthetic event): the drag still works while over the canvas.
    }
    const at = local(e);
    pointers.set(e.pointerId, at);
    if (pointers.size === 2) {
      gesture = { kind: 'pinch', distance: Math.max(1, spread()), zoom: host.state().zoom };
      host.dragging(false);
      return;
    }
    const projector = host.projector(canvas);
    const control = host.control();
    const { index, depth } = grab(projector, control, at.x, at.y);
    if (index >= 0) host.dragging(true);
    gesture =
      index >= 0
        ? { kind: 'point', id: e.pointerId, index, x0: at.x, y0: at.y, start: Array.from(control), depth, projector }
        : { kind: 'orbit', id: e.pointerId, x: at.x, y: at.y };
    e.preventDefault();
  });

  canvas.addEventListener('pointermove', (e) => {
    if (!pointers.has(e.pointerId) || gesture === null) return;
    const at = local(e);
    pointers.set(e.pointerId, at);
    gesture = move(gesture, e.pointerId, at, pointers.size === 2 ? spread() : null, host);
  });

  const end = (e: PointerEvent): void => {
    pointers.delete(e.pointerId);
    if (canvas.hasPointerCapture(e.pointerId)) canvas.releasePointerCapture(e.pointerId);
    if (gesture?.kind === 'point' && e.pointerId === gesture.id) host.dragging(false);
    if (pointers.size === 0) gesture = null;
    else if (gesture?.kind === 'pinch') {
      // One finger left: carry on turning with it.
      const [[id, at]] = [...pointers];
      gesture = { kind: 'orbit', id, x: at.x, y: at.y };
    }
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  // The wheel's zoom unrounded, and what the view kept of it: the view keeps four digits (tidyCamera),
  // and a trackpad's small steps taken from the kept zoom each rounded to a whole last digit or to none
  // (40 steps of deltaY 0.3 from 15 gave 14.6, not 14.73; steps of 0.1 did not move it).
  let wheel = { exact: Number.NaN, kept: Number.NaN };
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const state = host.state();
      const zoom = zoomByWheel(state.zoom === wheel.kept ? wheel.exact : state.zoom, e.deltaY);
      host.commitCamera({ ...state, zoom });
      wheel = { exact: zoom, kept: host.state().zoom };
    },
    { passive: false },
  );
  canvas.addEventListener('keydown', (e) => onKey(e, host));
}
