// The control points of a large paste or link: their circles are made a batch per task (one task
// making 2,000 SVG elements, with their style and layout, froze the page), they come in Tab order,
// and the ones made last work like the first: click, keys, drag, double-click, the stencil.
import { expect, type Page, test } from '@playwright/test';
import { NEW_HANDLES_PER_TASK } from '../../web/src/playground/handle-batch';
import { bigPolygon } from '../fixtures/polygons';
import { controlPoints, manyPolygons, screen } from './playground.helpers';

/**
 * Counts the control-point circles added to the page per mutation-observer delivery: one delivery
 * holds what one task (or one animation-frame callback) did.
 */
function countBatches(): void {
  const w = window as unknown as { __batches: number[] };
  w.__batches = [];
  new MutationObserver((records) => {
    let n = 0;
    for (const r of records)
      for (const node of r.addedNodes) if ((node as Element).getAttribute?.('data-testid') === 'control-point') n++;
    if (n > 0) w.__batches.push(n);
  }).observe(document, { childList: true, subtree: true });
}

const batches = (page: Page): Promise<number[]> =>
  page.evaluate(() => (window as unknown as { __batches: number[] }).__batches);

async function allMade(page: Page, count: number): Promise<void> {
  await expect(page.getByTestId('control-point')).toHaveCount(count, { timeout: 30_000 });
  await expect(page.locator('.handles')).not.toHaveAttribute('data-pending', 'true');
}

test('a paste of 1,984 points makes their circles a batch per task, in Tab order, and the last ones work', async ({
  page,
}) => {
  test.setTimeout(90_000);
  await page.goto('./?view=2d&pts=3&a=3&lv=1&closed=1&p=0,0;1,0;1,1');
  await expect(page.getByTestId('control-point')).toHaveCount(3);
  await page.evaluate(countBatches);
  await page.getByTestId('import-text').fill(manyPolygons());
  await page.getByTestId('import-apply').click();
  await allMade(page, 64 * 31);
  const made = await batches(page);
  expect(Math.max(...made)).toBeLessThanOrEqual(NEW_HANDLES_PER_TASK);
  expect(made.reduce((a, b) => a + b, 0)).toBe(64 * 31 - 3);

  // The DOM order is the Tab order: polygon by polygon, point by point.
  const keys = await page.getByTestId('control-point').evaluateAll((els) => els.map((e) => e.getAttribute('data-key')));
  expect(keys).toEqual(Array.from({ length: 64 * 31 }, (_, i) => `${Math.floor(i / 31)}:${i % 31}`));

  // The last circle made: click selects it, the arrow keys move it, Delete removes it.
  const last = page.locator('[data-key="63:30"]');
  await expect(last).toHaveAttribute('aria-label', /^Point 31 of 31, polygon 64, at /);
  await last.click();
  await expect(last).toHaveAttribute('aria-pressed', 'true');
  await expect(last).toHaveClass(/selected/);
  const x0 = Number(await last.getAttribute('data-x'));
  await last.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => Number(await last.getAttribute('data-x'))).toBeGreaterThan(x0);
  await page.keyboard.press('Delete');
  await allMade(page, 64 * 31 - 1);
  await expect(page.locator('[data-key="63:30"]')).toHaveCount(0);

  // Double-click removes one; a drag moves one. (At this zoom a polygon's circles overlap: the
  // last of each is on top.)
  await page.locator('[data-key="62:30"]').dblclick();
  await allMade(page, 64 * 31 - 2);
  const before = (await controlPoints(page))[61 * 31 + 30];
  const handle = (await page.locator('[data-key="61:30"]').boundingBox())!;
  await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
  await page.mouse.down();
  await page.mouse.move(handle.x + 40, handle.y + 30, { steps: 4 });
  await page.mouse.up();
  await expect.poll(async () => (await controlPoints(page))[61 * 31 + 30][0]).toBeGreaterThan(before[0]);
});

test('the stencil of a refined point lights up its control points in a late batch', async ({ page }) => {
  test.setTimeout(90_000);
  await page.goto('./?view=2d&pts=3&a=3&lv=1&closed=1&p=0,0;1,0;1,1');
  await page.getByTestId('import-text').fill(manyPolygons());
  await page.getByTestId('import-apply').click();
  await allMade(page, 64 * 31);
  // Polygon 64 is a 31-gon on the unit circle about (21, 21); a = 3 puts a new level-1 point about
  // a third of the way from its control point 0 to its control point 1.
  await page.locator('[data-key="63:0"]').scrollIntoViewIfNeeded(); // the import box scrolled the page
  const t = (2 * Math.PI) / 93;
  const p = await screen(page, 21 + Math.cos(t), 21 + Math.sin(t));
  await page.mouse.move(p.x, p.y);
  await expect(page.getByTestId('stencil-point')).toHaveCount(3);
  await expect(page.locator('.handles circle.in-stencil')).toHaveCount(3);
  const lit = await page
    .locator('.handles circle.in-stencil')
    .evaluateAll((els) => els.map((e) => e.getAttribute('data-shape')));
  expect(lit).toEqual(['63', '63', '63']);
});

/** Counts the control-point circles made inside animation-frame callbacks (the frames' own tasks). */
function countCirclesInFrames(): void {
  const w = window as unknown as { __inFrames: number };
  w.__inFrames = 0;
  const circles = () => document.querySelectorAll('[data-testid="control-point"]').length;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      const before = circles();
      cb(t);
      w.__inFrames += Math.max(0, circles() - before);
    });
}

test('a 2,000-point link makes its circles a batch per task while it loads, none in a frame', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('./?view=2d&pts=3&a=3&lv=1&p=0,0;1,0;1,1');
  await page.getByTestId('import-text').fill(bigPolygon());
  await page.getByTestId('import-apply').click();
  await allMade(page, 2000);
  await expect.poll(() => page.url()).toContain('#z=');
  await page.waitForTimeout(400); // the throttled URL writer's last write
  const url = page.url();
  await page.addInitScript(countBatches);
  await page.addInitScript(countCirclesInFrames);
  await page.goto('about:blank');
  await page.goto(url);
  await allMade(page, 2000);
  const made = await batches(page);
  expect(Math.max(...made)).toBeLessThanOrEqual(NEW_HANDLES_PER_TASK);
  expect(made.reduce((a, b) => a + b, 0)).toBe(2000);
  // The frame that draws the first picture makes none of them: each batch is in the task after a frame.
  expect(await page.evaluate(() => (window as unknown as { __inFrames: number }).__inFrames)).toBe(0);
});
