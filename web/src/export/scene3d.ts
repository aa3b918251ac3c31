// The 3D view's panels as a standalone SVG and a PNG at 2x, drawn by the screen's own drawing code
// (space/render.ts through a Surface). Plain data in (the picture the 3D view makes from the
// state, and its drawing), text or a Blob out; no live canvas is read.

import { canvasSurface } from '../draw/canvas-surface';
import type { Surface } from '../draw/surface';
import { svgStringSurface } from '../draw/svg-surface';
import type { SpacePicture } from '../space';
import { canvasPng, pictureRoot, svgFile } from './picture-file';
import { PNG_SCALE } from './png';

/** How a picture is drawn: space-picture.ts's drawSpacePicture (loaded with the 3D view's code). */
export type DrawPicture = (surface: Surface, picture: SpacePicture) => void;

const CURVES: Record<SpacePicture['curve'], string> = { viviani: "Viviani's curve", baseball: 'The baseball seam' };

/** "Viviani's curve, 8 control points: the ternary 3-point scheme, levels 1, 2, 4". */
export function pictureTitle(p: SpacePicture): string {
  const scheme = p.mask ? p.schemeName : `the ${p.schemeName} scheme`;
  const levels = `level${p.levels.length > 1 ? 's' : ''} ${p.levels.join(', ')}`;
  return `${CURVES[p.curve]}, ${p.samples} control points: ${scheme}, ${levels}`;
}

/** The camera and the panels, in words: "Camera: yaw -37.5°, pitch 30°, zoom 1, orthographic projection. ..." */
export function pictureDesc(p: SpacePicture): string {
  const c = p.camera;
  const projection = c.projection === 'persp' ? 'perspective' : 'orthographic';
  const panels = p.panels
    .map((panel) =>
      panel.level === 0 ? `control polygon (${panel.count} points)` : `level ${panel.level} (${panel.count} points)`,
    )
    .join(', ');
  const refused = p.schemeError === null ? '' : ` Nothing refined: ${p.schemeError}.`;
  return (
    `Made with asub. Camera: yaw ${c.yaw}°, pitch ${c.pitch}°, zoom ${c.zoom}, ${projection} projection. ` +
    `Panels: ${panels}.${refused}`
  );
}

export function buildSvg3d(picture: SpacePicture, draw: DrawPicture): string {
  const surface = svgStringSurface();
  draw(surface, picture);
  const root = pictureRoot(picture.width, picture.height);
  return svgFile(root, pictureTitle(picture), pictureDesc(picture), surface.markup());
}

export function renderPng3d(picture: SpacePicture, draw: DrawPicture, scale = PNG_SCALE): Promise<Blob> {
  return canvasPng(picture.width, picture.height, scale, (ctx) => draw(canvasSurface(ctx), picture));
}
