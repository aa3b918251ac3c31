// How a link's start is cut into tasks (no task over 100 ms on the main thread): counted in work per
// task (a mutation observer's delivery is one task's changes), never timed.
import { expect, type Page, test } from '@playwright/test';
import { bigPolygon } from '../fixtures/polygons';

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

/** Installed before the page's scripts: `window.__inAnimationFrame` is true while a frame callback runs. */
function markAnimationFrames(): void {
  const w = window as unknown as { __inAnimationFrame: boolean };
  w.__inAnimationFrame = false;
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      w.__inAnimationFrame = true;
      try {
        cb(t);
      } finally {
        w.__inAnimationFrame = false;
      }
    });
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

for (const width of [1280, 1700]) {
  test(`at ${width} px the 3D panels keep their size whatever the side column holds`, async ({ page }) => {
    // The side column took its content's width: a readout filled in after the first picture (a
    // wider number) moved it below the panels, which grew and were drawn a second time.
    await page.setViewportSize({ width, height: 900 });
    await page.goto('./?view=3d&curve=viviani');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    const sizes = () =>
      page.evaluate(() =>
        ['.space-panels', '.space-side', 'canvas[data-level]'].map((s) => document.querySelector(s)?.clientWidth),
      );
    const before = await sizes();
    await page.evaluate(() => {
      const wide = document.createElement('p');
      wide.textContent = '-1.2345678901234567e-300'.repeat(20);
      wide.style.whiteSpace = 'nowrap';
      document.querySelector('.space-side')?.prepend(wide);
    });
    // Two frames: a layout, and a redraw the layout would have asked for.
    await page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));
    expect(await sizes()).toEqual(before);
  });
}

test("a 3D link reads its canvases' sizes only in animation frames, never in the task that builds the view", async ({
  page,
}) => {
  // Read while the view was being built, before the browser had laid it out, a size forced that
  // layout into the view's first task (40 ms with a 256-point table).
  await page.addInitScript(markAnimationFrames);
  await page.addInitScript(() => {
    const w = window as unknown as { __outside: number; __inside: number };
    w.__outside = 0;
    w.__inside = 0;
    const inFrame = (): boolean => (window as unknown as { __inAnimationFrame: boolean }).__inAnimationFrame;
    const width = Object.getOwnPropertyDescriptor(Element.prototype, 'clientWidth') as PropertyDescriptor;
    Object.defineProperty(HTMLCanvasElement.prototype, 'clientWidth', {
      get(this: HTMLCanvasElement) {
        if (inFrame()) w.__inside++;
        else w.__outside++;
        return width.get?.call(this);
      },
    });
  });
  await page.goto('./?view=3d&curve=viviani&n=256&L=1,2,3,4,5,6,7&a=1001&pts=3');
  const view = page.getByTestId('space-view');
  // Level 1 (256,256 points) comes from the worker, for the panel's size; the finer ones are over the budget.
  await expect(view).not.toHaveAttribute('data-pictures', '0', { timeout: 30_000 });
  await expect(view).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '256256');
  const reads = await page.evaluate(() => {
    const w = window as unknown as { __outside: number; __inside: number };
    return { outside: w.__outside, inside: w.__inside };
  });
  expect(reads.inside).toBeGreaterThan(0);
  expect(reads.outside).toBe(0);
});

test("a 3D link's first picture is drawn in the tasks after its frames, not in the frames' own", async ({ page }) => {
  // Drawn in the animation frame, a panel of a = 1001 (20-40 ms) came on top of that frame's
  // style, layout and paint of the page still being built: tasks of 70-110 ms.
  await page.addInitScript(markAnimationFrames);
  await page.addInitScript(() => {
    const w = window as unknown as { __inFrame: number; __after: number };
    w.__inFrame = 0;
    w.__after = 0;
    const inFrame = (): boolean => (window as unknown as { __inAnimationFrame: boolean }).__inAnimationFrame;
    // A panel's first draw sets its canvas's size first (drawPanels): count where that happens.
    // Only the first: a later one is a redraw for a new size (the side column's readouts, which
    // come in tasks of their own, can change the panels' width), drawn in a frame as it should be.
    const sized = new WeakSet<HTMLCanvasElement>();
    const width = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, 'width') as PropertyDescriptor;
    Object.defineProperty(HTMLCanvasElement.prototype, 'width', {
      get(this: HTMLCanvasElement) {
        return width.get?.call(this);
      },
      set(this: HTMLCanvasElement, v: number) {
        if (this.hasAttribute('data-level') && !sized.has(this)) {
          sized.add(this);
          if (inFrame()) w.__inFrame++;
          else w.__after++;
        }
        width.set?.call(this, v);
      },
    });
  });
  await page.goto('./?view=3d&curve=viviani');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { __after: number }).__after))
    .toBeGreaterThanOrEqual(4);
  expect(await page.evaluate(() => (window as unknown as { __inFrame: number }).__inFrame)).toBe(0);
});

