// The scaling view and the analysis panel in the browser: Figs. 1 and 2 from their URLs, Tables I
// and II against (22) and (23), the analysis panel, the mask editor (a valid mask analysed, an
// invalid one explained), the smoothness tab.
import { expect, type Page, test } from '@playwright/test';

async function open(page: Page, query: string): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(`./?${query}`);
  return errors;
}

const supportLabels = async (page: Page) => {
  await expect(page.getByTestId('scaling-plot')).toBeVisible();
  return page
    .getByTestId('scaling-plot')
    .locator('text.support-label')
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-value')));
};

test('Fig. 1: the 3-point scaling functions for a = 3 and 5, supports [-2, 2] and [-7/4, 7/4]', async ({ page }) => {
  const errors = await open(page, 'view=scaling&pts=3&a=3&sa=3,5');
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toBeVisible();
  await expect(plot).toHaveAttribute('data-curves', '2');
  await expect(plot).toHaveAttribute('data-arities', '3,5');
  const curves = plot.locator('.panel-0 path.curve');
  await expect(curves).toHaveCount(2);
  await expect(curves.nth(0)).toHaveAttribute('data-support', '-2,2');
  await expect(curves.nth(1)).toHaveAttribute('data-support', '-7/4,7/4');
  // Level 4 of the cascade from p_{k_min}: 2 |k_min| (a^4 - 1)/(a - 1) + 1 values (k_min = -4 and -7).
  await expect(curves.nth(0)).toHaveAttribute('data-point-count', String(2 * 4 * 40 + 1));
  await expect(curves.nth(1)).toHaveAttribute('data-point-count', String(2 * 7 * 156 + 1));
  expect(await supportLabels(page)).toEqual(['-2', '2', '-7/4', '7/4']);
  await expect(plot.locator('text.support-label').first()).toHaveText('−2');
  expect(errors).toEqual([]);
});

test('Fig. 2: the 5-point scaling functions for a = 3 and 5, supports [-7/2, 7/2] and [-3, 3]', async ({ page }) => {
  const errors = await open(page, 'view=scaling&pts=5&a=3&sa=3,5');
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-curves', '2');
  expect(await supportLabels(page)).toEqual(['-7/2', '7/2', '-3', '3']);
  await expect(plot).toHaveAttribute('data-support', '-7/2,7/2;-3,3');
  expect(errors).toEqual([]);
});

test('the scaling function is interpolatory: 1 at 0 and 0 at the other integers', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=3');
  const path = page.getByTestId('scaling-plot').locator('.panel-0 path.curve');
  await expect(path).toHaveCount(1);
  // The plot's y axis puts 1 at the top tick and the curve reaches it exactly once (at x = 0).
  const d = (await path.getAttribute('d'))!;
  const ys = [...d.matchAll(/[ML]([-\d.e]+),([-\d.e]+)/g)].map((m) => Number(m[2]));
  expect(ys.length).toBe(321);
  const top = Math.min(...ys);
  expect(ys.indexOf(top)).toBe(160); // the middle value: x = 0
  // At the integers ±1 (every 81st value from the middle) the curve is on the zero line.
  const zeroY = Number(await page.getByTestId('scaling-plot').locator('.panel-0 line.zero').getAttribute('y1'));
  for (const i of [160 - 81, 160 + 81]) expect(Math.abs(ys[i] - zeroY)).toBeLessThan(0.01);
});

test('derivatives: deriv=2 adds the φ′ and φ″ panels and a kink note for the ternary 3-point scheme', async ({
  page,
}) => {
  await open(page, 'view=scaling&pts=3&a=3&deriv=2&lv=5');
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-deriv', '2');
  await expect(plot.locator('g.panel')).toHaveCount(3);
  await expect(page.getByText(/max \|φ″\|·h = 1\.50\d+ at level 4, 1\.50\d+ at level 5; it stays put/)).toBeVisible();
});

