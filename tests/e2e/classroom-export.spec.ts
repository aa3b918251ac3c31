// Exports: each button downloads a file, named after the scheme, whose content is right.
import { expect, test } from '@playwright/test';
import { download, open2d, watchErrors } from './classroom.helpers';

const FIG4_L4 = 'pts=3&a=3&lv=4&closed=1';

test('SVG: standalone, parses, and the level-4 path has the refined vertex count', async ({ page }) => {
  const errors = watchErrors(page);
  await open2d(page, FIG4_L4);
  const { file, text } = await download(page, 'export-svg');
  expect(file.suggestedFilename()).toBe('ternary-3pt-L4.svg');
  const info = await page.evaluate((src) => {
    const doc = new DOMParser().parseFromString(src, 'image/svg+xml');
    const count = (d: string | null): number => ((d ?? '').match(/-?\d+(\.\d+)?(e-?\d+)?/g) ?? []).length / 2;
    const level = (l: number) => doc.querySelector(`path[data-level="${l}"]`);
    return {
      error: doc.querySelector('parsererror')?.textContent ?? null,
      root: doc.documentElement.nodeName,
      ns: doc.documentElement.namespaceURI,
      l4: count(level(4)?.getAttribute('d') ?? null),
      l4attr: level(4)?.getAttribute('data-point-count'),
      l0: count(level(0)?.getAttribute('d') ?? null),
      levels: [...doc.querySelectorAll('path[data-level]')].map((p) => p.getAttribute('data-level')),
      handles: doc.querySelectorAll('.control-points circle').length,
      styled: level(4)?.getAttribute('stroke'),
    };
  }, text);
  expect(info.error).toBeNull();
  expect(info.root).toBe('svg');
  expect(info.ns).toBe('http://www.w3.org/2000/svg');
  expect(info.l4).toBe(1620);
  expect(info.l4attr).toBe('1620');
  expect(info.l0).toBe(20);
  expect(info.levels).toEqual(['0', '1', '2', '3', '4']);
  expect(info.handles).toBe(20);
  expect(info.styled).toMatch(/^#/);
  expect(errors).toEqual([]);
});

test('SVG follows the hidden layers like the screen', async ({ page }) => {
  await open2d(page, `${FIG4_L4}&hide=poly,1,2,3`);
  const { text } = await download(page, 'export-svg');
  const levels = await page.evaluate((src) => {
    const doc = new DOMParser().parseFromString(src, 'image/svg+xml');
    return [...doc.querySelectorAll('path[data-level]')].map((p) => p.getAttribute('data-level'));
  }, text);
  expect(levels).toEqual(['4']);
});

test('PNG at 2x the picture on screen', async ({ page }) => {
  await open2d(page, FIG4_L4);
  const stage = (await page.locator('#view-2d .stage').boundingBox())!;
  const { file, bytes } = await download(page, 'export-png');
  expect(file.suggestedFilename()).toBe('ternary-3pt-L4.png');
  expect(bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  const width = bytes.readUInt32BE(16);
  const height = bytes.readUInt32BE(20);
  expect(width).toBe(Math.round(Math.round(stage.width) * 2));
  expect(height).toBe(Math.round(Math.round(stage.height) * 2));
});

test('points CSV: a header and one row per refined point; JSON the same points', async ({ page }) => {
  await open2d(page, FIG4_L4);
  const csv = await download(page, 'export-csv');
  expect(csv.file.suggestedFilename()).toBe('ternary-3pt-L4.csv');
  const rows = csv.text.trim().split('\n');
  expect(rows[0]).toBe('shape,index,x,y');
  expect(rows.length - 1).toBe(1620);
  expect(rows.slice(1).every((r) => /^\d+,\d+,-?[\d.e+-]+,-?[\d.e+-]+$/.test(r))).toBe(true);
  // Interpolatory: the first refined point of the cross is its first control point.
  expect(rows[1]).toBe('0,0,-1,3');
  const json = await download(page, 'export-json');
  expect(json.file.suggestedFilename()).toBe('ternary-3pt-L4.json');
  const j = JSON.parse(json.text);
  expect(j.counts).toEqual([972, 324, 324]);
  expect(j.shapes[0][1]).toEqual(rows[2].split(',').slice(2).map(Number));
});

test('file names follow the scheme: 5-ary 5-point, level 2', async ({ page }) => {
  await open2d(page, 'pts=5&a=5&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
  const csv = await download(page, 'export-csv');
  expect(csv.file.suggestedFilename()).toBe('5-ary-5pt-L2.csv');
  expect(csv.text.trim().split('\n').length - 1).toBe(4 * 25);
});

test('mask tables: LaTeX with the fractions of (22), and CSV', async ({ page }) => {
  await open2d(page, FIG4_L4);
  const tex = await download(page, 'export-mask-tex');
  expect(tex.file.suggestedFilename()).toBe('ternary-3pt-mask.tex');
  expect(tex.text).toContain('\\begin{tabular}');
  expect(tex.text).toContain('$\\lambda^{(n+1)}_{3k-1}$ & $\\frac{2}{9}$ & $\\frac{8}{9}$ & $-\\frac{1}{9}$ \\\\');
  expect(tex.text).toContain('$\\lambda^{(n+1)}_{3k+1}$ & $-\\frac{1}{9}$ & $\\frac{8}{9}$ & $\\frac{2}{9}$ \\\\');
  const csv = await download(page, 'export-mask-csv');
  expect(csv.file.suggestedFilename()).toBe('ternary-3pt-mask.csv');
  expect(csv.text.trim().split('\n')).toEqual([
    'new point,lambda_k-1,lambda_k,lambda_k+1',
    'lambda_3k-1,2/9,8/9,-1/9',
    'lambda_3k,0,1,0',
    'lambda_3k+1,-1/9,8/9,2/9',
  ]);
});

test('mask table of Table II (a = 3): the weights of (23)', async ({ page }) => {
  await open2d(page, 'pts=5&a=3&lv=1&closed=1&p=0,0;3,0;3,3;0,3');
  const tex = await download(page, 'export-mask-tex');
  expect(tex.file.suggestedFilename()).toBe('ternary-5pt-mask.tex');
  expect(tex.text).toContain(
    '$-\\frac{7}{243}$ & $\\frac{70}{243}$ & $\\frac{70}{81}$ & $-\\frac{35}{243}$ & $\\frac{5}{243}$',
  );
});

test('the 3D curve as an OBJ polyline: Fig. 5 at level 4, closed', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto('./?view=3d&curve=viviani&n=8&pts=3&a=3&L=1,2,4');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  // The 3D view has its picture exports too (the panels as shown: see the tests below).
  await expect(page.getByTestId('export-svg')).toBeVisible();
  await expect(page.getByTestId('export-png')).toBeVisible();
  const obj = await download(page, 'export-obj');
  expect(obj.file.suggestedFilename()).toBe('ternary-3pt-L4.obj');
  const lines = obj.text.trim().split('\n');
  const v = lines.filter((l) => l.startsWith('v '));
  expect(v.length).toBe(648);
  expect(v.every((l) => /^v -?[\d.e+-]+ -?[\d.e+-]+ -?[\d.e+-]+$/.test(l))).toBe(true);
  const l = lines.filter((x) => x.startsWith('l '));
  expect(l.length).toBe(1);
  const idx = l[0].split(' ').slice(1).map(Number);
  expect(idx.length).toBe(649);
  expect(idx[0]).toBe(1);
  expect(idx.at(-1)).toBe(1);
  const csv = await download(page, 'export-csv');
  expect(csv.text.trim().split('\n')[0]).toBe('shape,index,x,y,z');
  expect(csv.text.trim().split('\n').length - 1).toBe(648);
  expect(errors).toEqual([]);
});

test("a drawn mask (src=mask): every export names and holds Chaikin's mask, not the family", async ({ page }) => {
  const errors = watchErrors(page);
  await open2d(page, 'view=2d&lv=3&closed=1&p=0,0;3,0;3,3;0,3&um=1/4,3/4,3/4,1/4&ua=2&src=mask');
  const svg = await download(page, 'export-svg');
  expect(svg.file.suggestedFilename()).toBe('mask-a2-L3.svg');
  expect(svg.text).toContain('<title>Your mask (a = 2), level 3</title>');
  const json = await download(page, 'export-json');
  expect(json.file.suggestedFilename()).toBe('mask-a2-L3.json');
  const j = JSON.parse(json.text);
  expect([j.scheme, j.points, j.arity, j.level]).toEqual(['your mask (a = 2)', null, 2, 3]);
  expect(j.mask).toMatchObject({ arity: 2, first: -1, coefficients: ['1/4', '3/4', '3/4', '1/4'], parameter: null });
  // Chaikin doubles the closed square's 4 points each level: 32 at level 3 (ternary would give 108).
  expect(j.counts).toEqual([32]);
  const csv = await download(page, 'export-mask-csv');
  expect(csv.file.suggestedFilename()).toBe('mask-a2-table.csv');
  expect(csv.text.trim().split('\n')).toEqual([
    '# your mask (a = 2): arity 2, first index -1, coefficients 1/4, 3/4, 3/4, 1/4',
    'new point,lambda_k-1,lambda_k,lambda_k+1',
    'lambda_2k,1/4,3/4,0',
    'lambda_2k+1,0,3/4,1/4',
  ]);
  await page.goto('./?view=3d&curve=viviani&n=8&L=1,2&um=1/4,3/4,3/4,1/4&ua=2&src=mask');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '32');
  const obj = await download(page, 'export-obj');
  expect(obj.file.suggestedFilename()).toBe('mask-a2-L2.obj');
  expect(obj.text.split('\n')[0]).toBe('# asub: viviani curve, 8 control points, your mask (a = 2), level 2');
  const panels = await download(page, 'export-svg');
  expect(panels.file.suggestedFilename()).toBe('mask-a2-L1-2.svg');
  expect(panels.text).toContain("<title>Viviani's curve, 8 control points: your mask (a = 2), levels 1, 2</title>");
  expect(panels.text).toContain('data-level="2" data-point-count="32"');
  expect(errors).toEqual([]);
});

const FIG5 = './?view=3d&curve=viviani&n=8&pts=3&a=3&L=1,2,4';

/** The panels of an SVG: each <g class="panel">'s level, count and the edges its refined curve draws. */
function svgPanels(page: import('@playwright/test').Page, src: string) {
  return page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const edges = (g: Element): number =>
      [...g.querySelectorAll('path.refined')]
        .flatMap((p) => (p.getAttribute('d') ?? '').split('M').filter((x) => x.length > 0))
        .reduce((n, sub) => n + (sub.match(/-?[\d.]+(e-?\d+)?/g) ?? []).length / 2 - 1, 0);
    return {
      error: doc.querySelector('parsererror')?.textContent ?? null,
      root: doc.documentElement.nodeName,
      title: doc.querySelector('title')?.textContent,
      desc: doc.querySelector('desc')?.textContent,
      panels: [...doc.querySelectorAll('g.panel')].map((g) => ({
        level: Number(g.getAttribute('data-level')),
        count: Number(g.getAttribute('data-point-count')),
        edges: edges(g),
        label: g.querySelector(':scope > text.label')?.textContent,
      })),
      finite: !/NaN|Infinity/.test(text),
    };
  }, src);
}

