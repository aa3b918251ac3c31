// A standalone SVG of the 2D picture, drawn by the same code as the screen and the PNG
// (draw/picture.ts) on an SVG surface. No decimation: the level-L path has exactly the refined
// vertex count (each path says so in data-point-count).

import { drawPicture } from '../draw/picture';
import { svgStringSurface } from '../draw/svg-surface';
import { formatCount } from '../ui/format';
import { pictureRoot, svgFile } from './picture-file';
import { canvasScene, finestCount, type Scene2d } from './scene2d';

/** Above this many refined points the SVG gets large (tens of MB); the caller may warn. */
export const SVG_WARN_POINTS = 200_000;

/**
 * Above this many refined points an SVG export is refused: its text is written in one task, and a 3D
 * picture of 4,000,000 points made a 108 MB file and held the tab for 2.9 s in Chromium here (560,000
 * points: 15 MB, 0.5 s). The PNG draws the same picture at screen resolution.
 */
export const SVG_MAX_POINTS = 2_000_000;

/** Why an SVG of `count` refined points is not made, or null when it is. */
export function svgRefusal(count: number): string | null {
  if (count <= SVG_MAX_POINTS) return null;
  return (
    `the SVG would hold ${formatCount(count)} points, more than the ${formatCount(SVG_MAX_POINTS)} an SVG ` +
    'export takes (a file of over 50 MB, written while the page waits): the PNG draws the same picture, and ' +
    "Points CSV holds the finest level's points; or show fewer levels"
  );
}

/** What to say of an SVG of `count` refined points that was made: that it is large, or nothing. */
export function svgSizeNote(count: number): string | null {
  if (count <= SVG_WARN_POINTS) return null;
  return `The SVG holds all ${formatCount(count)} points: it is large and may open slowly. The PNG is lighter.`;
}

export function buildSvg(scene: Scene2d): string {
  const surface = svgStringSurface();
  drawPicture(surface, canvasScene(scene), scene.fig3);
  const desc =
    `Made with asub. World box ${scene.viewBox.join(', ')}; ${finestCount(scene)} points at level ` +
    `${scene.levels}.`;
  return svgFile(pictureRoot(scene.width, scene.height), scene.title, desc, surface.markup());
}