test('the overlay can be changed in the view, and the URL follows', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=3');
  await page.getByTestId('scaling-arities').fill('5,7');
  await page.getByTestId('scaling-arities').press('Enter');
  await expect(page.getByTestId('scaling-plot')).toHaveAttribute('data-arities', '3,5,7');
  await expect.poll(() => new URL(page.url()).searchParams.get('sa')).toBe('5,7');
  // Spaces separate as commas do ("5 9" was read as 59).
  await page.getByTestId('scaling-arities').fill(' 5 9 ');
  await page.getByTestId('scaling-arities').press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('sa')).toBe('5,9');
  await page.getByTestId('scaling-arities').fill('5,7');
  await page.getByTestId('scaling-arities').press('Enter');
  await expect.poll(() => new URL(page.url()).searchParams.get('sa')).toBe('5,7');
  await page.getByTestId('scaling-arities').fill('4');
  await page.getByTestId('scaling-arities').press('Enter');
  await expect(page.locator('.scaling-controls [data-testid="notice"]')).toContainText('needs an odd arity');
  await expect(page.getByTestId('scaling-plot')).toHaveAttribute('data-arities', '3,5,7');
});

const cells = async (page: Page, row: string) => {
  await expect(page.getByTestId('mask-table').locator(`tr[data-row="${row}"]`)).toHaveCount(1);
  return page
    .getByTestId('mask-table')
    .locator(`tr[data-row="${row}"] td`)
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-value')));
};

test('Table I for a = 3 is the scheme (22)', async ({ page }) => {
  const errors = await open(page, 'view=scaling&pts=3&a=3&tab=mask');
  await expect(page.getByTestId('mask-table')).toBeVisible();
  expect(await cells(page, '3k-1')).toEqual(['2/9', '8/9', '-1/9']);
  expect(await cells(page, '3k')).toEqual(['0', '1', '0']);
  expect(await cells(page, '3k+1')).toEqual(['-1/9', '8/9', '2/9']);
  await expect(page.getByTestId('mask-table').locator('tr[data-row="3k+1"] td').first()).toHaveAttribute(
    'title',
    /-1\/9 ≈ -0\.111111111111/,
  );
  // The factored symbol: z^-4 ((1/3)(1 - z^3)/(1 - z))^3 (-1 + 3z - z^2).
  await expect(page.getByTestId('symbol')).toHaveAttribute('data-shift', '-4');
  await expect(page.getByTestId('symbol')).toHaveAttribute('data-s', '-1,3,-1');
  expect(errors).toEqual([]);
});

test('Table II for a = 3 is the scheme (23)', async ({ page }) => {
  await open(page, 'view=scaling&pts=5&a=3&tab=mask');
  expect(await cells(page, '3k-1')).toEqual(['-7/243', '70/243', '70/81', '-35/243', '5/243']);
  expect(await cells(page, '3k+1')).toEqual(['5/243', '-35/243', '70/81', '70/243', '-7/243']);
});

test('Tables for a = 5 and an even scheme: rows and columns of the paper', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=5&tab=mask');
  const t = page.getByTestId('mask-table');
  await expect(t.locator('tbody tr')).toHaveCount(5);
  await expect(t.locator('thead th[data-column]')).toHaveCount(3);
  await open(page, 'view=scaling&pts=4&a=2&tab=mask');
  expect(await cells(page, '2k+1')).toEqual(['-1/16', '9/16', '9/16', '-1/16']);
});

test('a mask whose cascade is one value (support a point) is drawn as a stem with one support label', async ({
  page,
}) => {
  // The mask [2] with a = 2 satisfies no sum rule: before, the plot was empty and its labels read "0 0".
  const errors = await open(page, 'view=scaling&src=mask&um=2&ua=2');
  const plot = page.getByTestId('scaling-plot');
  await expect(plot.locator('path.curve')).toHaveAttribute('data-point-count', '1');
  await expect(plot.locator('path.curve')).toHaveAttribute('d', /^M[\d.]+,[\d.]+L[\d.]+,[\d.]+$/);
  await expect(plot.locator('text.support-label')).toHaveCount(1);
  await expect(plot.locator('text.support-label')).toHaveAttribute('text-anchor', 'middle');
  await expect(plot.locator('line.support-mark')).toHaveCount(1);
  expect(errors).toEqual([]);
});

