// The picture drawn from the points the worker sends (reduced to the screen) against the picture
// drawn from every point, in Chromium: equal to within one pixel. Each page draws with the app's
// own code; the whole-levels page is the same app with the test switch that makes the worker send
// every point. Ink is compared both ways: every clearly inked pixel of one raster lies within one
// pixel of an inked pixel of the other.

import { type Browser, expect, type Page, test } from '@playwright/test';

// Ten control points; the 4-point scheme with a = 10 at level 5: a million refined points.
const CONTROL = Array.from({ length: 10 }, (_, i) => {
  const t = (2 * Math.PI * i) / 10;
  return `${(4 * Math.cos(t) + 0.6 * Math.cos(3 * t)).toFixed(3)},${(3 * Math.sin(t)).toFixed(3)}`;
}).join(';');
const MILLION = `?view=2d&pts=4&a=10&lv=5&closed=1&p=${CONTROL}`;

interface Raster {
  readonly width: number;
  readonly height: number;
  /** Ink of every pixel of the canvas, 0 to 255: its alpha (2D, on a clear canvas) or darkness (3D, on white). */
  readonly alpha: number[];
}

async function open(page: Page, link: string, whole: boolean): Promise<void> {
  await page.addInitScript((w) => {
    (window as unknown as { __asubTestWholeLevels: boolean }).__asubTestWholeLevels = w;
  }, whole);
  await page.goto(`./${link}`);
}

/** The 2D canvas once the worker's picture is drawn. */
async function curveRaster(page: Page, count = 1_000_000): Promise<Raster> {
  const curve = page.getByTestId('refined-curve');
  await expect(curve).toHaveAttribute('data-point-count', String(count));
  await expect(curve).not.toHaveAttribute('data-pictures', '0', { timeout: 30_000 });
  await expect(curve).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  return curve.evaluate((c: HTMLCanvasElement) => {
    const data = (c.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, c.width, c.height).data;
    return {
      width: c.width,
      height: c.height,
      alpha: Array.from({ length: data.length / 4 }, (_, i) => data[4 * i + 3]),
    };
  });
}

/** The finest 3D panel once the worker's picture is drawn: darkness against its white background. */
async function panelRaster(page: Page, count: number): Promise<Raster> {
  const panel = page.getByTestId('refined-curve');
  await expect(panel).toHaveAttribute('data-point-count', String(count), { timeout: 30_000 });
  await expect(page.getByTestId('space-view')).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  return panel.evaluate((c: HTMLCanvasElement) => {
    const data = (c.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, c.width, c.height).data;
    const dark = (i: number) => Math.round((765 - data[4 * i] - data[4 * i + 1] - data[4 * i + 2]) / 3);
    return { width: c.width, height: c.height, alpha: Array.from({ length: data.length / 4 }, (_, i) => dark(i)) };
  });
}

/** Pixels with alpha of at least `strong` in `a` that have no pixel with alpha >= `faint` in `b` within one pixel. */
function missing(a: Raster, b: Raster, strong = 128, faint = 16): number {
  const { width: w, height: h } = a;
  let count = 0;
  for (let y = 0; y < h; y++) {
    for (let x = 0; x < w; x++) {
      if (a.alpha[y * w + x] < strong) continue;
      let near = false;
      for (let dy = -1; dy <= 1 && !near; dy++) {
        for (let dx = -1; dx <= 1 && !near; dx++) {
          const [u, v] = [x + dx, y + dy];
          near = u >= 0 && v >= 0 && u < w && v < h && b.alpha[v * w + u] >= faint;
        }
      }
      if (!near) count++;
    }
  }
  return count;
}

function inked(r: Raster, strong = 128): number {
  return r.alpha.filter((a) => a >= strong).length;
}

/**
 * Opens `link` on two pages, one drawing what the worker reduced and one drawing every point, takes
 * `raster` of each and checks that each picture's ink lies within a pixel of the other's; returns
 * the two pages (open, for more checks; the caller closes them).
 */
async function compareWithWhole(
  browser: Browser,
  link: string,
  raster: (page: Page) => Promise<Raster>,
): Promise<{ reducedPage: Page; wholePage: Page }> {
  const reducedPage = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  const wholePage = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  await open(reducedPage, link, false);
  await open(wholePage, link, true);
  const reduced = await raster(reducedPage);
  const whole = await raster(wholePage);
  expect([reduced.width, reduced.height]).toEqual([whole.width, whole.height]);
  expect(inked(whole)).toBeGreaterThan(1000);
  expect(missing(reduced, whole)).toBe(0);
  expect(missing(whole, reduced)).toBe(0);
  return { reducedPage, wholePage };
}

async function closeAll(...pages: Page[]): Promise<void> {
  for (const p of pages) await p.close();
}