test('the task that builds the 3D view makes none of its point rows: they all come a batch a task after', async ({
  page,
}) => {
  // The first 64 rows of text fields were a quarter of that task (20 ms of 80).
  await page.addInitScript(() => {
    const w = window as unknown as { __rowsWithView: number; __rows: number };
    w.__rowsWithView = -1;
    w.__rows = 0;
    new MutationObserver((records) => {
      let rows = 0;
      let view = false;
      for (const r of records)
        for (const node of r.addedNodes) {
          if ((node as Element).tagName === 'TR' && (r.target as Element).tagName === 'TBODY') rows++;
          if ((node as Element).classList?.contains('space-view-root')) view = true;
        }
      w.__rows += rows;
      if (view) w.__rowsWithView = rows;
    }).observe(document, { childList: true, subtree: true });
  });
  await page.goto('./?view=3d&curve=viviani&n=256');
  await expect(page.getByLabel('point 255 z')).toHaveCount(1);
  await expect(page.getByLabel('point 0 x')).not.toHaveValue('');
  const seen = await page.evaluate(() => {
    const w = window as unknown as { __rowsWithView: number; __rows: number };
    return { withView: w.__rowsWithView, rows: w.__rows };
  });
  expect(seen).toEqual({ withView: 0, rows: 256 });
});

test('a scaling link computes its curves a task each after the view is built, then draws the plot', async ({
  page,
}) => {
  // The view, both cascades and the SVG of their 6,000-point curves were one task of 30-140 ms.
  // Every timer callback starts a numbered task; the observer notes the task the view's tab list
  // and the plot were added in.
  await page.addInitScript(() => {
    const w = window as unknown as { __task: number; __tabsTask: number; __plotTask: number };
    w.__task = 0;
    w.__tabsTask = -1;
    w.__plotTask = -1;
    const setTimer = window.setTimeout.bind(window);
    window.setTimeout = ((cb: TimerHandler, ms?: number, ...rest: unknown[]) =>
      setTimer(
        (...args: unknown[]) => {
          w.__task++;
          if (typeof cb === 'function') cb(...args);
        },
        ms,
        ...rest,
      )) as typeof window.setTimeout;
    new MutationObserver((records) => {
      for (const r of records)
        for (const node of r.addedNodes) {
          const el = node as Element;
          if (el.classList?.contains('scaling-tabs')) w.__tabsTask = w.__task;
          if (el.getAttribute?.('data-testid') === 'scaling-plot') w.__plotTask = w.__task;
        }
    }).observe(document, { childList: true, subtree: true });
  });
  await page.goto('./?view=scaling&pts=3&a=3&sa=5,7');
  await expect(page.getByTestId('scaling-plot')).toHaveAttribute('data-curves', '3');
  const seen = await page.evaluate(() => {
    const w = window as unknown as { __tabsTask: number; __plotTask: number };
    return { tabs: w.__tabsTask, plot: w.__plotTask };
  });
  expect(seen.tabs).toBeGreaterThan(0);
  // Three curves, a task each, then the plot in a task of its own.
  expect(seen.plot - seen.tabs).toBeGreaterThanOrEqual(4);
});

test("a link's first picture goes to the worker from 20,000 points; a later edit of it is refined on the page", async ({
  page,
}) => {
  test.setTimeout(120_000);
  // A 1,500-point polygon at level 3 (40,500 points: from 20,000 a first picture goes to the
  // worker, from 50,000 an edit): pasted into an open page, it is refined on the page.
  await page.goto('./?view=2d&pts=3&a=3&lv=3&p=0,0;1,0;1,1');
  await page.getByTestId('import-text').fill(bigPolygon(1500));
  await page.getByTestId('import-apply').click();
  const curve = page.getByTestId('refined-curve');
  await expect(curve).toHaveAttribute('data-point-count', '40500', { timeout: 30_000 });
  await expect.poll(() => page.url()).toContain('#z=');
  await page.waitForTimeout(400); // the throttled URL writer's last write
  const url = page.url();
  expect(await curve.getAttribute('data-worker-jobs')).toBe('0');

  // Opened as a link, the same picture is the view's first: the worker makes it.
  await page.goto('about:blank');
  await page.goto(url);
  await expect(curve).toHaveAttribute('data-point-count', '40500', { timeout: 30_000 });
  await expect(curve).not.toHaveAttribute('data-pictures', '0', { timeout: 30_000 });
  await expect(curve).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  expect(await curve.getAttribute('data-worker-jobs')).toBe('1');

  // Moving one of its points afterwards is refined here, at once, as before.
  const pictures = Number(await curve.getAttribute('data-pictures'));
  const point = page.locator('[data-key="0:0"]');
  await point.focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => Number(await curve.getAttribute('data-pictures'))).toBeGreaterThan(pictures);
  await expect(curve).toHaveAttribute('data-refining', 'false');
  expect(await curve.getAttribute('data-worker-jobs')).toBe('1');
});
