// Hand-written camera math for the 3D view: rotations as 3x3 matrices, orthographic and
// perspective projection, the view-to-screen transform, zoom and reset.
//
// Coordinates:
//   world  (x, y, z), z up, as in the paper's figures.
//   view   (u, v, w): u to the right of the screen, v up the screen, w out of the screen toward
//          the viewer, so a larger w is nearer. Right-handed: u x v = w.
//   screen (px, py) in CSS pixels, py down, as canvas and SVG want it.
//
// The camera is a turntable: yaw turns the world about its vertical z axis, pitch tilts the view
// about the screen's horizontal axis and is clamped to [-90, 90] degrees. Yaw and pitch mean what
// MATLAB's view(az, el) means (the paper's figures look like MATLAB output), and the clamp keeps the
// z axis from ever pointing down the screen: no gimbal flips while dragging.

export type Vec3 = readonly [number, number, number];

/** A 3x3 matrix, row-major: m[3 * row + col]. */
export type Mat3 = readonly number[];

export type ProjectionKind = 'ortho' | 'persp';

export interface Camera {
  /** Degrees; MATLAB azimuth. */
  readonly yaw: number;
  /** Degrees in [-90, 90]; MATLAB elevation. */
  readonly pitch: number;
  /** Multiplies the fitted scale; 1 fits the scene's bounding sphere in the viewport. */
  readonly zoom: number;
  readonly projection: ProjectionKind;
}

/** MATLAB's default view(3): the paper's figures were drawn with it, most likely. */
export const DEFAULT_CAMERA: Camera = { yaw: -37.5, pitch: 30, zoom: 1, projection: 'ortho' };

export const MIN_ZOOM = 0.2;
export const MAX_ZOOM = 20;
export const PITCH_LIMIT = 90;

/** Eye distance of the perspective camera, in scene radii from the centre. */
export const PERSPECTIVE_DISTANCE = 3.5;

/**
 * The divide makes a ball of radius R look R D / sqrt(D^2 - R^2) big; this factor shrinks the
 * perspective picture back so the bounding sphere fills the viewport as in orthographic view.
 */
export const PERSPECTIVE_FIT = Math.sqrt(PERSPECTIVE_DISTANCE ** 2 - 1) / PERSPECTIVE_DISTANCE;

const DEG = Math.PI / 180;

export const IDENTITY: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];

/** Rotation about the x axis by `angle` radians (counter-clockwise looking down the axis). */
export function rotationX(angle: number): Mat3 {
  const c = Math.cos(angle),
    s = Math.sin(angle);
  return [1, 0, 0, 0, c, -s, 0, s, c];
}

export function rotationY(angle: number): Mat3 {
  const c = Math.cos(angle),
    s = Math.sin(angle);
  return [c, 0, s, 0, 1, 0, -s, 0, c];
}

export function rotationZ(angle: number): Mat3 {
  const c = Math.cos(angle),
    s = Math.sin(angle);
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/** a * b: apply b first, then a. */
export function multiply(a: Mat3, b: Mat3): Mat3 {
  const m = new Array<number>(9);
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) {
      m[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
    }
  }
  return m;
}

export function transpose(m: Mat3): Mat3 {
  return [m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]];
}

export function apply(m: Mat3, p: Vec3): Vec3 {
  return [
    m[0] * p[0] + m[1] * p[1] + m[2] * p[2],
    m[3] * p[0] + m[4] * p[1] + m[5] * p[2],
    m[6] * p[0] + m[7] * p[1] + m[8] * p[2],
  ];
}

export function determinant(m: Mat3): number {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) + m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/** Largest entry of |m m^T - I|: zero for a rotation or reflection, up to rounding. */
export function orthonormalityError(m: Mat3): number {
  const p = multiply(m, transpose(m));
  let worst = 0;
  for (let i = 0; i < 9; i++) worst = Math.max(worst, Math.abs(p[i] - IDENTITY[i]));
  return worst;
}

/** World z up, viewer on the -y side: x -> u (right), z -> v (up), -y -> w (toward the viewer). */
const FRONT_VIEW: Mat3 = [1, 0, 0, 0, 0, 1, 0, -1, 0];

/** World-to-view rotation for a turntable camera: tilt(pitch) * front * spin(-yaw). */
export function viewRotation(yawDegrees: number, pitchDegrees: number): Mat3 {
  const pitch = clampPitch(pitchDegrees) * DEG;
  // Moving the viewer counter-clockwise by yaw is turning the world clockwise by it.
  return multiply(rotationX(pitch), multiply(FRONT_VIEW, rotationZ(-yawDegrees * DEG)));
}

export function clampPitch(pitch: number): number {
  return Math.max(-PITCH_LIMIT, Math.min(PITCH_LIMIT, pitch));
}

/** Yaw folded into (-180, 180], so dragging round and round never grows the URL. */
export function wrapYaw(yaw: number): number {
  if (yaw > -180 && yaw <= 180) return yaw; // no rounding for values already in range
  const y = ((((yaw + 180) % 360) + 360) % 360) - 180;
  return y === -180 ? 180 : y;
}

export function clampZoom(zoom: number): number {
  return Math.max(MIN_ZOOM, Math.min(MAX_ZOOM, zoom));
}

/** Zoom after a wheel event: exponential, so equal wheel steps feel equal at any zoom. */
export function zoomByWheel(zoom: number, deltaY: number): number {
  return clampZoom(zoom * Math.exp(-deltaY * 0.0015));
}

