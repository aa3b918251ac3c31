// A typed mask as the scheme of every view (src=mask): the 2D playground, the 3D curves and the
// scaling view from a URL; the parameter's slider and typed value; the smoothness sweep with its
// class regions and the published ranges; hostile masks and values in the URL and the editor.
import { expect, type Locator, type Page, test } from '@playwright/test';
import { watchErrors } from './classroom.helpers';

const SQUARE = 'p=0,0;3,0;3,3;0,3';
const CHAIKIN = 'um=1/4,3/4,3/4,1/4&ua=2&uf=-1';
const TENSION = 'um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&uf=-3';
const TERNARY =
  'um=-1/18%2Bmu/6,-1/18-mu/6,0,7/18-mu/2,13/18%2Bmu/2,1,13/18%2Bmu/2,7/18-mu/2,0,-1/18-mu/6,-1/18%2Bmu/6&ua=3&uf=-5';

const watch = watchErrors;

const param = (page: Page, name: string): string | null => new URL(page.url()).searchParams.get(name);
const refined = (page: Page) => page.getByTestId('refined-curve');
/** "p/q" or "p" as a number. */
const fraction = (t: string): number => {
  const [p, q = '1'] = t.split('/');
  return Number(p) / Number(q);
};

test('Chaikin from the URL is drawn in the 2D view, and analysed as the current scheme', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&pts=3&a=3&lv=3&closed=1&${SQUARE}&${CHAIKIN}&src=mask`);
  // Closed: 4 points doubled 3 times.
  await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 2 ** 3));
  await expect(page.getByTestId('mask-draw')).toBeChecked();
  await expect(page.getByTestId('readout-name')).toHaveText('your mask (a = 2)');
  await expect(page.getByTestId('scheme-name')).toHaveText(
    'Every view draws your mask (a = 2), not the ternary 3-point scheme.',
  );
  await expect(page.locator('[data-testid="level-count"][data-level="3"]')).toHaveAttribute('data-count', '32');
  const analysis = page.getByTestId('smoothness');
  await expect(analysis).toHaveAttribute('data-source', 'mask');
  await expect(analysis).toHaveAttribute('data-state', 'ready');
  await expect(analysis.getByTestId('smoothness-class')).toHaveAttribute('data-class', 'C^1, not C^2');
  // Unticking draws the family again (a = 3), and the link follows.
  await page.getByTestId('mask-draw').uncheck();
  await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 3 ** 3));
  await expect.poll(() => param(page, 'src')).toBeNull();
  await expect(page.getByTestId('scheme-name')).toHaveText('The ternary 3-point scheme');
  expect(errors).toEqual([]);
});

test('the mask in the 3D view: Viviani refined by Chaikin', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=3d&curve=viviani&n=8&${CHAIKIN}&src=mask`);
  // Levels 1, 2, 4 (the default): the finest panel has 8 * 2^4 points.
  await expect(refined(page)).toHaveAttribute('data-point-count', String(8 * 2 ** 4));
  expect(errors).toEqual([]);
});

