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
  await expect(page.getByTestId('export-svg')).toBeHidden();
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
  expect(errors).toEqual([]);
});