test('Show decimals writes each entry as a decimal under it, and the link keeps it', async ({ page }) => {
  // The decimal was only the entry's title: out of reach by keyboard or touch.
  const errors = await open(page, 'view=scaling&pts=3&a=3&tab=mask');
  const row = page.getByTestId('mask-table').locator('tr[data-row="3k+1"]');
  await expect(row.getByTestId('entry-decimal').first()).toBeHidden();
  await page.getByTestId('mask-decimals').check();
  await expect(row.getByTestId('entry-decimal')).toHaveText(['−0.111111111111', '0.888888888889', '0.222222222222']);
  await expect(row.getByTestId('entry-decimal').first()).toBeVisible();
  await expect.poll(() => new URL(page.url()).searchParams.get('dec')).toBe('1');
  await page.reload();
  await expect(page.getByTestId('mask-decimals')).toBeChecked();
  await expect(row.getByTestId('entry-decimal').first()).toBeVisible();
  // A new scheme keeps the choice.
  await page.getByTestId('scheme-arity').fill('5');
  await page.getByTestId('scheme-arity').press('Enter');
  await expect(page.getByTestId('mask-table')).toHaveAttribute('data-arity', '5');
  await expect(page.getByTestId('mask-table').getByTestId('entry-decimal').first()).toBeVisible();
  await page.getByTestId('mask-decimals').uncheck();
  await expect.poll(() => new URL(page.url()).searchParams.get('dec')).toBeNull();
  expect(errors).toEqual([]);
});

test("an arity the 2D picture's level cannot take lowers that level here, and says so", async ({ page }) => {
  // The 2D playground's 20 points at level 4 and a = 101 would make 2,081,208,020 points: the
  // scaling view, which shows no level, refused the table of a scheme the README offers for any a.
  const errors = await open(page, 'view=scaling&pts=4&a=3&tab=mask');
  await expect(page.getByTestId('mask-table')).toHaveAttribute('data-arity', '3');
  await page.getByTestId('scheme-arity').fill('101');
  await page.getByTestId('scheme-arity').press('Enter');
  await expect(page.getByTestId('mask-table')).toHaveAttribute('data-arity', '101');
  await expect(page.getByTestId('notice')).toContainText('its level goes from 4 to 2');
  await expect(page.getByTestId('scheme-arity')).not.toHaveAttribute('aria-invalid', 'true');
  await expect.poll(() => new URL(page.url()).searchParams.get('lv')).toBe('2');
  expect(new URL(page.url()).searchParams.get('a')).toBe('101');
  // One undo step takes back both.
  await page.getByTestId('scheme-points').focus();
  await page.keyboard.press('Control+z');
  await expect(page.getByTestId('mask-table')).toHaveAttribute('data-arity', '3');
  await expect.poll(() => new URL(page.url()).searchParams.get('lv')).toBe('4');
  // The 2D view shows its level: there the same arity is refused, the level kept.
  await page.goto('./?pts=4&a=3');
  await page.getByTestId('scheme-arity').fill('101');
  await page.getByTestId('scheme-arity').press('Enter');
  await expect(page.getByTestId('notice').filter({ hasText: 'Level 4 would make' })).toHaveCount(1);
  await expect(page.getByTestId('scheme-levels')).toHaveValue('4');
  expect(errors).toEqual([]);
});

test('copy as LaTeX and CSV: the clipboard or a text box to copy from', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=3&tab=mask');
  // Headless Chromium without the clipboard permission refuses the write: the fallback shows.
  await page.getByTestId('copy-latex').click();
  const box = page.getByTestId('copy-fallback');
  const copied = page.locator('.copy-out .copied');
  await expect(box.or(copied)).toBeVisible();
  if (await box.isVisible()) {
    await expect(box).toHaveValue(/\\begin\{tabular\}/);
    await expect(box).toHaveValue(/-\\frac\{1\}\{9\}/);
    await page.getByTestId('copy-csv').click();
    await expect(box).toHaveValue(/lambda_3k\+1,-1\/9,8\/9,2\/9/);
  }
});

test('the analysis panel shows C^1, not C^2 for the binary 4-point scheme', async ({ page }) => {
  await open(page, 'view=2d&pts=4&a=2');
  const panel = page.getByTestId('smoothness');
  await expect(panel).toHaveAttribute('data-state', 'ready', { timeout: 20_000 });
  await expect(panel).toHaveAttribute('data-class', 'C^1, not C^2');
  await expect(panel.getByTestId('smoothness-class')).toHaveText('C¹, not C²');
  await expect(panel.locator('[data-fact="holder"]')).toHaveText('[1.9999, 2]');
  await expect(panel.locator('[data-fact="reproduction"]')).toHaveText('≤ 3');
  await expect(panel.locator('[data-fact="support"]')).toHaveText('[−3, 3]');
  await expect(panel.locator('[data-fact="support"]')).toHaveAttribute('data-value', '[-3, 3]');
});

