// The refined levels of a drag, kept as a bitmap while only the control polygon moves under them.
// On a canvas without a GPU, stroking the levels (dashed and round-capped) is most of the main
// thread's work in a frame (3-4 ms for a 900 x 540 stage). While a point is dragged over millions
// of refined points the worker's new levels come every second or third frame; in the frames
// between, only the polygon moved, so the levels are copied from this bitmap instead of being
// stroked again. Used during a drag only: copied over the polygon, a level's antialiased pixels can
// differ from a direct drawing in the last bit of a colour channel, so the still picture is always
// drawn directly.

import { canvasSurface } from '../draw/canvas-surface';
import { drawScene, type Scene } from '../draw/plane';

/** The arrays a scene's levels are drawn from (not its control polygons), compared by identity. */
function levelParts(scene: Scene): readonly Float64Array[] {
  return [...scene.shapes.flatMap((levels) => levels.slice(1)), ...(scene.compare ?? [])];
}

const sameParts = (a: readonly Float64Array[], b: readonly Float64Array[]): boolean =>
  a.length === b.length && a.every((x, i) => x === b[i]);

/** Everything else the levels' pixels depend on. */
function levelKey(scene: Scene, width: number, height: number, dpr: number): string {
  const { view, closed, arity, levels, hide, counts, oldPoints } = scene;
  const parts = [width, height, dpr, view.k, view.x, view.y, closed, arity, levels, oldPoints];
  return `${parts.join('|')}|${JSON.stringify(hide)}|${counts?.map((c) => c.join(',')).join(';') ?? ''}`;
}

export class LevelsLayer {
  private bitmap: HTMLCanvasElement | null = null;
  /** What the bitmap shows. */
  private drawn: { key: string; parts: readonly Float64Array[] } | null = null;
  /** What the previous frame showed, and whether its levels were those of the frame before. */
  private last: { key: string; parts: readonly Float64Array[] } | null = null;
  private lastRepeated = false;

  /**
   * Draws `scene` on `ctx` (cleared, with the device-pixel transform `dpr` set): the control
   * polygons directly, the levels from the bitmap. Returns false, having drawn nothing, when the
   * levels changed since the previous frame and did not stay the same before it (every frame
   * brings new levels: copying them would only add work) or when the picture follows the polygon
   * (the Catmull-Rom comparison); the caller then draws the scene itself.
   */
  draw(ctx: CanvasRenderingContext2D, scene: Scene, dpr: number): boolean {
    if (scene.catmullRom) {
      this.last = null;
      return false;
    }
    const { width, height } = ctx.canvas;
    const now = { key: levelKey(scene, width, height, dpr), parts: levelParts(scene) };
    const repeated = this.last !== null && this.last.key === now.key && sameParts(this.last.parts, now.parts);
    const use = repeated || this.lastRepeated;
    this.last = now;
    this.lastRepeated = repeated;
    if (!use) return false;
    const drawn = this.drawn;
    if (!this.bitmap || !drawn || drawn.key !== now.key || !sameParts(drawn.parts, now.parts)) {
      const bitmap = this.bitmap ?? document.createElement('canvas');
      this.bitmap = bitmap;
      if (bitmap.width !== width || bitmap.height !== height) {
        bitmap.width = width;
        bitmap.height = height;
      }
      const b = bitmap.getContext('2d');
      if (!b) return false;
      b.setTransform(1, 0, 0, 1, 0, 0);
      b.clearRect(0, 0, width, height);
      b.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawScene(canvasSurface(b), { ...scene, hide: { ...scene.hide, poly: true } });
      this.drawn = now;
    }
    // The polygons first, as drawScene draws them: under the levels.
    if (!scene.hide.poly) drawScene(canvasSurface(ctx), { ...scene, levels: 0, compare: null });
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this.bitmap, 0, 0);
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    return true;
  }
}
