// An SVG file as a PNG: the browser draws the file (as an <img> would) on a canvas `scale` times its
// size, over a white ground (a figure's PNG without one shows the viewer's checkerboard).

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
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(size.width * scale);
    canvas.height = Math.round(size.height * scale);
    const ctx = canvas.getContext('2d');
    if (!ctx) throw new Error('this browser cannot draw on a canvas');
    ctx.fillStyle = '#ffffff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(image, 0, 0, canvas.width, canvas.height);
    return await new Promise<Blob>((resolve, reject) => {
      canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png');
    });
  } finally {
    URL.revokeObjectURL(url);
  }
}