test('the analysis panel follows the scheme live', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=3');
  const panel = page.getByTestId('smoothness');
  await expect(panel).toHaveAttribute('data-class', 'C^0, not C^1', { timeout: 20_000 });
  await page.getByTestId('scheme-points').selectOption('5');
  await expect(panel).toHaveAttribute('data-points', '5');
  await expect(panel).toHaveAttribute('data-class', 'C^1, not C^2', { timeout: 20_000 });
});

test('a typed mask is analysed: the DLG 4-point mask is C^1, not C^2, and the link carries it', async ({ page }) => {
  await open(page, 'view=scaling&pts=3&a=3');
  const editor = page.getByTestId('mask-editor');
  await editor.getByTestId('mask-arity').fill('2');
  await editor.getByTestId('mask-coefficients').fill('-1/16,0,9/16,1,9/16,0,-1/16');
  await editor.getByTestId('mask-analyse').click();
  const result = editor.getByTestId('mask-result');
  await expect(result).toHaveAttribute('data-state', 'ready', { timeout: 20_000 });
  await expect(result).toHaveAttribute('data-class', 'C^1, not C^2');
  await expect(result.getByTestId('mask-plot')).toBeVisible();
  await expect(result.locator('[data-fact="support"]')).toHaveText('[−3, 3]');
  await expect(editor.getByTestId('notice')).toHaveCount(0);
  // Its scaling function joins the plot, dashed, with its support.
  await expect(page.getByTestId('scaling-plot')).toHaveAttribute('data-curves', '2');
  await expect.poll(() => new URL(page.url()).searchParams.get('um')).toBe('-1/16,0,9/16,1,9/16,0,-1/16');
  expect(new URL(page.url()).searchParams.get('ua')).toBe('2');
  // The shared link opens with the same analysis.
  await page.goto(page.url());
  await expect(page.getByTestId('mask-result')).toHaveAttribute('data-class', 'C^1, not C^2', { timeout: 20_000 });
});

test('an invalid mask gets a clear error and the previous result stays', async ({ page }) => {
  await open(page, 'view=2d&um=-1/16,0,9/16,1,9/16,0,-1/16&ua=2');
  const editor = page.getByTestId('mask-editor');
  const result = editor.getByTestId('mask-result');
  await expect(result).toHaveAttribute('data-class', 'C^1, not C^2', { timeout: 20_000 });
  await editor.getByTestId('mask-coefficients').fill('1, 1, 1');
  await editor.getByTestId('mask-analyse').click();
  const notice = editor.getByTestId('notice');
  await expect(notice).toContainText('the coefficients sum to 3, not to the arity 2');
  await expect(result).toHaveAttribute('data-class', 'C^1, not C^2');
  expect(new URL(page.url()).searchParams.get('um')).toBe('-1/16,0,9/16,1,9/16,0,-1/16');
  // Garbage is refused before the core, as text (never HTML).
  await editor.getByTestId('mask-coefficients').fill('1, <img src=x onerror=alert(1)>');
  await editor.getByTestId('mask-analyse').click();
  await expect(notice).toContainText('character 1 ("<") is not part of a number or an expression');
  await expect(editor.locator('img')).toHaveCount(0);
});

test('a hostile mask in the URL is ignored or explained, never run as HTML', async ({ page }) => {
  const errors = await open(page, 'view=scaling&um=%3Cscript%3E&ua=99999999&sa=4,x&deriv=7&tab=evil');
  const notice = page.locator('#notices [data-testid="notice"]');
  await expect(notice).toContainText('um:');
  await expect(notice).toContainText('sa:');
  await expect(notice).toContainText('deriv:');
  await expect(notice).toContainText('tab:');
  await expect(page.getByTestId('scaling-plot')).toHaveAttribute('data-curves', '1');
  await expect(page.locator('script:not([src])')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('the smoothness tab: the table and the plot against a', async ({ page }) => {
  await open(page, 'view=scaling&pts=4&a=2&tab=smooth');
  const table = page.getByTestId('smoothness-table');
  await expect(table.locator('tbody tr')).toHaveCount(46);
  const current = table.locator('tr.current');
  await expect(current).toHaveAttribute('data-points', '4');
  await expect(current.locator('td').nth(5)).toHaveAttribute('data-class', 'C^1, not C^2');
  const plot = page.getByTestId('smoothness-plot');
  await expect(plot.locator('g.series')).toHaveCount(4);
  await expect(plot.locator('g.series[data-points="3"]')).toHaveAttribute('data-count', '12');
  await expect(plot.locator('g.series[data-points="6"]')).toHaveAttribute('data-count', '11');
});
