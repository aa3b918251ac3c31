import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  apply,
  type Camera,
  clampPitch,
  clampZoom,
  DEFAULT_CAMERA,
  determinant,
  IDENTITY,
  MAX_ZOOM,
  type Mat3,
  MIN_ZOOM,
  makeProjector,
  multiply,
  orbit,
  orthonormalityError,
  PERSPECTIVE_DISTANCE,
  PERSPECTIVE_FIT,
  perspectiveFactor,
  resetCamera,
  rotationX,
  rotationY,
  rotationZ,
  tidyCamera,
  transpose,
  type Vec3,
  viewRotation,
  wrapYaw,
  zoomByWheel,
} from '../../src/space/projection';

const close = (a: readonly number[], b: readonly number[], eps = 1e-12): void => {
  expect(a.length).toBe(b.length);
  for (let i = 0; i < a.length; i++) expect(a[i]).toBeCloseTo(b[i], -Math.log10(eps));
};
const angle = fc.double({ min: -10, max: 10, noNaN: true });
const degrees = fc.double({ min: -720, max: 720, noNaN: true });

describe('rotations', () => {
  it('are orthonormal with determinant 1', () => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        for (const m of [
          rotationX(a),
          rotationY(b),
          rotationZ(c),
          multiply(rotationX(a), multiply(rotationY(b), rotationZ(c))),
        ]) {
          expect(orthonormalityError(m)).toBeLessThan(1e-14);
          expect(determinant(m)).toBeCloseTo(1, 13);
        }
      }),
    );
  });

  it('view rotations are orthonormal and right-handed for any yaw and pitch', () => {
    fc.assert(
      fc.property(degrees, degrees, (yaw, pitch) => {
        const m = viewRotation(yaw, pitch);
        expect(orthonormalityError(m)).toBeLessThan(1e-14);
        expect(determinant(m)).toBeCloseTo(1, 13);
      }),
    );
  });

  it('compose: turning by a then by b is turning by a + b about the same axis', () => {
    fc.assert(
      fc.property(angle, angle, (a, b) => {
        close(multiply(rotationZ(a), rotationZ(b)), rotationZ(a + b), 1e-12);
        close(multiply(rotationX(a), rotationX(b)), rotationX(a + b), 1e-12);
      }),
    );
  });

  it('compose in the right order: (A B) p = A (B p), and not commutative in general', () => {
    const a = rotationX(0.7),
      b = rotationZ(-1.1);
    const p: Vec3 = [0.3, -2, 5];
    close(apply(multiply(a, b), p), apply(a, apply(b, p)));
    expect(orthonormalityError(multiply(a, b))).toBeLessThan(1e-15);
    const ab = multiply(a, b),
      ba = multiply(b, a);
    expect(Math.max(...ab.map((x, i) => Math.abs(x - ba[i])))).toBeGreaterThan(0.1);
  });

  it('the transpose is the inverse', () => {
    const m = viewRotation(33, -12);
    close(multiply(m, transpose(m)), IDENTITY);
  });

  it('turns the x axis to the y axis by a quarter turn about z', () => {
    close(apply(rotationZ(Math.PI / 2), [1, 0, 0]), [0, 1, 0]);
    close(apply(rotationX(Math.PI / 2), [0, 1, 0]), [0, 0, 1]);
    close(apply(rotationY(Math.PI / 2), [0, 0, 1]), [1, 0, 0]);
  });
});

