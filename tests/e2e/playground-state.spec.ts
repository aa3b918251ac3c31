// The 2D playground: presets, scheme controls, URL state, import, and hostile input.
import { readFile } from 'node:fs/promises';
import { expect, type Page, test } from '@playwright/test';
import { clickWorld, controlPoints, open, SQUARE, urlHas } from './playground.helpers';

test('the Fig. 4 presets: 12, 4 and 4 closed points at levels 1, 2 and 4', async ({ page }) => {
  const errors = await open(page, `${SQUARE}&lv=0`);
  const curve = page.getByTestId('refined-curve');
  const expected: [string, number, number][] = [
    ['fig4a', 0, 20],
    ['fig4b', 1, 60],
    ['fig4c', 2, 180],
    ['fig4d', 4, 1620],
  ];
  for (const [id, level, count] of expected) {
    await page.getByTestId(`preset-${id}`).click();
    await expect(curve).toHaveAttribute('data-point-count', String(count));
    await expect(page.getByTestId('scheme-levels')).toHaveValue(String(level));
    await expect(page.getByTestId('readout-name')).toHaveText('ternary 3-point');
  }
  const perShape = await page.getByTestId('control-point').evaluateAll((els) => {
    const n: Record<string, number> = {};
    for (const e of els) n[e.getAttribute('data-shape')!] = (n[e.getAttribute('data-shape')!] ?? 0) + 1;
    return Object.values(n);
  });
  expect(perShape).toEqual([12, 4, 4]);
  // Counts per level in the readout: 20, 60, 180, 540, 1620.
  await expect(page.getByTestId('level-count')).toHaveCount(5);
  expect(await page.getByTestId('level-count').evaluateAll((r) => r.map((x) => x.getAttribute('data-count')))).toEqual([
    '20',
    '60',
    '180',
    '540',
    '1620',
  ]);
  await expect(curve).toHaveAttribute('data-level-counts', '20,60,180,540,1620');
  // (d) shows only the last level.
  await expect(page.getByTestId('layer-poly')).not.toBeChecked();
  await expect(page.getByTestId('layer-level-4')).toBeChecked();
  await expect(page.getByTestId('layer-level-3')).not.toBeChecked();
  await urlHas(page, 'hide', 'poly,marks,1,2,3');
  await expect(page.getByTestId('readout-support')).toHaveText('[−2, 2]');
  await expect(page.getByTestId('readout-degree')).toHaveText('polynomials of degree 2');
  expect(errors).toEqual([]);
});

test('the mask readout lists a short mask exactly and counts a long one', async ({ page }) => {
  const errors = await open(page, `pts=3&a=3&lv=1&${SQUARE}`);
  // (22): the new points 3k +- 1 are -1/9, 8/9, 2/9 of x_{k-1}, x_k, x_{k+1} (mirrored for 3k - 1).
  await expect(page.getByTestId('readout-mask')).toHaveText('−1/9, 0, 2/9, 8/9, 1, 8/9, 2/9, 0, −1/9');
  await open(page, `pts=12&a=1000&lv=1&${SQUARE}`);
  const summary = await page.locator('details.mask summary').textContent();
  const [first, last] = (summary?.match(/k = (−?-?\d+) … (−?-?\d+)/)?.slice(1) ?? []).map((k) =>
    Number(k.replace('−', '-')),
  );
  expect(last - first + 1).toBeGreaterThan(60);
  await expect(page.getByTestId('readout-mask')).toHaveText(`${last - first + 1} coefficients (too many to list)`);
  expect(errors).toEqual([]);
});

test('an even arity with 3 points is explained in place and nothing changes', async ({ page }) => {
  await open(page, `pts=3&a=3&lv=2&${SQUARE}`);
  await page.getByTestId('scheme-arity').fill('4');
  const notice = page.getByTestId('notice').filter({ hasText: 'odd arity' });
  await expect(notice).toBeVisible();
  await expect(notice).toContainText('a = 4');
  await expect(page.getByTestId('scheme-arity')).toHaveAttribute('aria-invalid', 'true');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '36');
  await expect(page.getByTestId('readout-name')).toHaveText('ternary 3-point');
  await page.waitForTimeout(400);
  expect(new URL(page.url()).searchParams.get('a')).toBe('3');
  // An even N makes the pair valid: applied as chosen.
  await page.getByTestId('scheme-points').selectOption('4');
  await expect(notice).toHaveCount(0);
  await expect(page.getByTestId('readout-name')).toContainText('4-point');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(4 * 16));
  await urlHas(page, 'a', '4');
});

/**
 * Types `value` into the field `testid` in the task that puts it on the page, before the start has
 * gone on: the earliest a user (or an extension) can reach it.
 */
