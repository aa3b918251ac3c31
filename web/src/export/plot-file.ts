// A plot the page shows (an SVG carrying its own <style>, see ui/svg.ts svgStyle) as a standalone SVG
// file, and that file as a PNG: the same markup on screen, in the SVG and in the PNG.

import { SVG_NS } from '../ui/svg';
import { svgFile } from './picture-file';

/** What a plot's file holds: the plot's markup (an XMLSerializer's, `<svg ...>...</svg>`) and its words. */
export interface PlotMarkup {
  readonly markup: string;
  readonly title: string;
  readonly desc: string;
}

/**
 * The standalone SVG: an XML declaration, the plot's root with the SVG namespace, then `<title>` and
 * `<desc>` first inside it (where a viewer shows them), then the plot as drawn.
 */
export function plotSvgFile({ markup, title, desc }: PlotMarkup): string {
  const text = markup.trim();
  const open = /^<svg\b[^>]*>/.exec(text);
  if (!open || !text.endsWith('</svg>')) throw new Error('the plot is not an SVG picture');
  const root = open[0].includes('xmlns=') ? open[0] : open[0].replace('<svg', `<svg xmlns="${SVG_NS}"`);
  return svgFile(root, title, desc, text.slice(open[0].length, -'</svg>'.length));
}

/** The size an SVG file says it is (its root's width and height, in CSS pixels), or null. */
export function svgFileSize(svg: string): { width: number; height: number } | null {
  const root = /<svg\b[^>]*>/.exec(svg)?.[0] ?? '';
  const read = (name: string) => Number(new RegExp(`\\s${name}="([\\d.]+)"`).exec(root)?.[1]);
  const width = read('width');
  const height = read('height');
  return width > 0 && height > 0 ? { width, height } : null;
}
