// The scaling view's plots as SVG and PNG files: the picture as drawn, with its own look inside.
import { expect, type Page, test } from '@playwright/test';
import { download, watchErrors } from './classroom.helpers';

/** Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian). */
const pngSize = (bytes: Buffer) => ({ width: bytes.readUInt32BE(16), height: bytes.readUInt32BE(20) });

/** Pixels of the PNG (drawn in the page) within 40 of `rgb` in each channel, and the pixels that are not white. */
async function pixels(
  page: Page,
  bytes: Buffer,
  rgb: [number, number, number],
): Promise<{ near: number; ink: number }> {
  return page.evaluate(
    async ({ b64, rgb }) => {
      // From the bytes, not a data: URL (the page's content security policy allows no fetch of one).
      const blob = new Blob([Uint8Array.from(atob(b64), (c) => c.charCodeAt(0))], { type: 'image/png' });
      const bitmap = await createImageBitmap(blob);
      const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
      const ctx = canvas.getContext('2d')!;
      ctx.drawImage(bitmap, 0, 0);
      const d = ctx.getImageData(0, 0, bitmap.width, bitmap.height).data;
      let near = 0;
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) {
        if (d[i] < 250 || d[i + 1] < 250 || d[i + 2] < 250) ink++;
        if (Math.abs(d[i] - rgb[0]) < 40 && Math.abs(d[i + 1] - rgb[1]) < 40 && Math.abs(d[i + 2] - rgb[2]) < 40)
          near++;
      }
      return { near, ink };
    },
    { b64: bytes.toString('base64'), rgb },
  );
}

test('the plot of φ as SVG and PNG: the curves as drawn, the look inside the file', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto('./?view=scaling&pts=3&a=3');
  const plot = page.locator('#view-scaling').getByTestId('scaling-plot');
  await expect(plot.locator('.panel-0 path.curve')).toHaveCount(1);
  const drawn = await plot.locator('.panel-0 path.curve').getAttribute('d');
  const svg = await download(page, 'export-svg');
  expect(svg.file.suggestedFilename()).toBe('ternary-3pt-phi.svg');
  expect(svg.text.startsWith('<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg"')).toBe(
    true,
  );
  expect(svg.text).toContain('<title>Scaling functions of the 3-point scheme for a = 3</title>');
  expect(svg.text).toMatch(/<desc>Made with asub\. [^<]*: support \[-2, 2\], level \d+\.<\/desc>/);
  // The rules the page's stylesheet held go with the file: no fill under the curve, the page's font.
  expect(svg.text).toContain('svg.scaling-plot path.curve { fill: none; stroke-width: 1.8; }');
  expect(svg.text).toContain('font-family: system-ui');
  // The same curve, vertex for vertex.
  expect(svg.text).toContain(`d="${drawn}"`);
  const size = await plot.evaluate((el) => ({
    width: Number(el.getAttribute('width')),
    height: Number(el.getAttribute('height')),
  }));
  const png = await download(page, 'export-png');
  expect(png.file.suggestedFilename()).toBe('ternary-3pt-phi.png');
  expect(pngSize(png.bytes)).toEqual({ width: 2 * size.width, height: 2 * size.height });
  // The curve's blue (#1d3f8f) is drawn, and so are the axes and labels; the ground is white.
  const { near, ink } = await pixels(page, png.bytes, [0x1d, 0x3f, 0x8f]);
  expect(near).toBeGreaterThan(500);
  expect(ink).toBeGreaterThan(near);
  expect(ink).toBeLessThan((4 * size.width * size.height) / 4);
  expect(errors).toEqual([]);
});

test('overlaid arities and derivatives name the file; the smoothness plot exports; Tables I/II offer none', async ({
  page,
}) => {
  const errors = watchErrors(page);
  await page.goto('./?view=scaling&pts=3&a=3&sa=3,5&deriv=1');
  const plot = page.locator('#view-scaling').getByTestId('scaling-plot');
  await expect(plot.locator('.panel-1 path.curve')).toHaveCount(2);
  const svg = await download(page, 'export-svg');
  expect(svg.file.suggestedFilename()).toBe('3pt-phi-a3-5-d1.svg');
  expect(svg.text).toContain('With φ′ (divided differences) below.');
  expect(svg.text.match(/<path class="curve"/g)?.length).toBe(4);

  await page.getByTestId('scaling-tab-smooth').click();
  await expect(page.getByTestId('smoothness-plot')).toBeVisible();
  const smooth = await download(page, 'export-svg');
  expect(smooth.file.suggestedFilename()).toBe('smoothness-against-arity.svg');
  expect(smooth.text).toContain('<title>Hölder and Sobolev exponents against the arity a, one line per N</title>');
  expect(smooth.text).toContain('svg.smooth-plot path.sobolev { stroke-dasharray: 5 4; stroke-width: 1.4; }');
  const png = await download(page, 'export-png');
  expect(pngSize(png.bytes)).toEqual({ width: 1280, height: 680 });

  await page.getByTestId('scaling-tab-mask').click();
  await expect(page.getByTestId('export-svg')).toBeHidden();
  await expect(page.getByTestId('export-png')).toBeHidden();
  await expect(page.getByTestId('export-mask-tex')).toBeVisible();
  expect(errors).toEqual([]);
});
