// Shared helpers for the 2D playground's browser tests.
import { expect, type Page } from '@playwright/test';

export { manyPolygons } from '../fixtures/polygons';

export const SQUARE = 'p=0,0;3,0;3,3;0,3';

/** Opens the page at a query and waits until the refined curve is drawn. */
export async function open(page: Page, query = ''): Promise<string[]> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('dialog', (d) => {
    errors.push(`dialog: ${d.message()}`);
    void d.dismiss();
  });
  await page.goto(`./${query ? `?${query}` : ''}`);
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', /\d+/);
  await expect(page.getByTestId('playground-svg')).toHaveAttribute('data-view', /,/);
  return errors;
}

/** Page coordinates of a world point, from the view map the SVG layer publishes. */
export async function screen(page: Page, wx: number, wy: number): Promise<{ x: number; y: number }> {
  const svg = page.getByTestId('playground-svg');
  const [k, tx, ty] = (await svg.getAttribute('data-view'))!.split(',').map(Number);
  const box = (await svg.boundingBox())!;
  return { x: box.x + tx + k * wx, y: box.y + ty - k * wy };
}

export async function clickWorld(page: Page, wx: number, wy: number): Promise<void> {
  const p = await screen(page, wx, wy);
  await page.mouse.click(p.x, p.y);
}

export async function pointCount(page: Page): Promise<number> {
  return Number(await page.getByTestId('refined-curve').getAttribute('data-point-count'));
}

/** The control points as [x, y] from their data attributes. */
export async function controlPoints(page: Page): Promise<[number, number][]> {
  return page
    .getByTestId('control-point')
    .evaluateAll((els) =>
      els.map((e) => [Number(e.getAttribute('data-x')), Number(e.getAttribute('data-y'))] as [number, number]),
    );
}

/** Waits for the URL (updated with replaceState, throttled) to contain a parameter value. */
export async function urlHas(page: Page, param: string, value: string | RegExp): Promise<void> {
  await expect
    .poll(() => new URL(page.url()).searchParams.get(param) ?? '', { timeout: 3000 })
    .toMatch(typeof value === 'string' ? new RegExp(`^${value.replace(/[.*+?^${}()|[\]\\]/g, '\\$&')}$`) : value);
}
