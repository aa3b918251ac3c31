// Each view's code comes in a chunk of its own: a link's start loads only its view's code, the
// others' come once the view is up. Told apart by what the JavaScript the page fetched
// holds (a string only that view's code makes), not by chunk names, which the bundler picks.
import { expect, type Page, test } from '@playwright/test';

/** A string in the code of each view (and of the design panel), in no other module. */
const MARK = {
  '3d': 'space-view-root',
  scaling: 'scaling-arities',
  '2d': 'Click to add a point, click an edge',
  design: 'panel-section design',
} as const;
type Part = keyof typeof MARK;

/**
 * The code the page fetched, told apart by whether it was asked for before the link's view was in
 * the page (`#view-<name>`, made when the view is built): `early`, what the link's start needed;
 * `later`, the other views' code, fetched once the view is up so that they also open offline.
 */
function watchCode(page: Page, view: string): () => { early: Part[]; later: Part[] } {
  const early: string[] = [];
  const later: string[] = [];
  void page.route('**/*.js', async (route) => {
    const built = await page
      .locator(`#view-${view}`)
      .count()
      .catch(() => 0);
    const response = await route.fetch();
    (built > 0 ? later : early).push(await response.text());
    await route.fulfill({ response });
  });
  const parts = (code: string[]) => (Object.keys(MARK) as Part[]).filter((p) => code.some((c) => c.includes(MARK[p])));
  return () => ({ early: parts(early), later: parts(later) });
}

/** Serves the JavaScript once `hold` has seen its body: it may hold it back, or fail it (true). */
async function routeCode(page: Page, hold: (body: string) => Promise<boolean>): Promise<void> {
  await page.route('**/*.js', async (route) => {
    const response = await route.fetch();
    if (await hold(await response.text())) await route.abort('internetdisconnected');
    else await route.fulfill({ response });
  });
}

test('a scaling link starts without the 3D or 2D code, fetched after it; the 3D tab shows the 3D view', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  const loaded = watchCode(page, 'scaling');
  await page.goto('./?view=scaling&pts=3&a=3');
  await expect(page.getByTestId('scaling-arities')).toBeVisible();
  await expect(page.getByTestId('design')).toBeVisible();
  await expect.poll(() => loaded().later).toEqual(['3d', '2d']);
  expect(loaded().early).toEqual(['scaling', 'design']);
  await page.getByTestId('view-3d').click();
  await expect(page.getByTestId('refined-curve')).toBeVisible();
  await expect(page.locator('#view-scaling')).toBeHidden();
  expect(errors).toEqual([]);
});

test('a 3D link starts with the 3D view and nothing of the other views', async ({ page }) => {
  const loaded = watchCode(page, '3d');
  await page.goto('./?view=3d&curve=viviani');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  await expect(page.getByTestId('design')).toBeVisible();
  await expect.poll(() => loaded().later).toEqual(['scaling', '2d']);
  expect(loaded().early).toEqual(['3d', 'design']);
});

test('a 2D link starts with the playground and nothing of the other views; its shortcuts work', async ({ page }) => {
  const loaded = watchCode(page, '2d');
  await page.goto('./?view=2d');
  const curve = page.getByTestId('refined-curve');
  await expect(curve).toHaveAttribute('data-point-count', '1620');
  await expect(page.getByTestId('design')).toBeVisible();
  await expect.poll(() => loaded().later).toEqual(['3d', 'scaling']);
  expect(loaded().early).toEqual(['2d', 'design']);
  // The shortcuts reach the playground built from its chunk.
  const points = page.getByTestId('control-point');
  await expect(points).toHaveCount(20);
  await points.first().click();
  await page.keyboard.press('Delete');
  await expect(points).toHaveCount(19);
  await page.locator('body').click({ position: { x: 2, y: 2 } });
  await page.keyboard.press('Control+z');
  await expect(points).toHaveCount(20);
});

test('the view asked for last is shown, when the one asked for first arrives later', async ({ page }) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  let release = (): void => undefined;
  const held = new Promise<void>((resolve) => {
    release = resolve;
  });
  let heldBack = false;
  await routeCode(page, async (body) => {
    if (body.includes(MARK['3d'])) {
      heldBack = true;
      await held;
    }
    return false;
  });
  // Not waiting for the load event: it might wait for the code held back.
  await page.goto('./?view=3d&curve=viviani', { waitUntil: 'commit' });
  await expect.poll(() => heldBack).toBe(true);
  await page.getByTestId('view-scaling').click();
  await expect(page.getByTestId('scaling-arities')).toBeVisible();
  release();
  // The 3D view's code arrives (the page asks for nothing else), and is not shown.
  await expect(page.getByTestId('view-scaling')).toHaveAttribute('aria-pressed', 'true');
  await page.waitForLoadState('networkidle');
  await expect(page.locator('#view-3d')).toHaveCount(0);
  await expect(page.locator('#view-scaling')).toBeVisible();
  // Shown now, it is built from the code already here.
  await page.getByTestId('view-3d').click();
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  await expect(page.locator('#view-scaling')).toBeHidden();
  expect(errors).toEqual([]);
});

test('a view or the design panel whose code fails to load says so, and the rest of the page works', async ({
  page,
}) => {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await routeCode(page, async (body) => body.includes(MARK['3d']) || body.includes(MARK.design));
  await page.goto('./?view=3d&curve=viviani');
  const notices = page.getByTestId('notice');
  await expect(notices.filter({ hasText: 'The 3D curves view could not be loaded' })).toBeVisible();
  await expect(notices.filter({ hasText: 'The design panel could not be loaded' })).toBeVisible();
  // The other views still come.
  await page.getByTestId('view-scaling').click();
  await expect(page.getByTestId('scaling-arities')).toBeVisible();
  await expect(notices.filter({ hasText: 'The 3D curves view could not be loaded' })).toBeHidden();
  expect(errors).toEqual([]);
});