describe('the turntable camera (MATLAB view(az, el) conventions)', () => {
  const view = (yaw: number, pitch: number, p: Vec3): Vec3 => apply(viewRotation(yaw, pitch), p);

  it('view(0, 0) looks from -y: x right, z up, -y toward the viewer', () => {
    close(view(0, 0, [1, 0, 0]), [1, 0, 0]);
    close(view(0, 0, [0, 0, 1]), [0, 1, 0]);
    close(view(0, 0, [0, -1, 0]), [0, 0, 1]);
  });

  it('view(0, 90) looks down: x right, y up the screen', () => {
    close(view(0, 90, [1, 0, 0]), [1, 0, 0]);
    close(view(0, 90, [0, 1, 0]), [0, 1, 0]);
    close(view(0, 90, [0, 0, 1]), [0, 0, 1]);
  });

  it('view(90, 0) looks from +x: y right', () => {
    close(view(90, 0, [0, 1, 0]), [1, 0, 0]);
    close(view(90, 0, [1, 0, 0]), [0, 0, 1]);
  });

  it('keeps the z axis pointing up the screen (no flip) for any drag', () => {
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.integer({ min: -400, max: 400 }), fc.integer({ min: -400, max: 400 })), { maxLength: 20 }),
        (drags) => {
          let camera: Camera = DEFAULT_CAMERA;
          for (const [dx, dy] of drags) camera = orbit(camera, dx, dy);
          expect(Math.abs(camera.pitch)).toBeLessThanOrEqual(90);
          expect(camera.yaw).toBeGreaterThan(-180);
          expect(camera.yaw).toBeLessThanOrEqual(180);
          expect(apply(viewRotation(camera.yaw, camera.pitch), [0, 0, 1])[1]).toBeGreaterThanOrEqual(-1e-12);
        },
      ),
    );
  });

  it('clamps pitch and wraps yaw', () => {
    expect(clampPitch(120)).toBe(90);
    expect(clampPitch(-95)).toBe(-90);
    expect(wrapYaw(190)).toBeCloseTo(-170, 12);
    expect(wrapYaw(-180)).toBe(180);
    expect(wrapYaw(720 + 45)).toBeCloseTo(45, 12);
  });

  it('dragging right turns the front of the scene to the right', () => {
    const before = makeProjector(
      { ...DEFAULT_CAMERA, yaw: 0, pitch: 0 },
      { width: 200, height: 200, center: [0, 0, 0], radius: 1 },
    );
    const after = makeProjector(orbit({ ...DEFAULT_CAMERA, yaw: 0, pitch: 0 }, 10, 0), {
      width: 200,
      height: 200,
      center: [0, 0, 0],
      radius: 1,
    });
    const front: Vec3 = [0, -1, 0];
    expect(after.project(front).x).toBeGreaterThan(before.project(front).x);
  });

  it('reset restores the default angles and zoom and keeps the projection', () => {
    expect(resetCamera({ yaw: 12, pitch: -40, zoom: 3, projection: 'persp' })).toEqual({
      ...DEFAULT_CAMERA,
      projection: 'persp',
    });
  });

  it('keeps the camera to a hundredth of a degree and four digits of zoom, within its limits', () => {
    const dragged = orbit(orbit(DEFAULT_CAMERA, 13, -7), 3, 1);
    expect(String(dragged.yaw)).toBe('-43.900000000000006'); // what a link held before
    const tidy = tidyCamera({ ...dragged, zoom: zoomByWheel(1, -167) });
    expect(tidy).toEqual({ yaw: -43.9, pitch: 27.6, zoom: 1.285, projection: 'ortho' });
    expect(tidyCamera({ ...DEFAULT_CAMERA, yaw: 180.004, pitch: -0.001, zoom: MAX_ZOOM * 1.00001 })).toEqual({
      ...DEFAULT_CAMERA,
      yaw: 180,
      pitch: 0,
      zoom: MAX_ZOOM,
    });
    expect(Object.is(tidyCamera({ ...DEFAULT_CAMERA, pitch: -0.001 }).pitch, 0)).toBe(true);
    fc.assert(
      fc.property(fc.double({ min: -1e4, max: 1e4, noNaN: true }), fc.double({ min: 1e-3, max: 1e3 }), (a, z) => {
        const t = tidyCamera({ ...DEFAULT_CAMERA, yaw: a, pitch: a, zoom: z });
        expect(tidyCamera(t)).toEqual(t);
        expect(String(t.yaw).length).toBeLessThanOrEqual(7);
        expect(t.zoom).toBe(clampZoom(t.zoom));
      }),
      { numRuns: 2000 },
    );
  });

  it('zooms exponentially within limits', () => {
    expect(zoomByWheel(1, -100)).toBeGreaterThan(1);
    expect(zoomByWheel(1, 100)).toBeLessThan(1);
    expect(zoomByWheel(zoomByWheel(1, 100), -100)).toBeCloseTo(1, 12);
    expect(zoomByWheel(MAX_ZOOM, -1e5)).toBe(MAX_ZOOM);
    expect(zoomByWheel(MIN_ZOOM, 1e5)).toBe(MIN_ZOOM);
  });
});

