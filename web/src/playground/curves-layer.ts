// The refined curves on the stage's canvas, drawn by draw/plane.ts, and the canvas's data
// attributes that tests and tools read (point counts per level, the points drawn, the world ->
// screen map).

import { drawnOldPoints } from '../core/schemes';
import { canvasSurface } from '../draw/canvas-surface';
import { drawScene, type Scene } from '../draw/plane';
import { type AppState, drawnArity, drawnMask } from '../state/state';
import { setAttr } from '../ui/dom';
import { LevelsLayer } from './levels-layer';
import { ProgressiveCanvas } from './progressive-canvas';
import { drawnCounts, type Picture } from './refiner';
import type { Stage } from './stage';
import { shownLevel } from './story';

/** Per stage, while a point is dragged: the levels' bitmap, for frames in which only the polygon moved. */
const dragLayers = new WeakMap<Stage, LevelsLayer>();
/** Per stage: the picture being drawn over several frames, if it is heavy. */
const progressive = new WeakMap<Stage, ProgressiveCanvas>();

/**
 * Set only by a browser test, before the page loads: every picture is drawn in one frame, so that
 * the test can compare it with the one drawn over several.
 */
const oneFrameForTest = (): boolean =>
  (globalThis as { __asubTestOneFramePictures?: boolean }).__asubTestOneFramePictures === true;

export function drawCurvesOn(stage: Stage, s: AppState, picture: Picture, dragging = false): void {
  // Made when a drag starts, forgotten (with its bitmap) when it ends.
  if (!dragging) dragLayers.delete(stage);
  else if (!dragLayers.has(stage)) dragLayers.set(stage, new LevelsLayer());
  const layer = dragLayers.get(stage) ?? null;
  const { canvas, view, width, height } = stage;
  const levels = s.levels;
  // A story shows the levels up to its step.
  const shown = s.story ? shownLevel(s.story) : levels;
  const counts = drawnCounts(s, picture.levelData);
  const dpr = canvas.width / width || 1;
  const ctx = canvas.getContext('2d');
  if (ctx) {
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, width, height);
    const scene: Scene = {
      width,
      height,
      view,
      closed: s.closed,
      arity: drawnArity(s),
      levels: shown,
      hide: s.hide,
      shapes: picture.levelData.map((levels) => levels.map((l) => l.coords)),
      counts: picture.levelData.map((levels) => levels.map((l) => l.count)),
      compare: picture.compare?.map((l) => l.coords) ?? null,
      catmullRom: s.compare.kind === 'catmull-rom' ? s.shapes : null,
      oldPoints: drawnOldPoints(drawnMask(s), shown, s.closed),
    };
    const copied = layer?.draw(ctx, scene, dpr) === true;
    let frames = progressive.get(stage);
    if (!frames) {
      frames = new ProgressiveCanvas(canvas, oneFrameForTest() ? Number.POSITIVE_INFINITY : undefined);
      progressive.set(stage, frames);
    }
    if (dragging) {
      // A drag's frame draws its picture whole: the next frame brings another one.
      frames.cancel();
      if (!copied) drawScene(canvasSurface(ctx), scene);
    } else frames.draw(ctx, (surface) => drawScene(surface, scene));
    // Whether this frame's levels came from the drag's bitmap (tests compare such a frame).
    setAttr(canvas, 'data-levels-copied', String(copied));
  }
  // Written only where they change, like every other attribute a frame of a drag could rewrite.
  setAttr(canvas, 'data-point-count', String(counts[levels]));
  // What reached the page of the chosen level: every point, or the screen's share from the worker.
  const drawn = picture.levelData.reduce((n, l) => n + ((l[levels]?.coords.length ?? 0) >> 1), 0);
  setAttr(canvas, 'data-drawn-points', String(drawn));
  // The world -> screen map, for tests and tools: screen = (x + k wx, y - k wy).
  setAttr(stage.svgNode, 'data-view', `${view.k},${view.x},${view.y}`);
  setAttr(canvas, 'data-level-counts', counts.join(','));
  setAttr(canvas, 'data-level', String(levels));
}
