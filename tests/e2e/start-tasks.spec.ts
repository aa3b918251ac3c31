// How a link's start is cut into tasks (no task over 100 ms on the main thread): counted in work per
// task (a mutation observer's delivery is one task's changes), never timed.
import { expect, type Page, test } from '@playwright/test';

/** The canvases (by data-level) whose size was set in each delivery: a panel's first draw sets it. */
async function watchPanelDraws(page: Page): Promise<() => Promise<string[][]>> {
  await page.addInitScript(() => {
    const w = window as unknown as { __drawn: string[][] };
    w.__drawn = [];
    new MutationObserver((records) => {
      const levels = new Set<string>();
      for (const r of records) {
        const el = r.target as Element;
        if (el.tagName === 'CANVAS' && el.hasAttribute('data-level')) levels.add(el.getAttribute('data-level') ?? '');
      }
      if (levels.size > 0) w.__drawn.push([...levels]);
    }).observe(document, { attributes: true, attributeFilter: ['width', 'height'], subtree: true });
  });
  return () => page.evaluate(() => (window as unknown as { __drawn: string[][] }).__drawn);
}

test('a 3D link draws its first picture a panel a task, the control polygon first', async ({ page }) => {
  // Its four panels drawn in one frame, with the page's first layout and paint, were a 100 ms task.
  const drawn = await watchPanelDraws(page);
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto('./?view=3d&curve=viviani');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  await expect.poll(async () => (await drawn()).flat().length).toBe(4);
  expect(await drawn()).toEqual([['0'], ['1'], ['2'], ['4']]);
  // Every panel is drawn: none is left blank (a drawn canvas has pixels other than white).
  const inked = await page.locator('canvas[data-level]').evaluateAll((cs) =>
    (cs as HTMLCanvasElement[]).map((c) => {
      const d = c.getContext('2d')?.getImageData(0, 0, c.width, c.height).data ?? [];
      for (let i = 0; i < d.length; i += 4) if (d[i] < 200) return true;
      return false;
    }),
  );
  expect(inked).toEqual([true, true, true, true]);
  expect(errors).toEqual([]);
});