describe('projection to the screen', () => {
  const viewport = { width: 400, height: 300, center: [0, 0, 0] as Vec3, radius: 2 };
  const front: Camera = { yaw: 0, pitch: 0, zoom: 1, projection: 'ortho' };

  it('puts the centre in the middle of the viewport at depth 0', () => {
    const q = makeProjector(DEFAULT_CAMERA, viewport).project([0, 0, 0]);
    expect(q.x).toBeCloseTo(200, 12);
    expect(q.y).toBeCloseTo(150, 12);
    expect(q.depth).toBeCloseTo(0, 12);
  });

  it('orthographic: known points land where expected, screen y pointing down', () => {
    const pr = makeProjector(front, viewport);
    const s = pr.scale;
    expect(s).toBeCloseTo((0.88 * 300) / (2 * 2), 12); // the bounding sphere fits the shorter side
    const right = pr.project([1, 0, 0]),
      up = pr.project([0, 0, 1]),
      near = pr.project([0, -2, 0]);
    expect([right.x, right.y]).toEqual([200 + s, 150]);
    expect(up.x).toBeCloseTo(200, 12);
    expect(up.y).toBeCloseTo(150 - s, 12);
    expect(near.depth).toBeCloseTo(1, 12); // front of the bounding sphere
    expect(pr.project([0, 2, 0]).depth).toBeCloseTo(-1, 12);
    // Orthographic: depth does not change the screen position.
    expect(pr.project([1, -2, 0]).x).toBeCloseTo(right.x, 12);
  });

  it('zoom scales about the centre', () => {
    const a = makeProjector(front, viewport).project([1, 0, 1]);
    const b = makeProjector({ ...front, zoom: 2 }, viewport).project([1, 0, 1]);
    expect(b.x - 200).toBeCloseTo(2 * (a.x - 200), 12);
    expect(b.y - 150).toBeCloseTo(2 * (a.y - 150), 12);
  });

  it('perspective divide: nearer points grow, the centre plane keeps its size', () => {
    const eye = PERSPECTIVE_DISTANCE;
    expect(perspectiveFactor(0, eye)).toBe(1);
    expect(perspectiveFactor(1, eye)).toBeCloseTo(eye / (eye - 1), 14);
    expect(perspectiveFactor(-1, eye)).toBeCloseTo(eye / (eye + 1), 14);
    expect(perspectiveFactor(eye, eye)).toBeNaN();
    expect(perspectiveFactor(eye + 1, eye)).toBeNaN();

    const ortho = makeProjector(front, viewport),
      persp = makeProjector({ ...front, projection: 'persp' }, viewport);
    const s = persp.scale;
    expect(s).toBeCloseTo(ortho.scale * PERSPECTIVE_FIT, 12);
    // In the plane through the centre (y = 0) the divide is 1.
    expect(persp.project([1, 0, 0]).x - 200).toBeCloseTo(s, 12);
    // (1, -1, 0): view w = 1 (half the radius 2, toward the eye at 3.5 * 2 = 7).
    const near = persp.project([1, -1, 0]);
    expect(near.x - 200).toBeCloseTo((s * 1 * 7) / (7 - 1), 12);
    const far = persp.project([1, 1, 0]);
    expect(far.x - 200).toBeCloseTo((s * 1 * 7) / (7 + 1), 12);
    expect(near.depth).toBeCloseTo(0.5, 12);
  });

  it('perspective: the bounding sphere silhouette fills the same circle as in orthographic view', () => {
    const persp = makeProjector({ ...front, projection: 'persp' }, viewport);
    const eye = PERSPECTIVE_DISTANCE * 2;
    // The silhouette touches the sphere where the line of sight is tangent: w = R^2 / eye.
    const w = 4 / eye,
      u = Math.sqrt(4 - w * w);
    const q = persp.project([u, -w, 0]); // view (u, 0, w): world y = -w
    expect(q.x - 200).toBeCloseTo(makeProjector(front, viewport).scale * 2, 9);
  });

  it('un-projects a screen drag into a view-plane move that lands under the pointer', () => {
    fc.assert(
      fc.property(
        degrees,
        fc.double({ min: -90, max: 90, noNaN: true }),
        fc.constantFrom<'ortho' | 'persp'>('ortho', 'persp'),
        (yaw, pitch, projection) => {
          const pr = makeProjector({ yaw, pitch, zoom: 1.5, projection }, viewport);
          const p: Vec3 = [0.4, -0.3, 0.8];
          const q = pr.project(p);
          const d = pr.unprojectDelta(12, -7, q.depth);
          const moved = pr.project([p[0] + d[0], p[1] + d[1], p[2] + d[2]]);
          expect(moved.x).toBeCloseTo(q.x + 12, 9);
          expect(moved.y).toBeCloseTo(q.y - 7, 9);
          expect(moved.depth).toBeCloseTo(q.depth, 12); // stays in the view plane
        },
      ),
    );
  });

  it('has matrices that are plain arrays (no hidden state)', () => {
    const m: Mat3 = viewRotation(10, 20);
    expect(Array.isArray(m)).toBe(true);
    expect(m).toHaveLength(9);
  });
});