test('3D view: the SVG holds the panels as shown, every point of each level', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto(FIG5);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  const { file, text } = await download(page, 'export-svg');
  expect(file.suggestedFilename()).toBe('ternary-3pt-L1-2-4.svg');
  const svg = await svgPanels(page, text);
  expect(svg.error).toBeNull();
  expect(svg.root).toBe('svg');
  expect(svg.finite).toBe(true);
  // The control polygon's panel, then one per level, as on screen.
  expect(svg.panels.map((p) => [p.level, p.count, p.edges])).toEqual([
    [0, 8, 0],
    [1, 24, 24],
    [2, 72, 72],
    [4, 648, 648],
  ]);
  expect(svg.panels[3].label).toBe('(d) level 4, 648 points');
  expect(svg.title).toBe("Viviani's curve, 8 control points: the ternary 3-point scheme, levels 1, 2, 4");
  const host = page.getByTestId('space-view');
  const camera = `yaw ${await host.getAttribute('data-yaw')}°, pitch ${await host.getAttribute('data-pitch')}°`;
  expect(svg.desc).toContain(`Camera: ${camera}, zoom 1, orthographic projection.`);
  await expect(page.getByTestId('export-panel')).not.toContainText('Nothing exported');
  expect(errors).toEqual([]);
});

