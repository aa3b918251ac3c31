// The scaling view's plots as files: the standalone SVG around a plot's markup, its size, its name.

import { describe, expect, it } from 'vitest';
import { plotFileStem } from '../../src/export/names';
import { plotSvgFile, svgFileSize } from '../../src/export/plot-file';
import { SVG_MAX_POINTS, svgRefusal } from '../../src/export/svg';

// What XMLSerializer gives for a plot made in the page (namespace on the root, a <style> inside).
const markup =
  '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 640 300" width="640" height="300" class="scaling-plot" ' +
  'role="img" aria-label="a &gt; b"><style>svg.scaling-plot path.curve { fill: none; }</style>' +
  '<path class="curve" d="M0,1L2,3"/></svg>';

describe('a plot as a standalone SVG file', () => {
  it('puts the XML declaration first, then the root, its title and desc, then the plot as drawn', () => {
    const file = plotSvgFile({ markup, title: 'Scaling <functions> & more', desc: 'Made with asub. "quoted"' });
    const lines = file.split('\n');
    expect(lines[0]).toBe('<?xml version="1.0" encoding="UTF-8"?>');
    expect(lines[1]).toBe(markup.slice(0, markup.indexOf('>', markup.indexOf('aria-label')) + 1));
    expect(lines[2]).toBe('<title>Scaling &lt;functions&gt; &amp; more</title>');
    expect(lines[3]).toBe('<desc>Made with asub. &quot;quoted&quot;</desc>');
    expect(file).toContain(
      '<style>svg.scaling-plot path.curve { fill: none; }</style><path class="curve" d="M0,1L2,3"/>',
    );
    expect(file.trimEnd().endsWith('</svg>')).toBe(true);
  });

  it('adds the SVG namespace when the markup has none, and refuses what is no SVG', () => {
    const bare = '<svg width="10" height="20"><path d="M0,0"/></svg>';
    expect(plotSvgFile({ markup: bare, title: 't', desc: 'd' })).toContain(
      '<svg xmlns="http://www.w3.org/2000/svg" width="10" height="20">',
    );
    expect(() => plotSvgFile({ markup: '<div>no</div>', title: 't', desc: 'd' })).toThrow('not an SVG');
  });

  it('reads the size from the root only', () => {
    expect(svgFileSize(plotSvgFile({ markup, title: 't', desc: 'd' }))).toEqual({ width: 640, height: 300 });
    expect(svgFileSize('<svg viewBox="0 0 1 1"><rect width="5" height="5"/></svg>')).toBeNull();
    expect(svgFileSize('<svg width="0" height="3"></svg>')).toBeNull();
  });
});

describe('plot file names', () => {
  const phi = (arities: number[]) => ({ kind: 'phi' as const, arities });
  it('name the scheme, the arities overlaid and the derivative panels', () => {
    expect(plotFileStem(phi([3]), 3, 0, null)).toBe('ternary-3pt-phi');
    expect(plotFileStem(phi([2]), 4, 2, null)).toBe('binary-4pt-phi-d2');
    expect(plotFileStem(phi([2, 3, 4]), 3, 1, null)).toBe('3pt-phi-a2-3-4-d1');
    expect(plotFileStem({ kind: 'smoothness', arities: [] }, 5, 2, null)).toBe('smoothness-against-arity');
  });

  it('name a drawn mask by its arity and parameter, not the family', () => {
    const m = { arity: 2, first: null, coefficients: ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], value: '1/16' };
    expect(plotFileStem(phi([2]), 3, 0, m)).toBe('mask-a2-w1_16-phi');
  });
});

describe('the largest SVG export', () => {
  it('is refused above SVG_MAX_POINTS, saying what to do instead', () => {
    expect(svgRefusal(SVG_MAX_POINTS)).toBeNull();
    const why = svgRefusal(SVG_MAX_POINTS + 1);
    expect(why).toContain('the SVG would hold 2,000,001 points, more than the 2,000,000 an SVG export takes');
    expect(why).toContain('the PNG draws the same picture');
  });
});