test.describe('the picture from reduced points', () => {
  test.describe.configure({ timeout: 90_000 });

  for (const [name, link] of [
    ['the whole curve, every level', MILLION],
    ['zoomed in on a part (most of it off screen)', `${MILLION}&vb=2.5,-1.5,4.5,0.5`],
  ] as const) {
    test(`equals the picture from all points to within a pixel: ${name}`, async ({ browser }) => {
      const { reducedPage, wholePage } = await compareWithWhole(browser, link, (p) => curveRaster(p));
      // The reduced page drew thousands of points of the million; the other, all of them.
      const drawn = Number(await reducedPage.getByTestId('refined-curve').getAttribute('data-drawn-points'));
      expect(drawn).toBeGreaterThan(10);
      expect(drawn).toBeLessThan(20_000);
      await expect(wholePage.getByTestId('refined-curve')).toHaveAttribute('data-drawn-points', '1000000');
      await closeAll(reducedPage, wholePage);
    });
  }
});

test('the 3D panel of a million points equals the picture from all of them to within a pixel', async ({ browser }) => {
  test.setTimeout(120_000);
  const link = '?view=3d&curve=baseball&n=64&pts=5&a=5&L=6';
  const { reducedPage, wholePage } = await compareWithWhole(browser, link, (p) => panelRaster(p, 64 * 5 ** 6));
  await closeAll(reducedPage, wholePage);
});

test('hover and stencil on a level the worker holds: the same point and rule as with every point on the page', async ({
  browser,
}) => {
  test.setTimeout(90_000);
  const shown: string[][] = [];
  for (const whole of [false, true]) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await open(page, MILLION, whole);
    await curveRaster(page);
    const svg = page.getByTestId('playground-svg');
    const [k, tx, ty] = ((await svg.getAttribute('data-view')) as string).split(',').map(Number);
    const box = (await svg.boundingBox()) as { x: number; y: number };
    // A little off the curve, between control points 0 and 1: the nearest of a million points.
    const t = (2 * Math.PI) / 20;
    const [wx, wy] = [4 * Math.cos(t) + 0.6 * Math.cos(3 * t), 3 * Math.sin(t)];
    await page.mouse.move(box.x + tx + k * wx + 2, box.y + ty - k * wy + 1);
    const formula = page.getByTestId('stencil-formula');
    await expect(formula).toContainText('level-4 point', { timeout: 10_000 });
    await expect(page.getByTestId('stencil-point')).toHaveCount(4);
    shown.push([
      // "Level 5, point i (polygon 1), a new point: ..." and the formula.
      (await formula.locator('..').textContent()) ?? '',
      ...(await page.locator('.stencil-weight').allTextContents()),
      ...(await page
        .locator('.stencil-coarse')
        .evaluateAll((cs) => cs.map((c) => `${c.getAttribute('cx')},${c.getAttribute('cy')}`))),
    ]);
    await page.close();
  }
  expect(shown[0][0]).toMatch(/^Level 5, point \d+ \(polygon 1\)/);
  expect(shown[0]).toEqual(shown[1]);
});

test.describe('a typed mask refines in the worker too (src=mask), drawn from reduced points', () => {
  test.describe.configure({ timeout: 120_000 });
  // Chaikin on 16 points at level 16 (2^20 points), and a 5-ary hat mask on a 3D panel of 64 * 5^6.
  const CHAIKIN = 'um=1/4,3/4,3/4,1/4&ua=2&uf=-1&src=mask';
  const HAT5 = 'um=1/5,2/5,3/5,4/5,1,4/5,3/5,2/5,1/5&ua=5&uf=-4&src=mask';
  const sixteen = Array.from({ length: 16 }, (_, i) => {
    const t = (2 * Math.PI * i) / 16;
    return `${(4 * Math.cos(t)).toFixed(3)},${(3 * Math.sin(t) + 0.5 * Math.sin(2 * t)).toFixed(3)}`;
  }).join(';');

  test('2D: the picture equals the one from all points to within a pixel', async ({ browser }) => {
    const link = `?view=2d&pts=4&a=2&lv=16&closed=1&p=${sixteen}&${CHAIKIN}`;
    const { reducedPage, wholePage } = await compareWithWhole(browser, link, (p) => curveRaster(p, 16 * 2 ** 16));
    const curve = reducedPage.getByTestId('refined-curve');
    await expect(reducedPage.getByTestId('readout-name')).toHaveText('your mask (a = 2)');
    expect(Number(await curve.getAttribute('data-worker-jobs'))).toBeGreaterThan(0);
    expect(Number(await curve.getAttribute('data-drawn-points'))).toBeLessThan(20_000);
    await closeAll(reducedPage, wholePage);
  });

  test('3D: a panel of a million points equals the one from all points to within a pixel', async ({ browser }) => {
    const link = `?view=3d&curve=baseball&n=64&L=6&${HAT5}`;
    const { reducedPage, wholePage } = await compareWithWhole(browser, link, (p) => panelRaster(p, 64 * 5 ** 6));
    const drawn = Number(await reducedPage.getByTestId('space-view').getAttribute('data-drawn-points'));
    expect(drawn).toBeGreaterThan(10);
    expect(drawn).toBeLessThan(64 * 5 ** 6);
    await closeAll(reducedPage, wholePage);
  });
});