async function typeOnArrival(page: Page, testid: string, value: string): Promise<void> {
  await page.addInitScript(
    ([id, text]) => {
      const typeEarly = new MutationObserver(() => {
        const field = document.querySelector<HTMLInputElement>(`[data-testid=${id}]`);
        if (!field) return;
        typeEarly.disconnect();
        field.value = text;
        field.dispatchEvent(new Event('input', { bubbles: true }));
      });
      typeEarly.observe(document, { childList: true, subtree: true });
    },
    [testid, value],
  );
}

test('a scheme field typed into the moment it is on the page keeps the other field of the link', async ({ page }) => {
  await typeOnArrival(page, 'scheme-arity', '7');
  const errors = await open(page, `pts=5&a=3&lv=1&${SQUARE}`);
  await expect(page.getByTestId('scheme-arity')).toHaveValue('7');
  await expect(page.getByTestId('scheme-points')).toHaveValue('5');
  await expect(page.getByTestId('readout-name')).toHaveText('7-ary 5-point');
  await urlHas(page, 'a', '7');
  await urlHas(page, 'pts', '5');
  expect(errors).toEqual([]);
});

test('a comparison field typed into the moment it is on the page keeps the comparison of the link', async ({
  page,
}) => {
  await typeOnArrival(page, 'compare-arity', '7');
  const errors = await open(page, `pts=3&a=3&lv=1&cmp=5,3&${SQUARE}`);
  await expect(page.getByTestId('compare-kind')).toHaveValue('scheme');
  await expect(page.getByTestId('compare-points')).toHaveValue('5');
  await expect(page.getByTestId('compare-arity')).toHaveValue('7');
  await urlHas(page, 'cmp', '5,7');
  expect(errors).toEqual([]);
});

test('levels over the point budget are refused with a notice; the picture stays', async ({ page }) => {
  await open(page, `pts=3&a=3&lv=3&${SQUARE}`);
  await page.getByTestId('scheme-levels').fill('14');
  await expect(page.getByTestId('notice').filter({ hasText: 'budget' })).toContainText('Still showing level 3');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '108');
  // An arity over the budget is held in its field with its refusal; a new level lets go of both
  // (the refusal counted the points at the old level).
  await page.getByTestId('scheme-arity').fill('1001');
  await expect(page.getByTestId('notice').filter({ hasText: 'Level 3 would make' })).toHaveCount(1);
  await page.getByTestId('scheme-levels').fill('2');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '36');
  await expect(page.getByTestId('notice').filter({ hasText: 'would make' })).toHaveCount(0);
  await expect(page.getByTestId('scheme-arity')).toHaveValue('3');
});

test('a comparison that more levels take over the budget is left out, said so, and the SVG still saves', async ({
  page,
}) => {
  // The 7-ary comparison at level 8 makes 4 * 7^8 points, the ternary scheme drawn 4 * 3^8.
  const errors = await open(page, `pts=3&a=3&lv=1&cmp=3,7&${SQUARE}`);
  const left = page.getByTestId('notice').filter({ hasText: 'comparison is not drawn' });
  await expect(left).toHaveCount(0);
  await page.getByTestId('scheme-levels').fill('8');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '26244');
  await expect(left).toContainText('Level 8 would make 23,059,204 points');
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByTestId('export-svg').click()]);
  const svg = await readFile(await file.path(), 'utf8');
  expect(svg).toContain('data-point-count="26244"');
  expect(svg).not.toContain('class="compare"');
  await expect(page.getByTestId('notice').filter({ hasText: 'Nothing exported' })).toHaveCount(0);
  await page.getByTestId('scheme-levels').fill('2');
  await expect(left).toHaveCount(0);
  await urlHas(page, 'cmp', '3,7');
  expect(errors).toEqual([]);
});

test('URL round trip: load a URL, edit, reload, same state', async ({ page }) => {
  await open(page, 'view=2d&pts=5&a=3&lv=2&closed=1&p=0,0;4,0;4,4;0,4~6,0;8,0;7,2&hide=1&vb=-1,-1,9,5');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(7 * 9));
  await expect(page.getByTestId('layer-level-1')).not.toBeChecked();
  // Edit: add a point, change the arity.
  await clickWorld(page, 2, 2);
  await page.getByTestId('scheme-arity').fill('5');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 25));
  await urlHas(page, 'a', '5');
  await urlHas(page, 'p', /^0,0;4,0;4,4;0,4~6,0;8,0;7,2;[12](\.\d+)?,[12](\.\d+)?$/);
  const before = await controlPoints(page);
  const url = page.url();
  await page.reload();
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 25));
  expect(await controlPoints(page)).toEqual(before);
  await expect(page.getByTestId('scheme-arity')).toHaveValue('5');
  await expect(page.getByTestId('scheme-points')).toHaveValue('5');
  await expect(page.getByTestId('layer-level-1')).not.toBeChecked();
  await page.waitForTimeout(400);
  expect(page.url()).toBe(url);
  await expect(page.getByTestId('notice')).toHaveCount(0);
});

