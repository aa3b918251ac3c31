// What the views say and mark about a scheme that is not the family's: old-point squares only where
// the drawn scheme keeps points (Chaikin's keeps none), the 3D note worded by what is drawn, a bad
// lock entry that drops only itself, and a comparison or Fig. 3 construction that says why it draws
// nothing.
import { expect, type Page, test } from '@playwright/test';
import { download, open2d, watchErrors } from './classroom.helpers';

const S = 'view=2d&lv=3&closed=1&p=0,0;3,0;3,3;0,3';
const TESTER = 'view=2d&closed=1&p=0,0;4,3;8.5,0.8;4.5,-3';
const CHAIKIN = 'um=1/4,3/4,3/4,1/4&ua=2';
const DLG = 'um=-1/16,0,9/16,1,9/16,0,-1/16&ua=2';
const TENSION = 'um=-w,0,1/2%2Bw,1,1/2%2Bw,0,-w&ua=2&uf=-3';

/** The number of squares and circles of the SVG export's marks. */
async function exportedMarks(page: Page): Promise<{ squares: number; circles: number }> {
  const { text } = await download(page, 'export-svg');
  const d = (cls: string): string => new RegExp(`<path class="${cls}"[^>]* d="([^"]*)"`).exec(text)?.[1] ?? '';
  return { squares: d('old-points').split('v').length - 1, circles: d('new-points').split('A').length >> 1 };
}

test('Chaikin’s mask keeps no point: no old-point squares, every point a new one', async ({ page }) => {
  const errors = watchErrors(page);
  await open2d(page, `${TESTER}&lv=2&${CHAIKIN}&src=mask`);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '16');
  expect(await exportedMarks(page)).toEqual({ squares: 0, circles: 16 });
  // The 4-point mask keeps every second point, as the family's 4-point scheme does.
  await open2d(page, `${TESTER}&lv=2&${DLG}&src=mask`);
  expect(await exportedMarks(page)).toEqual({ squares: 8, circles: 8 });
  await open2d(page, `${TESTER}&lv=2&pts=4&a=2`);
  expect(await exportedMarks(page)).toEqual({ squares: 8, circles: 8 });
  expect(errors).toEqual([]);
});

test('the 3D accuracy note says whether the scheme drawn interpolates', async ({ page }) => {
  const errors = watchErrors(page);
  const note = page.getByTestId('space-error-note');
  await page.goto(`./?view=3d&curve=viviani&n=8&${CHAIKIN}&src=mask`);
  await expect(note).toContainText('The mask drawn does not interpolate');
  await expect(note).not.toContainText('The scheme drawn interpolates');
  // Chaikin's polygons stay about 0.16 from the exact curve at every level: no "falls" promised.
  await expect(note).toContainText('falling or not');
  await expect(note).not.toContainText('falls with the level');
  await page.goto('./?view=3d&curve=viviani&n=8');
  await expect(note).toContainText('The scheme drawn interpolates');
  await expect(note).toContainText('falls with the level as the chords straighten');
  expect(errors).toEqual([]);
});

test('a bad lock entry drops only itself: the mask stays locked, one notice names the typo', async ({ page }) => {
  const errors = watchErrors(page);
  await open2d(page, `${S}&${CHAIKIN}&lock=mask,arity,foo`);
  const notices = page.getByTestId('notice').filter({ hasText: 'lock:' });
  await expect(notices).toHaveCount(1);
  await expect(notices).toContainText('"foo" is not one of');
  await expect(notices).toContainText('locking arity, mask');
  await expect(page.getByTestId('mask-draw')).toBeDisabled();
  await expect(page.getByTestId('scheme-arity')).toBeDisabled();
  // A trailing comma is no entry: the lock holds and nothing is said.
  await open2d(page, `${S}&${CHAIKIN}&lock=mask,`);
  await expect(page.getByTestId('mask-draw')).toBeDisabled();
  await expect(page.getByTestId('notice').filter({ hasText: 'lock:' })).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('a comparison or construction that draws nothing says why', async ({ page }) => {
  const errors = watchErrors(page);
  const notice = (text: string) => page.getByTestId('notice').filter({ hasText: text });
  await open2d(page, `${S}&cmp=mask`);
  await expect(notice('the mask editor holds no mask')).toBeVisible();
  await open2d(page, `${S}&${TENSION}&cmp=mask&pv=1e300`);
  await expect(notice('The comparison is not drawn: the core refused your mask.')).toBeVisible();
  // Back to a value the core takes: the comparison is drawn and the notice is gone.
  await open2d(page, `${S}&${TENSION}&cmp=mask&pv=1/16`);
  await expect(notice('comparison is not drawn')).toHaveCount(0);
  await open2d(page, `${S}&${CHAIKIN}&src=mask&f3=0,1`);
  await expect(notice('The construction is not drawn: the views draw your mask')).toBeVisible();
  await expect(page.getByTestId('fig3-overlay')).toHaveCount(0);
  expect(errors).toEqual([]);
});

test('the analysis gives phi at the integers of a mask that does not interpolate, exactly', async ({ page }) => {
  // Chaikin's is the quadratic B-spline on [-1, 2]: a control point's limit is the midpoint of two.
  const errors = watchErrors(page);
  const panel = page.getByTestId('smoothness');
  await open2d(page, `${S}&${CHAIKIN}&src=mask`);
  await expect(panel.locator('[data-fact="phi-at-integers"]')).toHaveText('φ(0), φ(1) = 1/2, 1/2');
  await open2d(page, `${S}&${DLG}&src=mask`);
  await expect(panel.locator('[data-fact="holder"]')).toBeVisible();
  await expect(panel.locator('[data-fact="phi-at-integers"]')).toHaveCount(0);
  expect(errors).toEqual([]);
});
