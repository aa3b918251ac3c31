// An SVG file as a PNG: the browser draws the file (as an <img> would) on a canvas `scale` times its
// size, over a white ground (a figure's PNG without one shows the viewer's checkerboard).

import { canvasPng } from './picture-file';
import { svgFileSize } from './plot-file';

/** Draws `svg` (a standalone SVG file's text) at `scale` times its size; rejects with the reason. */
export async function svgToPng(svg: string, scale: number): Promise<Blob> {
  const size = svgFileSize(svg);
  if (!size) throw new Error('the picture has no size');
  const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
  try {
    const image = new Image();
    image.src = url;
    await image.decode().catch(() => {
      throw new Error('the browser could not draw the SVG');
    });
    return await canvasPng(size.width, size.height, scale, (ctx) => {
      ctx.fillStyle = '#ffffff';
      ctx.fillRect(0, 0, size.width, size.height);
      ctx.drawImage(image, 0, 0, size.width, size.height);
    });
  } finally {
    URL.revokeObjectURL(url);
  }
}