test('3D view: the PNG is twice the panels on screen', async ({ page }) => {
  const errors = watchErrors(page);
  await page.goto(FIG5);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  const box = await page.evaluate(() => {
    const rects = [...document.querySelectorAll('#view-3d canvas[data-level]')].map((c) => c.getBoundingClientRect());
    const [left, top] = [Math.min(...rects.map((r) => r.left)), Math.min(...rects.map((r) => r.top))];
    return {
      count: rects.length,
      width: Math.max(...rects.map((r) => r.right)) - left,
      height: Math.max(...rects.map((r) => r.bottom)) - top,
    };
  });
  expect(box.count).toBe(4);
  const { file, bytes } = await download(page, 'export-png');
  expect(file.suggestedFilename()).toBe('ternary-3pt-L1-2-4.png');
  expect(bytes.subarray(0, 8)).toEqual(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]));
  // The header's width and height (bytes 16-23): twice the CSS size, to the rounding of a pixel.
  expect(Math.abs(bytes.readUInt32BE(16) - 2 * box.width)).toBeLessThanOrEqual(2);
  expect(Math.abs(bytes.readUInt32BE(20) - 2 * box.height)).toBeLessThanOrEqual(2);
  expect(errors).toEqual([]);
});

test('3D view: an export as soon as it shows has all the points of a level the worker refines', async ({ page }) => {
  const errors = watchErrors(page);
  // 16 * 3^7 = 34,992 points: more than the page refines, the worker makes the panel (and sends it reduced
  // to the screen); the export refines it in full, whether or not the worker is done.
  await page.goto('./?view=3d&curve=viviani&n=16&pts=3&a=3&L=1,7&proj=persp');
  await expect(page.getByTestId('export-svg')).toBeVisible();
  const { text } = await download(page, 'export-svg');
  const svg = await svgPanels(page, text);
  expect(svg.error).toBeNull();
  expect(svg.finite).toBe(true);
  expect(svg.panels.map((p) => [p.level, p.count, p.edges])).toEqual([
    [0, 16, 0],
    [1, 48, 48],
    [7, 34992, 34992],
  ]);
  const png = await download(page, 'export-png');
  expect(png.bytes.subarray(1, 4).toString('latin1')).toBe('PNG');
  await expect(page.getByTestId('export-panel')).not.toContainText('Nothing exported');
  expect(errors).toEqual([]);
});

test('an SVG of more than 2,000,000 points is refused with the way out; the PNG of it is made', async ({ page }) => {
  const errors = watchErrors(page);
  // 256 * 5^6 = 4,000,000 points: within the point budget, too many for an SVG (108 MB, seconds of a frozen tab).
  await page.goto('./?view=3d&curve=viviani&n=256&pts=3&a=5&L=6');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '4000000', { timeout: 20_000 });
  let downloads = 0;
  page.on('download', () => downloads++);
  await page.getByTestId('export-svg').click();
  const panel = page.getByTestId('export-panel');
  await expect(panel).toContainText(
    'Nothing exported: the SVG would hold 4,000,000 points, more than the 2,000,000 an SVG export takes',
  );
  await expect(panel).toContainText("the PNG draws the same picture, and Points CSV holds the finest level's points");
  const png = await download(page, 'export-png');
  expect(png.bytes.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect(downloads).toBe(1); // the PNG's alone
  await expect(panel).not.toContainText('Nothing exported');
  expect(errors).toEqual([]);
});