test('a hostile URL falls back per parameter, says what it ignored, and injects nothing', async ({ page }) => {
  const hostile = [
    'pts=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E',
    'a=5',
    'lv=1e9',
    `p=${encodeURIComponent('1,2;<script>alert(1)</script>')}`,
    'vb=NaN,0,1',
    'closed=%00',
    `${encodeURIComponent('<b>x</b>')}=1`,
  ].join('&');
  const errors = await open(page, hostile);
  const notice = page.getByTestId('notice').filter({ hasText: 'ignored' });
  await expect(notice).toBeVisible();
  for (const name of ['pts:', 'lv:', 'p:', 'vb:', 'closed:', '<b>x</b>: unknown parameter'])
    await expect(notice).toContainText(name);
  // The text is shown as text, never as markup.
  await expect(page.locator('img, script:not([src]), b')).toHaveCount(0);
  // Defaults for the bad parameters, the good one (a = 5) kept.
  await expect(page.getByTestId('scheme-points')).toHaveValue('3');
  await expect(page.getByTestId('scheme-arity')).toHaveValue('5');
  await expect(page.getByTestId('control-point')).toHaveCount(20);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(20 * 625));
  // Dismissible.
  await notice.getByTestId('dismiss-notice').click();
  await expect(notice).toHaveCount(0);
  // The URL is rewritten clean.
  await urlHas(page, 'pts', '3');
  expect(errors).toEqual([]);
});

test('import: a bad line is named and nothing is replaced; a good paste replaces the points', async ({ page }) => {
  await open(page, `pts=3&a=3&lv=1&${SQUARE}`);
  await page.getByTestId('import-text').fill('0,0\n2,0\n2,x\n0,2');
  await page.getByTestId('import-apply').click();
  await expect(page.getByTestId('notice').filter({ hasText: 'line 3' })).toContainText('Nothing imported');
  await expect(page.getByTestId('control-point')).toHaveCount(4);
  expect((await controlPoints(page))[1]).toEqual([3, 0]);
  await page.getByTestId('import-text').fill('[[0,0],[2,0],[2,2],[1,3],[0,2]]');
  await page.getByTestId('import-apply').click();
  await expect(page.getByTestId('control-point')).toHaveCount(5);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '15');
  await expect(page.getByTestId('notice')).toHaveCount(0);
  await page.getByTestId('undo').click();
  await expect(page.getByTestId('control-point')).toHaveCount(4);
});

test('Fig. 3 construction and the comparison overlays draw without errors', async ({ page }) => {
  const errors = await open(page);
  await page.getByTestId('preset-fig3').click();
  await expect(page.getByTestId('fig3-overlay')).toHaveAttribute('data-vertex', '1');
  await expect(page.getByTestId('fig3-overlay').locator('circle.f3-new')).toHaveCount(2);
  await page.getByTestId('preset-compare').click();
  await expect(page.getByTestId('compare-kind')).toHaveValue('catmull-rom');
  await urlHas(page, 'cmp', 'cr');
  await page.getByTestId('preset-compare5').click();
  await urlHas(page, 'cmp', '5,3');
  await page.getByTestId('preset-heavy').click();
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '104976');
  expect(errors).toEqual([]);
});

test('Copy link gives the current URL; the view switcher is in the URL; locked controls are read-only', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => undefined);
  await open(page, `pts=3&a=3&lv=2&${SQUARE}&lock=arity`);
  await expect(page.getByTestId('scheme-arity')).toBeDisabled();
  await expect(page.getByTestId('scheme-levels')).toBeEnabled();
  await page.getByTestId('scheme-levels').fill('3');
  await page.getByTestId('copy-link').click();
  await expect(page.locator('.copied')).toHaveText(/Copied|Ctrl\+C/);
  const link = await page.getByTestId('share-link').inputValue();
  expect(new URL(link).searchParams.get('lv')).toBe('3');
  expect(new URL(link).searchParams.get('lock')).toBe('arity');
  // Another view: the 2D view gives up its test id and the URL says so; a reload keeps it.
  await page.getByTestId('view-3d').click();
  await expect(page.getByTestId('playground-svg')).toBeHidden();
  await urlHas(page, 'view', '3d');
  await page.reload();
  await expect(page.getByTestId('view-3d')).toHaveAttribute('aria-pressed', 'true');
  await page.getByTestId('view-2d').click();
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '108');
});