test('the mask in the scaling view: its scaling function and its table at the parameter value', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=scaling&${TENSION}&src=mask&pv=1/16`);
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-source', 'mask');
  await expect(plot).toHaveAttribute('data-curves', '1');
  await expect(plot).toHaveAttribute('data-support', '-3,3');
  await page.goto(`./?view=scaling&tab=mask&${TENSION}&src=mask&pv=1/16`);
  // w = 1/16 is the binary 4-point scheme: its table has the exact weights 9/16 and -1/16 (the
  // view is built after the page's first frame: the table is waited for, not read at once).
  const cells = () =>
    page
      .getByTestId('user-mask-table')
      .locator('td')
      .evaluateAll((els) => els.map((e) => e.getAttribute('data-value')));
  await expect.poll(cells).toContain('9/16');
  expect(await cells()).toContain('-1/16');
  expect(errors).toEqual([]);
});

test("the table tab leads with the drawn mask; the family follows, headed as the paper's, for comparison", async ({
  page,
}) => {
  const errors = watch(page);
  await page.goto(`./?view=scaling&tab=mask&${TENSION}&src=mask&pv=1/16`);
  const pane = page.locator('[data-pane="mask"]');
  await expect(page.getByTestId('scaling-tab-mask')).toHaveText('Mask table');
  // The first table of the tab is the drawn mask's, captioned with its one name.
  const first = pane.locator('table').first();
  await expect(first).toHaveAttribute('data-testid', 'user-mask-table');
  await expect(first.locator('caption')).toHaveText('Your mask (a = 2, w = 1/16)');
  // Then the family, under a heading that says it is not what is drawn.
  const heading = pane.getByTestId('family-heading');
  await expect(heading).toHaveText("For comparison, the paper's family (not drawn): the 3-ary 3-point scheme");
  const order = await pane
    .locator('[data-testid="user-mask-table"], [data-testid="family-heading"], [data-testid="mask-table"]')
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-testid')));
  expect(order).toEqual(['user-mask-table', 'family-heading', 'mask-table']);
  await expect(pane.getByTestId('mask-table').locator('caption')).toContainText('Table I');
  // Without src=mask the family leads, as in the paper, and the editor's mask follows, headed so.
  await page.goto(`./?view=scaling&tab=mask&${TENSION}&pv=1/16`);
  await expect(page.getByTestId('scaling-tab-mask')).toHaveText('Tables I and II');
  await expect(page.locator('[data-pane="mask"] table').first()).toHaveAttribute('data-testid', 'mask-table');
  await expect(page.getByTestId('user-mask-heading')).toContainText(
    'the mask in the editor, your mask (a = 2, w = 1/16)',
  );
  expect(errors).toEqual([]);
});

test("the smoothness tab with a mask drawn says the table is the family's and where the mask's analysis is", async ({
  page,
}) => {
  const errors = watch(page);
  await page.goto(`./?view=scaling&tab=smooth&${TENSION}&src=mask&pv=1/16`);
  const note = page.getByTestId('smooth-drawn-note');
  await expect(note).toContainText('The smoothness of your mask (a = 2, w = 1/16)');
  await expect(note).toContainText('Its analysis is in the side panel');
  await expect(note).toContainText('plots them against w');
  await expect(page.getByTestId('smooth-tab').locator('h2')).toHaveText(
    "For comparison, the paper's family (not drawn): smoothness against the arity",
  );
  // The analysis it points to is there, for the drawn mask.
  await expect(page.getByTestId('smoothness').locator('.scheme-title')).toHaveText('Your mask (a = 2, w = 1/16)');
  // The family drawn: the tab is as it was.
  await page.goto('./?view=scaling&tab=smooth&pts=3&a=3');
  await expect(page.getByTestId('smooth-tab').locator('h2')).toHaveText('Smoothness against the arity');
  await expect(page.getByTestId('smooth-drawn-note')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('overlaid arities with a mask drawn: not drawn, and the plot says so', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=scaling&${TENSION}&src=mask&pv=1/16&sa=5,7`);
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-curves', '1');
  await expect(page.getByTestId('overlay-ignored')).toContainText('Overlay a = 5, 7 not drawn');
  expect(param(page, 'sa')).toBe('5,7');
  // Unticked, the family is drawn with its overlay, and the note goes.
  await page.getByTestId('mask-draw').uncheck();
  await expect(plot).toHaveAttribute('data-arities', '3,5,7');
  await expect(page.getByTestId('overlay-ignored')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('a mask with no sum rule: the plot is its cascade at level L, not φ, and says so', async ({ page }) => {
  const errors = watch(page);
  await page.goto('./?view=scaling&src=mask&um=3/4,1/2,3/4&ua=2&deriv=1');
  await expect(page.getByTestId('smoothness').getByTestId('smoothness-class')).toHaveAttribute(
    'data-class',
    'does not converge',
  );
  const plot = page.getByTestId('scaling-plot');
  const curve = plot.locator('.panel-0 path.curve');
  await expect(curve).toHaveAttribute('data-sum-rule', 'false');
  await expect(curve).toHaveAttribute('data-label', 'cascade of your mask (a = 2), no sum rule');
  await expect(plot.locator('.panel-0 .axis-label')).toHaveText('cascade, level 4');
  await expect(plot.locator('.panel-1 .axis-label')).toHaveText('its divided differences');
  await expect(plot).toHaveAttribute(
    'aria-label',
    /^The cascade at level 4 of your mask \(a = 2\), which satisfies no/,
  );
  const notes = page.locator('.scaling-notes');
  await expect(notes).toContainText('No scaling function: the mask satisfies no sum rule');
  await expect(notes).toContainText('The curve is the cascade at level 4');
  await expect(notes).not.toContainText('approximation of φ');
  // The editor's small plot says the same.
  await expect(page.getByTestId('mask-plot')).toHaveAttribute('aria-label', /^The cascade at level \d \(no sum rule/);
  // A mask with a sum rule keeps its φ.
  await page.goto(`./?view=scaling&${CHAIKIN}&src=mask`);
  await expect(plot.locator('.panel-0 path.curve')).toHaveAttribute('data-sum-rule', 'true');
  await expect(plot.locator('.panel-0 .axis-label')).toHaveText('2φ');
  expect(errors).toEqual([]);
});

test('the 4-point scheme at w = 1 has the sum rule but no continuous limit: the note says so', async ({ page }) => {
  // The plot knows the sum rule and that the values are "exact" (the mask is interpolatory); only
  // the analysis tells that the scheme does not converge, and the note must not call the cascade φ.
  const errors = watch(page);
  await page.goto(`./?view=scaling&${TENSION}&src=mask&pv=1`);
  await expect(page.getByTestId('smoothness').getByTestId('smoothness-class')).toHaveAttribute(
    'data-class',
    'not continuous',
  );
  await expect(page.getByTestId('scaling-plot').locator('.panel-0 path.curve')).toHaveAttribute(
    'data-sum-rule',
    'true',
  );
  const notes = page.locator('.scaling-notes');
  await expect(notes).toContainText('Where the scheme converges (a class of C^0 or better in the analysis panel)');
  await expect(notes).toContainText(
    'where the analysis proves there is no continuous limit ' + '(class “not continuous”',
  );
  await expect(notes).toContainText('there is no φ to give, and the curve is level 4 of the cascade');
  await expect(notes).not.toContainText('gives φ exactly at the points of an a-adic grid; x is');
  expect(errors).toEqual([]);
});

test('a mask whose scaling values overflow is not plotted: the scaling view says why', async ({ page }) => {
  // At w = 1e300 the cascade passes the doubles at level 2: the core refuses the values (they came
  // back as Infinity and NaN), and the view notes the refusal instead of a curve.
  const errors = watch(page);
  // One level of the 2D picture is the most the core refines at this value (see the 2D test below).
  await page.goto(`./?view=scaling&lv=1&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1e300`);
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-curves', '1');
  await page.getByTestId('scaling-level').fill('3');
  await page.getByTestId('scaling-level').dispatchEvent('change');
  await expect(plot).toHaveAttribute('data-curves', '0');
  await expect(page.locator('.scaling-note').first()).toHaveText(
    /^Your mask: scaling function out of range: its values overflow the doubles at level 2 of \d+: .*too large/,
  );
  expect(errors).toEqual([]);
});

test("the scaling plot names the drawn mask as the scheme panel does, not the family's N", async ({ page }) => {
  const errors = watch(page);
  // The family is the 5-point scheme; the mask drawn instead is binary, with w = 1/16.
  await page.goto(`./?view=scaling&pts=5&a=3&${TENSION}&src=mask&pv=1/16`);
  const plot = page.getByTestId('scaling-plot');
  await expect(plot).toHaveAttribute('data-source', 'mask');
  await expect(plot).toHaveAttribute('aria-label', 'Scaling function of your mask (a = 2, w = 1/16)');
  await expect(plot.locator('path.curve')).toHaveAttribute('data-label', 'your mask (a = 2, w = 1/16)');
  // φ with the mask's arity before it and no N after it: the family's 5 is not the mask's.
  await expect(plot.locator('.panel-0 .axis-label')).toHaveText('2φ');
  await expect(plot.locator('.legend text')).toHaveText(/^your mask \(a = 2, w = 1\/16\), support \[/);
  expect(errors).toEqual([]);
});

test('every view names the drawn mask alike, with its parameter’s value, as it changes', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  const names = async (name: string) => {
    await expect(page.getByTestId('readout-name')).toHaveText(name);
    await expect(page.getByTestId('scheme-name')).toHaveText(
      `Every view draws ${name}, not the ternary 3-point scheme.`,
    );
    await expect(page.getByTestId('drawn-scheme')).toHaveText(`Every view draws ${name}.`);
    // The analysis panel heads the current scheme with the same words, capitalised.
    await expect(page.getByTestId('smoothness').locator('.scheme-title')).toHaveText(`Y${name.slice(1)}`);
  };
  await names('your mask (a = 2, w = 1/16)');
  await page.getByTestId('param-value').fill('0.05');
  await page.getByTestId('param-value').press('Enter');
  await expect.poll(() => param(page, 'pv')).toBe('0.05');
  await names('your mask (a = 2, w = 0.05)');
  // The 3D view says the value too (it once said "your mask (a = 2)" for any).
  await page.goto(`./?view=3d&curve=viviani&n=8&${TENSION}&src=mask&pv=1/16`);
  await expect(page.locator('.space-scheme')).toHaveText('your mask (a = 2, w = 1/16), closed, 8 control points');
  expect(errors).toEqual([]);
});

test('the slider and the typed value move the parameter; the curve and the analysis follow', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=4&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  const control = page.getByTestId('param-control');
  await expect(control).toBeVisible();
  await expect(page.getByTestId('param-name')).toHaveText('w');
  await expect(page.getByTestId('param-value')).toHaveValue('1/16');
  const cls = page.getByTestId('smoothness').getByTestId('smoothness-class');
  await expect(cls).toHaveAttribute('data-class', /^C\^1/);
  // Typed: w = 0.3 is past the C^1 range.
  await page.getByTestId('param-value').fill('0.3');
  await page.getByTestId('param-value').press('Enter');
  await expect.poll(() => param(page, 'pv')).toBe('0.3');
  await expect(cls).toHaveAttribute('data-class', /^C\^0/);
  // The slider: its steps are exact values of the range [-1/16, 1/4].
  const slider = page.getByTestId('param-slider');
  await slider.focus();
  await slider.press('Home');
  await expect.poll(() => param(page, 'pv')).toBe('-1/16');
  await slider.press('ArrowRight');
  await expect.poll(() => param(page, 'pv')).toBe('-199/3200');
  expect(errors).toEqual([]);
});

test('the slider’s range is in the link: Copy link, open it fresh, the range and the slider are back', async ({
  page,
  context,
}) => {
  const errors = watch(page);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => undefined);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  const [lo, hi] = [page.getByTestId('param-lo'), page.getByTestId('param-hi')];
  await expect(lo).toHaveValue('-1/16');
  await expect(hi).toHaveValue('1/4');
  await lo.fill('0');
  await lo.press('Enter');
  await hi.fill('1/8');
  await hi.press('Enter');
  await expect.poll(() => param(page, 'pr')).toBe('0,1/8');
  await page.getByTestId('copy-link').click();
  const link = await page.getByTestId('share-link').inputValue();
  expect(new URL(link).searchParams.get('pr')).toBe('0,1/8');
  // Opened fresh: the range is the one set, with no notice, and the slider spans it.
  const fresh = await context.newPage();
  const freshErrors = watch(fresh);
  await fresh.goto(link);
  await expect(fresh.getByTestId('param-lo')).toHaveValue('0');
  await expect(fresh.getByTestId('param-hi')).toHaveValue('1/8');
  await expect(fresh.locator('#notices [data-testid="notice"]')).toHaveCount(0);
  const slider = fresh.getByTestId('param-slider');
  await slider.focus();
  await slider.press('End');
  await expect.poll(() => new URL(fresh.url()).searchParams.get('pv')).toBe('1/8');
  // A range the link cannot hold is refused in the panel as the link's reader refuses it.
  await fresh.getByTestId('param-lo').fill('1/2');
  await fresh.getByTestId('param-lo').press('Enter');
  await expect(fresh.getByTestId('param-control').getByTestId('notice')).toContainText('1/2 is not below 1/8');
  // A hostile pr falls back to the default range, with a notice.
  await fresh.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1/16&pr=1/4,%3Cb%3E`);
  await expect(fresh.locator('#notices [data-testid="notice"]')).toContainText('pr: "1/4,<b>"');
  await expect(fresh.getByTestId('param-lo')).toHaveValue('-1/16');
  expect(errors).toEqual([]);
  expect(freshErrors).toEqual([]);
});

test('a tension of 1e300: its bounds shown; the refusal goes with it; the fitted view reloads', async ({ page }) => {
  // Its analysis once had no finite lower Hölder bound (null in the JSON: the panel's words for it are
  // unit-tested), which threw in the panel and left the previous value's rows or "Computing…"; the
  // difference scheme's restriction in a well-conditioned basis now bounds it by about -999.39, a
  // certified if useless lower bound (as w grows the scheme leaves C^0). Level 1 reaches 4e300, which the fit wrote
  // into the link's view box, beyond what a link may hold. Level 1 is the most the core refines at
  // this value (a link at level 4 draws the family: see the next test).
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=1&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1e300`);
  const panel = page.getByTestId('smoothness');
  await expect(panel.locator('[data-fact="holder"]')).toHaveText(/^\[[−-]999\.\d+, 2\]$/);
  await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 2));
  const box = (param(page, 'vb') ?? '').split(',').map(Number);
  expect(box.length === 4 && box.every((x) => Math.abs(x) <= 1e12)).toBe(true);
  // More levels are refused by the core as the picture is made: a notice while it lasts.
  await page.getByTestId('scheme-levels').fill('4');
  const refusal = page.getByTestId('notice').filter({ hasText: 'The core refused' });
  await expect(refusal).toContainText("the mask's weights are too large");
  await page.getByTestId('param-value').fill('1/16');
  await page.getByTestId('param-value').press('Enter');
  await expect(panel.getByTestId('smoothness-class')).toHaveAttribute('data-class', /^C\^1/);
  await expect(refusal).toHaveCount(0);
  await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 2 ** 4));
  await page.reload();
  await expect(page.getByTestId('notice')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('a value at which the core would not refine the picture is refused: picture, link and undo stay', async ({
  page,
}) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  await expect(page.getByTestId('undo')).toBeDisabled();
  const value = page.getByTestId('param-value');
  const control = page.getByTestId('param-control');
  for (const typed of ['1e308', '1e400']) {
    await value.fill(typed);
    await value.press('Enter');
    const notice = control.getByTestId('notice');
    await expect(notice).toContainText(`At w = ${typed} the mask's weights are too large`);
    await expect(notice).toContainText('overflow');
    await expect(notice).toContainText('It stays 1/16.');
    await expect(value).toHaveValue('1/16');
  }
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  await expect(page.getByTestId('notice').filter({ hasText: 'The core refused' })).toHaveCount(0);
  await page.waitForTimeout(800); // the link is written within about 500 ms: it must still say 1/16
  expect(param(page, 'pv')).toBe('1/16');
  await expect(page.getByTestId('undo')).toBeDisabled();
  // A value the core takes is an edit as before.
  await value.fill('1/8');
  await value.press('Enter');
  await expect.poll(() => param(page, 'pv')).toBe('1/8');
  await expect(control.getByTestId('notice')).toHaveCount(0);
  await expect(page.getByTestId('undo')).toBeEnabled();
  expect(errors).toEqual([]);
});

