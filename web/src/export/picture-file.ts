// What every picture file shares: a standalone SVG's frame (the XML declaration, the root, its title
// and desc first inside it, where viewers show them) and a PNG drawn on a fresh canvas at a scale.

import { xmlEscape } from '../draw/svg-surface';

/** The root of a picture drawn on a surface: its size in CSS pixels, and round joins and caps. */
export function pictureRoot(width: number, height: number): string {
  return (
    `<svg xmlns="http://www.w3.org/2000/svg" width="${width}" height="${height}" viewBox="0 0 ${width} ${height}" ` +
    'stroke-linejoin="round" stroke-linecap="round">'
  );
}

/** A standalone SVG file: `root` (an opening `<svg ...>` tag), the title and desc, `content`, the end. */
export function svgFile(root: string, title: string, desc: string, content: string): string {
  return [
    '<?xml version="1.0" encoding="UTF-8"?>',
    root,
    `<title>${xmlEscape(title)}</title>`,
    `<desc>${xmlEscape(desc)}</desc>`,
    content,
    '</svg>',
    '',
  ].join('\n');
}

/**
 * A PNG of `width` x `height` CSS pixels at `scale` device pixels each: `draw` paints on a fresh
 * canvas in CSS pixels (the scale already applied).
 */
export async function canvasPng(
  width: number,
  height: number,
  scale: number,
  draw: (ctx: CanvasRenderingContext2D) => void | Promise<void>,
): Promise<Blob> {
  const canvas = document.createElement('canvas');
  canvas.width = Math.round(width * scale);
  canvas.height = Math.round(height * scale);
  const ctx = canvas.getContext('2d');
  if (!ctx) throw new Error('this browser cannot draw on a canvas');
  ctx.setTransform(scale, 0, 0, scale, 0, 0);
  await draw(ctx);
  return new Promise((resolve, reject) => {
    canvas.toBlob((b) => (b ? resolve(b) : reject(new Error('the PNG could not be made'))), 'image/png');
  });
}
