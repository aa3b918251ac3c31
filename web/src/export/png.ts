// A PNG of the 2D picture at 2x, drawn by the same code as the screen and the SVG
// (draw/picture.ts) on a fresh canvas.

import { canvasSurface } from '../draw/canvas-surface';
import { drawPicture } from '../draw/picture';
import { canvasPng } from './picture-file';
import { canvasScene, type Scene2d } from './scene2d';

export const PNG_SCALE = 2;

export function renderPng(scene: Scene2d, scale = PNG_SCALE): Promise<Blob> {
  return canvasPng(scene.width, scene.height, scale, (ctx) =>
    drawPicture(canvasSurface(ctx), canvasScene(scene), scene.fig3),
  );
}