test('the 3D curve is asked too: a level or a value at which its points would overflow is refused', async ({
  page,
}) => {
  // DLG's tension mask grows the points by about 4w a level: at w = 1e55 the unit-radius curve has
  // room for 5 levels, not 6; the 2D picture's 4 levels of points within 10 fit either way.
  const errors = watch(page);
  await page.goto(`./?view=3d&curve=viviani&n=8&L=1,2,5&${TENSION}&src=mask&pv=1e55`);
  await expect(refined(page)).toHaveAttribute('data-point-count', String(8 * 2 ** 5));
  // From level 3 its points (about 1e165) have squared distances past the doubles: said so, and the
  // log plot keeps a few grid lines (one a decade, to Infinity, froze the tab).
  await expect(page.getByTestId('error-table')).toContainText('too large to measure');
  expect(await page.getByTestId('error-plot').locator('line').count()).toBeLessThan(20);
  await page.getByTestId('space-level-6').click(); // refused: check() would insist it stays ticked
  const notice = page.getByTestId('notice').filter({ hasText: 'the 3D curve 6 levels' });
  await expect(notice).toContainText("At w = 1e55 the mask's weights are too large to refine the 3D curve 6 levels");
  await expect(page.getByTestId('space-level-6')).not.toBeChecked();
  await expect(refined(page)).toHaveAttribute('data-point-count', String(8 * 2 ** 5));
  expect(param(page, 'L')).toBe('1,2,5');
  // A value the 2D picture takes but the curve's 5 levels do not: refused, the value kept.
  const value = page.getByTestId('param-value');
  await value.fill('1e70');
  await value.press('Enter');
  await expect(page.getByTestId('param-control').getByTestId('notice')).toContainText(
    "At w = 1e70 the mask's weights are too large to refine the 3D curve 5 levels",
  );
  await expect(value).toHaveValue('1e55');
  await expect(page.getByTestId('notice').filter({ hasText: 'No refinement' })).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('a link whose mask the core refuses draws the family, says why once, and keeps the mask', async ({ page }) => {
  const errors = watch(page);
  const cases: [string, string, RegExp][] = [
    ['um=1,1,1&ua=2', '1, 1, 1', /sum to 3, not to the arity 2/],
    [TENSION, '-w, 0, 1/2+w, 1, 1/2+w, 0, -w', /parameter w and no value/],
    [`${TENSION}&pv=1e308`, '-w, 0, 1/2+w, 1, 1/2+w, 0, -w', /At w = 1e308 the mask's weights are too large/],
    ['um=1e400,1&ua=2', '1e400, 1', /sum to 1\.00000000000…e400, not to the arity 2/],
  ];
  for (const [q, coefficients, why] of cases) {
    await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${q}&src=mask`);
    // The family (a = 3) is drawn, and every readout says so.
    await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 3 ** 3));
    await expect(page.getByTestId('drawn-scheme')).toHaveText('Every view draws the 3-point scheme with a = 3.');
    await expect(page.getByTestId('mask-draw')).not.toBeChecked();
    await expect(page.getByTestId('scheme-name')).toHaveText('The ternary 3-point scheme');
    await expect(page.locator('[data-testid="level-count"][data-level="3"]')).toHaveAttribute('data-count', '108');
    // One notice says why, with its numbers shortened, and it can be dismissed.
    const said = page.getByTestId('notice').filter({ hasText: why });
    await expect(said).toHaveCount(1);
    await expect(said).toContainText('Drawing the 3-point scheme with a = 3 instead; the mask stays in the editor.');
    expect((await said.innerText()).length).toBeLessThan(500);
    await expect(page.getByTestId('notice').filter({ hasText: /The core refused|was not analysed/ })).toHaveCount(0);
    await said.getByTestId('dismiss-notice').click();
    await expect(said).toHaveCount(0);
    // The mask stays in the editor and the link, to be corrected; the link no longer asks to draw it.
    await expect(page.getByTestId('mask-coefficients')).toHaveValue(coefficients);
    await expect.poll(() => param(page, 'src')).toBeNull();
    expect(param(page, 'um')).not.toBeNull();
  }
  expect(errors).toEqual([]);
});

/** A square drawn with Chaikin's mask; the editor's coefficient field, holding that mask. */
async function openChaikin(page: Page): Promise<Locator> {
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${CHAIKIN}&src=mask`);
  const coefficients = page.getByTestId('mask-coefficients');
  await expect(coefficients).toHaveValue('1/4, 3/4, 3/4, 1/4');
  return coefficients;
}

test('a new mask in the editor is an edit: undo brings back the one it replaced', async ({ page }) => {
  const errors = watch(page);
  const coefficients = await openChaikin(page);
  await coefficients.fill('1/8, 1/2, 3/4, 1/2, 1/8');
  await page.getByTestId('mask-analyse').click();
  await expect.poll(() => param(page, 'um')).toBe('1/8,1/2,3/4,1/2,1/8');
  await page.getByTestId('undo').click();
  await expect.poll(() => param(page, 'um')).toBe('1/4,3/4,3/4,1/4');
  await expect(coefficients).toHaveValue('1/4, 3/4, 3/4, 1/4');
  await page.getByTestId('redo').click();
  await expect.poll(() => param(page, 'um')).toBe('1/8,1/2,3/4,1/2,1/8');
  expect(errors).toEqual([]);
});

test('Clear empties the editor as it empties the link, and undo brings both back', async ({ page }) => {
  const errors = watch(page);
  const coefficients = await openChaikin(page);
  await page.getByTestId('mask-clear').click();
  await expect.poll(() => param(page, 'um')).toBeNull();
  await expect(coefficients).toHaveValue('');
  await page.getByTestId('undo').click();
  await expect.poll(() => param(page, 'um')).toBe('1/4,3/4,3/4,1/4');
  await expect(coefficients).toHaveValue('1/4, 3/4, 3/4, 1/4');
  expect(errors).toEqual([]);
});

async function runSweep(page: Page, count: number): Promise<void> {
  const sweep = page.getByTestId('sweep');
  await expect(sweep).toBeVisible();
  await page.getByTestId('sweep-count').fill(String(count));
  await page.getByTestId('sweep-run').click();
  await expect(sweep).toHaveAttribute('data-state', 'done', { timeout: 25_000 });
}

const regions = (page: Page) =>
  page
    .getByTestId('sweep-region')
    .evaluateAll((els) =>
      els.map((e) => [
        Number(e.getAttribute('data-continuity')),
        Number(e.getAttribute('data-from')),
        Number(e.getAttribute('data-to')),
      ]),
    );

/** Each region's certified continuity and kind: "1 settled", "0 open" (C^1 neither proven nor refuted). */
const regionKinds = (page: Page) =>
  page
    .getByTestId('sweep-region')
    .evaluateAll((els) => els.map((e) => `${e.getAttribute('data-continuity')} ${e.getAttribute('data-kind')}`));

/** Each located change of the certified class: its bracket and whether the class itself changes there. */
const boundaryMarks = (page: Page) =>
  page.getByTestId('sweep-boundary').evaluateAll((els) =>
    els.map((e) => ({
      low: e.getAttribute('data-low') ?? '',
      high: e.getAttribute('data-high') ?? '',
      proven: e.getAttribute('data-proven'),
    })),
  );

test('the sweep of the 4-point scheme shows its C^1 range and the published bound 0.19273', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  await runSweep(page, 21);
  await expect(page.getByTestId('sweep-progress')).toHaveAttribute('value', '21');
  const boundaries = await boundaryMarks(page);
  // The upper end of C^1, located to 1e-4, holds w* = 0.1927292... and is proven on both sides.
  const upper = boundaries.find((b) => fraction(b.low) > 0.1);
  expect(upper).toBeDefined();
  expect(fraction(upper!.low)).toBeLessThan(0.19273);
  expect(fraction(upper!.high)).toBeGreaterThan(0.19272);
  expect(fraction(upper!.high) - fraction(upper!.low)).toBeLessThanOrEqual(1e-4);
  expect(upper!.proven).toBe('true');
  // At 0 (the hat function, C^0, not C^1) the class changes too, and that is proven as well: the
  // scheme is C^1 for every 0 < w < w*, and the core proves it from the first bisection step above 0.
  const start = boundaries.find((b) => fraction(b.high) < 0.01);
  expect([start?.low, start?.proven]).toEqual(['0', 'true']);
  const items = page.getByTestId('sweep-boundaries').locator('li');
  await expect(items).toHaveCount(2);
  await expect(items.and(page.locator('[data-proven="true"]'))).toHaveCount(2);
  await expect(items.first()).toHaveText(/^C⁰ \| C¹ between 0 and /);
  await expect(items.nth(1)).toHaveText(/^C¹ \| C⁰ between /);
  await expect(page.getByTestId('sweep-status')).toContainText('2 class boundaries located');
  const c1 = (await regions(page)).filter(([c]) => c === 1);
  expect(c1.length).toBeGreaterThan(0);
  expect(Math.max(...c1.map(([, , to]) => to))).toBeCloseTo(0.19273, 3);
  expect(await regionKinds(page)).toEqual(['0 settled', '1 settled', '0 settled']);
  await expect(page.getByTestId('sweep-reference')).toHaveCount(2);
  await expect(page.getByTestId('sweep-reference').nth(1)).toHaveAttribute('data-x', '0.19273');
  // In the plot's right half the label reads leftwards from its line, inside the frame.
  await expect(page.getByTestId('sweep-reference').nth(1).locator('text')).toHaveAttribute('text-anchor', 'end');
  await expect(page.getByTestId('sweep-reference').nth(0).locator('text')).toHaveAttribute('text-anchor', 'start');
  // A click on the plot sets the parameter.
  const hit = page.getByTestId('sweep-hit');
  const box = (await hit.boundingBox())!;
  await hit.click({ position: { x: box.width * 0.75, y: box.height / 2 } });
  await expect.poll(() => Number(param(page, 'pv'))).toBeGreaterThan(0.1);
  expect(errors).toEqual([]);
});

test('the sweep of the ternary 4-point family shows the C^2 range (1/15, 1/9)', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&${SQUARE}&${TERNARY}&src=mask&pv=1/11`);
  await runSweep(page, 13);
  const c2 = (await regions(page)).filter(([c]) => c >= 2);
  expect(c2.length).toBe(1);
  expect(c2[0][1]).toBeCloseTo(1 / 15, 3);
  expect(c2[0][2]).toBeCloseTo(1 / 9, 3);
  // Both ends are proven class boundaries ("C^1, not C^2" beside "C^2, not C^3"), every region settled.
  expect((await boundaryMarks(page)).map((b) => b.proven)).toEqual(['true', 'true']);
  expect(await regionKinds(page)).toEqual(['1 settled', '2 settled', '1 settled']);
  await expect(page.getByTestId('sweep-boundaries').locator('li').first()).toHaveText(/^C¹ \| C² between /);
  expect(errors).toEqual([]);
});

test('a range holding no published value marks none; one wider than the doubles is refused', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&${SQUARE}&${TENSION}&src=mask&pv=1/16&pr=1/4,1/2`);
  await runSweep(page, 3);
  // 0 and 0.19273 lie outside [1/4, 1/2]: their lines and labels were drawn past the frame.
  await expect(page.getByTestId('sweep-plot')).toBeVisible();
  await expect(page.getByTestId('sweep-reference')).toHaveCount(0);
  // Each end is a double, their span is not: the plot's scale would be NaN.
  await page.goto(`./?view=2d&${SQUARE}&${TENSION}&src=mask&pv=1/16&pr=-1e308,1e308`);
  await page.getByTestId('sweep-count').fill('5');
  await page.getByTestId('sweep-run').click();
  await expect(page.getByTestId('sweep').getByTestId('notice')).toContainText('the range is wider than 1.8e308');
  expect(errors).toEqual([]);
});

test('a sweep can be cancelled, and a range of more than 10,000 values is refused', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&${SQUARE}&${TENSION}&src=mask&pv=1/16`);
  await page.getByTestId('sweep-count').fill('10001');
  await page.getByTestId('sweep-run').click();
  await expect(page.getByTestId('sweep').getByTestId('notice')).toContainText('from 2 to 10,000');
  await page.getByTestId('sweep-count').fill('2000');
  await page.getByTestId('sweep-run').click();
  await expect(page.getByTestId('sweep')).toHaveAttribute('data-state', 'running');
  await page.getByTestId('sweep-cancel').click();
  await expect(page.getByTestId('sweep')).toHaveAttribute('data-state', 'done');
  await expect(page.getByTestId('sweep-status')).toContainText('Cancelled');
  // The page still answers: the slider moves the curve.
  await page.getByTestId('param-value').fill('0.1');
  await page.getByTestId('param-value').press('Enter');
  await expect.poll(() => param(page, 'pv')).toBe('0.1');
  expect(errors).toEqual([]);
});

test('hostile masks and values in the URL: a notice, the family drawn, nothing thrown', async ({ page }) => {
  const errors = watch(page);
  for (const q of [
    `${SQUARE}&um=1,%3Cscript%3E&ua=2&src=mask`,
    `${SQUARE}&${TENSION}&src=mask&pv=1/0`,
    `${SQUARE}&${TENSION}&src=mask&pv=${'9'.repeat(200)}`,
    `${SQUARE}&um=w,t,1&ua=2&src=mask&pv=1`,
    `${SQUARE}&um=${'1,'.repeat(500)}1&ua=2&src=mask`,
    `${SQUARE}&src=%00`,
  ]) {
    await page.goto(`./?view=2d&lv=2&closed=1&${q}`);
    await expect(refined(page)).toHaveAttribute('data-point-count', /\d+/);
    await expect(page.getByTestId('notice').first()).toBeVisible();
  }
  expect(errors).toEqual([]);
});

test('a link with a bad uf or ua keeps the coefficients in the editor, the bad field at its default', async ({
  page,
}) => {
  const errors = watch(page);
  await page.goto('./?view=3d&um=1/4,3/4,3/4,1/4&ua=2&uf=99999999999&src=mask');
  const notice = page.locator('#notices [data-testid="notice"]');
  await expect(notice).toContainText(
    'uf: the first index 99999999999 is outside the range allowed, -100000 to 100000; using the default (centred)',
  );
  await expect(notice).not.toContainText('not a whole number');
  // The coefficients stay, centred: Chaikin's mask is drawn (8 control points doubled 4 times at L = 4).
  await expect(page.getByTestId('mask-coefficients')).toHaveValue('1/4, 3/4, 3/4, 1/4');
  await expect(page.getByTestId('mask-first')).toHaveValue('');
  await expect(page.getByTestId('mask-draw')).toBeChecked();
  await expect(refined(page)).toHaveAttribute('data-point-count', String(8 * 2 ** 4));
  // A bad arity: the family's a is used for it, the coefficients stay in the editor.
  await page.goto(`./?view=2d&lv=2&closed=1&${SQUARE}&um=1/4,3/4,3/4,1/4&ua=x&uf=-1`);
  await expect(notice.filter({ hasText: 'ua:' })).toContainText('the arity "x" is not a whole number; using a = 3');
  await expect(page.getByTestId('mask-coefficients')).toHaveValue('1/4, 3/4, 3/4, 1/4');
  await expect(page.getByTestId('mask-arity')).toHaveValue('3');
  expect(errors).toEqual([]);
});

test('hostile masks in the editor: the coefficient and the character are named; the picture and undo stay', async ({
  page,
}) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}&${CHAIKIN}&src=mask`);
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  const editor = page.getByTestId('mask-editor');
  await page.getByTestId('mask-coefficients').fill('1/4, 3/4, 1/2+*w, 1/4');
  await page.getByTestId('mask-analyse').click();
  await expect(editor.getByTestId('notice')).toContainText('coefficient 3');
  await expect(editor.getByTestId('notice')).toContainText('character 5');
  await page.getByTestId('mask-coefficients').fill('1/4, 3/4, 3/4, 1/4#');
  await page.getByTestId('mask-analyse').click();
  await expect(editor.getByTestId('notice')).toContainText('character 4 ("#")');
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  expect(param(page, 'um')).toBe('1/4,3/4,3/4,1/4');
  // A mask of large arity over the point budget at this level: refused, the picture stays.
  await page.getByTestId('mask-arity').fill('1000');
  await page.getByTestId('mask-coefficients').fill(Array(1000).fill('1').join(','));
  await page.getByTestId('mask-analyse').click();
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  expect(errors).toEqual([]);
});