/** Turns the camera by a pointer drag of (dx, dy) CSS pixels, grabbing the front of the scene. */
export function orbit(camera: Camera, dx: number, dy: number, degreesPerPixel = 0.4): Camera {
  return {
    ...camera,
    yaw: wrapYaw(camera.yaw - dx * degreesPerPixel),
    pitch: clampPitch(camera.pitch + dy * degreesPerPixel),
  };
}

/**
 * The camera as the view keeps it and writes it into the link: angles to a hundredth of a degree,
 * zoom to four significant digits. A drag moves the angles by 0.4 degrees a pixel and the wheel
 * multiplies the zoom by exp(-dy / 667), so that unrounded a link read `yaw=-42.699999999999996`
 * and `zoom=1.2840254166877414`; a hundredth of a degree and a ten-thousandth of the zoom move no
 * point of a panel by a visible fraction of a pixel.
 */
export function tidyCamera(camera: Camera): Camera {
  const hundredths = (x: number) => Math.round(x * 100) / 100 || 0;
  return {
    ...camera,
    // Wrapped before it is rounded: wrapping a rounded yaw (9999.99) rounds again (279.9899999999998).
    yaw: wrapYaw(hundredths(wrapYaw(camera.yaw))),
    pitch: clampPitch(hundredths(camera.pitch)),
    zoom: clampZoom(Number(camera.zoom.toPrecision(4))),
  };
}

/** The reset button: the given default angles (the curve's own) at zoom 1, the chosen projection kept. */
export function resetCamera(camera: Camera, angles: { yaw: number; pitch: number } = DEFAULT_CAMERA): Camera {
  return { ...DEFAULT_CAMERA, ...angles, projection: camera.projection };
}

/**
 * Perspective divide. The eye sits at w = distance on the w axis, looking down -w; points at the
 * centre's depth (w = 0) keep their size, nearer points grow. Returns the factor that multiplies
 * (u, v), or NaN for points at or behind the eye (callers skip those).
 */
export function perspectiveFactor(w: number, distance: number): number {
  const gap = distance - w;
  return gap > 1e-9 ? distance / gap : NaN;
}

/** Maps the scene's bounding sphere into a viewport; made once per frame. */
export interface Viewport {
  readonly width: number;
  readonly height: number;
  /** Centre of the scene's bounding sphere, world coordinates. */
  readonly center: Vec3;
  /** Its radius; depth is reported in these units. */
  readonly radius: number;
}

export interface ProjectedPoint {
  readonly x: number;
  readonly y: number;
  /** View w over the scene radius: about -1 at the back of the bounding sphere, +1 at the front. */
  readonly depth: number;
}

/** A camera bound to a viewport: everything a renderer needs, with the matrix made once. */
export interface Projector {
  readonly rotation: Mat3;
  /** CSS pixels per world unit at the centre's depth (smaller in perspective: PERSPECTIVE_FIT). */
  readonly scale: number;
  project(p: Vec3): ProjectedPoint;
  /** World displacement that moves a point at `depth` by (dx, dy) pixels in the view plane. */
  unprojectDelta(dx: number, dy: number, depth: number): Vec3;
}

/**
 * What project() computes, as plain numbers for the wasm core's reduction (`Curve.reduce3d`, the
 * same operations in the same order): world -> view `rotation` about `center`, then pixels
 * `origin + scale f (u, -v)` with `f = eye / (eye - w)` (perspective) or 1 (`eye` 0), and depth
 * `w / radius`.
 */
export interface CameraMap {
  readonly rotation: Mat3;
  readonly center: Vec3;
  readonly radius: number;
  readonly scale: number;
  readonly origin: readonly [number, number];
  /** Eye distance for perspective, 0 for orthographic. */
  readonly eye: number;
}

/** Fraction of the half-viewport the bounding sphere fills at zoom 1: leaves a margin. */
const FIT = 0.88;

/** The numbers of a camera bound to a viewport (what makeProjector's project() uses). */
export function cameraMap(camera: Camera, viewport: Viewport): CameraMap {
  const persp = camera.projection === 'persp';
  const fit = persp ? FIT * PERSPECTIVE_FIT : FIT;
  return {
    rotation: viewRotation(camera.yaw, camera.pitch),
    center: viewport.center,
    radius: viewport.radius,
    scale: (clampZoom(camera.zoom) * fit * Math.min(viewport.width, viewport.height)) / (2 * viewport.radius),
    origin: [viewport.width / 2, viewport.height / 2],
    eye: persp ? PERSPECTIVE_DISTANCE * viewport.radius : 0,
  };
}

export function makeProjector(camera: Camera, viewport: Viewport): Projector {
  const map = cameraMap(camera, viewport);
  const { rotation, scale } = map;
  const persp = camera.projection === 'persp';
  const [cx, cy] = map.origin;
  const [ox, oy, oz] = viewport.center;
  const eye = map.eye;
  return {
    rotation,
    scale,
    project(p) {
      const [u, v, w] = apply(rotation, [p[0] - ox, p[1] - oy, p[2] - oz]);
      const f = persp ? perspectiveFactor(w, eye) : 1;
      return { x: cx + scale * f * u, y: cy - scale * f * v, depth: w / viewport.radius };
    },
    unprojectDelta(dx, dy, depth) {
      // Invert the divide at the point's own depth so the point follows the pointer exactly.
      const f = persp ? perspectiveFactor(depth * viewport.radius, eye) : 1;
      const k = Number.isFinite(f) ? scale * f : scale;
      return apply(transpose(rotation), [dx / k, -dy / k, 0]);
    },
  };
}