test('fitting the view while zoomed in takes in the parts of the curve the worker left out', async ({ browser }) => {
  test.setTimeout(90_000);
  const fitted: string[] = [];
  // Only the finest level shown (the others, sent whole, reach as far): a million points, reduced.
  const finest = `${MILLION}&hide=1,2,3,4`;
  for (const link of [finest, `${finest}&vb=2.5,-1.5,4.5,0.5`]) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    await open(page, link, false);
    await curveRaster(page);
    const box = () => new URL(page.url()).searchParams.get('vb');
    // Before: the link's box, or the one fitted at load to the control points (the levels were not
    // there yet); the curve bulges beyond its control polygon, so fitting again changes it.
    const before = box();
    await page.getByTestId('fit-view').click();
    await expect.poll(box).not.toBe(before);
    fitted.push(box() as string);
    await page.close();
  }
  // The same box from the whole curve on screen as from a corner of it (most points off screen), to
  // within what the reduction and the box's rounding allow: half a pixel (at about 100 pixels a
  // unit) and a thousandth of the span. Without the box of what was left out the corner's fit
  // misses the curve's bulge beyond its control points (0.14 units here).
  const [whole, corner] = fitted.map((b) => b.split(',').map(Number));
  for (let i = 0; i < 4; i++) expect(Math.abs(corner[i] - whole[i])).toBeLessThanOrEqual(0.015);
});

test('a frame of a drag that copies the levels from their bitmap shows the picture drawn directly', async ({
  page,
}) => {
  await page.goto(`./${MILLION}`);
  const curve = page.getByTestId('refined-curve');
  await expect(curve).not.toHaveAttribute('data-pictures', '0', { timeout: 30_000 });
  await expect(curve).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  const box = (await page.getByTestId('control-point').first().boundingBox())!;
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  // In the page, frame by frame: press the point and move it; once the worker's levels for the
  // moved polygon are drawn, move it to the same place again. Until the worker answers that
  // request, a frame draws the same levels under the same polygon: from the bitmap.
  const copied = await page.evaluate(async ({ x, y }) => {
    const canvas = document.querySelector('[data-testid="refined-curve"]') as HTMLCanvasElement;
    const handle = document.querySelector('[data-testid="control-point"]') as Element;
    const fire = (type: string, on: EventTarget, cx: number, cy: number) =>
      on.dispatchEvent(
        new MouseEvent(type, { clientX: cx, clientY: cy, bubbles: true, cancelable: true, button: 0, view: window }),
      );
    const frame = () => new Promise((resolve) => requestAnimationFrame(resolve));
    fire('mousedown', handle, x, y);
    let pixels: number[] | null = null;
    for (let tries = 0; tries < 50 && pixels === null; tries++) {
      fire('mousemove', window, x + 20, y + 10);
      await frame(); // the app draws in this frame, before this callback
      if (canvas.dataset.levelsCopied === 'true') {
        const ctx = canvas.getContext('2d') as CanvasRenderingContext2D;
        pixels = Array.from(ctx.getImageData(0, 0, canvas.width, canvas.height).data);
      } else for (let i = 0; i < 200 && canvas.dataset.refining !== 'false'; i++) await frame();
    }
    fire('mouseup', window, x + 20, y + 10);
    return pixels;
  }, at);
  expect(copied, 'no frame of the drag copied its levels').not.toBeNull();
  // After the release the same polygon and levels are drawn directly.
  await expect(curve).toHaveAttribute('data-levels-copied', 'false');
  await expect(curve).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  const direct = await curve.evaluate((c: HTMLCanvasElement) =>
    Array.from((c.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, c.width, c.height).data),
  );
  expect(direct.length).toBe(copied!.length);
  // Compared as the canvas holds them, premultiplied by alpha: read back unpremultiplied, a faint
  // pixel's colour would magnify its rounding.
  const premultiplied = (px: number[], i: number) => (i % 4 === 3 ? px[i] : (px[i] * px[i - (i % 4) + 3]) / 255);
  let worst = 0;
  let inked = 0;
  for (let i = 0; i < direct.length; i++) {
    worst = Math.max(worst, Math.abs(premultiplied(direct, i) - premultiplied(copied!, i)));
    if (i % 4 === 3 && direct[i] > 128) inked++;
  }
  expect(inked, 'the direct picture shows the curve').toBeGreaterThan(1000);
  // Steps of rounding where a level is laid over the polygon, nothing more.
  expect(worst).toBeLessThanOrEqual(2);
});