test('the library draws Chaikin with its citation and link', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}`);
  const item = page.locator('[data-testid="library-item"][data-id="chaikin"]');
  await expect(item.getByTestId('library-citation')).toContainText('Chaikin (1974)');
  await expect(item.locator('a')).toHaveAttribute('href', 'https://doi.org/10.1016/0146-664X(74)90028-8');
  await item.getByTestId('library-chaikin').click();
  await expect(refined(page)).toHaveAttribute('data-point-count', '32');
  await expect.poll(() => param(page, 'src')).toBe('mask');
  // The B-spline of any degree: the cubic at a = 3.
  await page.getByTestId('bspline-arity').fill('3');
  await page.getByTestId('bspline-degree').fill('3');
  await page.getByTestId('library-b-spline').click();
  await expect(refined(page)).toHaveAttribute('data-point-count', String(4 * 27));
  expect(errors).toEqual([]);
});

test('a hovered point of the mask shows its stencil with the exact weights', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=1&closed=1&${SQUARE}&vb=-1,-1,4,4&${CHAIKIN}&src=mask`);
  await expect(refined(page)).toHaveAttribute('data-point-count', '8');
  const svg = page.getByTestId('playground-svg');
  await expect(svg).toHaveAttribute('data-view', /,/);
  const [k, tx, ty] = (await svg.getAttribute('data-view'))!.split(',').map(Number);
  const box = (await svg.boundingBox())!;
  // Chaikin's point between P0 = (0, 0) and P1 = (3, 0), a quarter of the way: 3/4 P0 + 1/4 P1.
  await page.mouse.move(box.x + tx + k * 0.75, box.y + ty - k * 0);
  const formula = page.getByTestId('stencil-formula');
  await expect(formula).toContainText('3/4 · control point 0');
  await expect(formula).toContainText('1/4 · control point 1');
  expect(errors).toEqual([]);
});

test('Daubechies D4 as printed decimals: snapped, with a notice of what was imposed', async ({ page }) => {
  const errors = watch(page);
  await page.goto(`./?view=2d&lv=3&closed=1&${SQUARE}`);
  await page.getByTestId('library-daubechies-d4').click();
  const analysis = page.getByTestId('smoothness');
  await expect(analysis).toHaveAttribute('data-source', 'mask');
  await expect(analysis).toHaveAttribute('data-state', 'ready');
  await expect(analysis.getByTestId('snap-notice')).toContainText('2 sum rules');
  await expect(analysis.getByTestId('snap-notice')).toContainText(
    'miss the sum a and sum rules 1 and 2 only by rounding',
  );
  await expect(analysis.locator('[data-fact="holder"]')).toContainText('0.55');
  expect(errors).toEqual([]);
});

test('decimals that sum to a exactly: the notice says only the sum rule they missed was imposed', async ({ page }) => {
  const errors = watch(page);
  // 1/3, 2/3, 1, 2/3, 1/3 to 12 digits: the sum is exactly 3 and sum rule 1 holds; sum rule 2 only to rounding.
  await page.goto('./?view=scaling&src=mask&um=0.333333333333,0.666666666667,1,0.666666666667,0.333333333333&ua=3');
  const analysis = page.getByTestId('smoothness');
  await expect(analysis).toHaveAttribute('data-state', 'ready');
  const notice = analysis.getByTestId('snap-notice');
  await expect(notice).toContainText('The decimals sum to a exactly and satisfy sum rule 1 as typed');
  await expect(notice).toContainText('sum rule 2 holds only to rounding, so it was imposed');
  await expect(notice).toContainText('2 sum rules (1 as typed)');
  await expect(notice).not.toContainText('normalisation');
  expect(errors).toEqual([]);
});
