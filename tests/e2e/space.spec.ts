// The 3D view, in the app at ?view=3d. The standalone harness web/space.html runs the
// same tests with SPACE_PAGE='space.html?'. Where the two pages differ by design (the app's URL
// codec leaves defaults out and yields an invalid arity at once), the test says so.
import { expect, type Page, test } from '@playwright/test';
import { ROWS_PER_TASK } from '../../web/src/space/point-table';
import { dragVivianiPoint2, vivianiPoint2 } from './space.helpers';

const PAGE = process.env.SPACE_PAGE ?? './?view=3d&';
const IN_APP = !PAGE.startsWith('space.html');
const open = (page: Page, query = ''): Promise<unknown> => page.goto(`${PAGE}${query}`);

function watchErrors(page: Page): string[] {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  return errors;
}

async function camera(page: Page): Promise<{ yaw: number; pitch: number; zoom: number }> {
  const view = page.getByTestId('space-view');
  return {
    yaw: Number(await view.getAttribute('data-yaw')),
    pitch: Number(await view.getAttribute('data-pitch')),
    zoom: Number(await view.getAttribute('data-zoom')),
  };
}

const param = (page: Page, name: string): string | null => new URL(page.url()).searchParams.get(name);

test.describe('3D view: space curves', () => {
  test("Viviani's curve from the URL: 8 points, ternary 3-point, levels 1, 2, 4", async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=viviani');
    await expect(page.getByTestId('curve-preset')).toHaveValue('viviani');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 3 ** 4));
    await expect(page.getByTestId('space-view').locator('canvas')).toHaveCount(4); // panels (a)-(d)
    const counts = await page
      .getByTestId('space-view')
      .locator('canvas')
      .evaluateAll((cs) => cs.map((c) => c.getAttribute('data-point-count')));
    expect(counts).toEqual(['8', '24', '72', '648']);
    expect(errors).toEqual([]);
  });

  test("Viviani with the caption's 16 points", async ({ page }) => {
    await open(page, 'curve=viviani&n=16');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(16 * 81));
  });

  test('the baseball seam from the URL: 16 points, ternary 5-point', async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=baseball');
    await expect(page.getByTestId('curve-preset')).toHaveValue('baseball');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(16 * 81));
    await expect(page.getByTestId('space-points')).toHaveValue('5');
    await expect(page.getByTestId('space-b')).toHaveValue('0.4');
    expect(errors).toEqual([]);
  });

  test('choosing a preset switches the figure and the URL', async ({ page }) => {
    await open(page);
    await page.getByTestId('curve-preset').selectOption('baseball');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '1296');
    await expect.poll(() => param(page, 'curve')).toBe('baseball');
    await expect.poll(() => param(page, 'pts')).toBe('5');
  });

  test('a drag turns the camera, goes into the URL, and a reload restores it', async ({ page }) => {
    await open(page, 'curve=viviani');
    const before = await camera(page);
    const preset = page.getByTestId('space-camera');
    await expect(preset).not.toHaveValue(''); // Viviani opens at a preset camera
    const canvas = page.getByTestId('refined-curve');
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    // Start near the panel's right edge, away from every control point.
    const x = box.x + box.width * 0.93,
      y = box.y + box.height * 0.6;
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 40, y + 20, { steps: 5 });
    await page.mouse.move(x - 80, y + 40, { steps: 5 });
    await page.mouse.up();
    const after = await camera(page);
    expect(after.yaw).not.toBe(before.yaw);
    expect(after.pitch).not.toBe(before.pitch);
    // Turned away from it, the camera menu no longer names the preset (a fresh page of the link would not).
    await expect(preset).toHaveValue('');
    await expect.poll(() => Number(param(page, 'yaw'))).toBeCloseTo(after.yaw, 6);
    await expect.poll(() => Number(param(page, 'pitch'))).toBeCloseTo(after.pitch, 6);
    // Hundredths of a degree: a drag's 0.4 degrees a pixel wrote -43.900000000000006 before.
    for (const k of ['yaw', 'pitch']) expect(param(page, k)).toMatch(/^-?\d+(\.\d{1,2})?$/);
    await page.reload();
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    const restored = await camera(page);
    expect(restored.yaw).toBeCloseTo(after.yaw, 6);
    expect(restored.pitch).toBeCloseTo(after.pitch, 6);
  });

  test('the wheel zooms, the reset button restores the default camera', async ({ page }) => {
    await open(page, 'curve=viviani&yaw=100&pitch=-20');
    expect((await camera(page)).yaw).toBe(100);
    await page.getByTestId('refined-curve').scrollIntoViewIfNeeded();
    const box = (await page.getByTestId('refined-curve').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel(0, -300);
    await expect.poll(async () => (await camera(page)).zoom).toBeGreaterThan(1);
    // Four significant digits in the link, not the wheel's exp(...) to the last bit.
    await expect.poll(() => param(page, 'zoom')).toMatch(/^\d\.\d{1,3}$|^\d{2}\.\d{1,2}$/);
    await page.getByTestId('space-reset').click();
    // Viviani's own camera: the figure-eight of Fig. 5.
    expect(await camera(page)).toEqual({ yaw: 70, pitch: 20, zoom: 1 });
    // The app leaves default values out of the URL; the harness writes them.
    await expect.poll(() => param(page, 'yaw') ?? '70').toBe('70');
    if (IN_APP) await expect.poll(() => param(page, 'yaw')).toBeNull();
  });

  test("a trackpad's small wheel steps add up, though the link keeps four digits of zoom", async ({ page }) => {
    await open(page, 'curve=viviani&zoom=15');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    await page.getByTestId('refined-curve').scrollIntoViewIfNeeded();
    const box = (await page.getByTestId('refined-curve').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    // Each step alone moves 15 by 0.0022, under the last digit kept: taken from the kept zoom, 15 stayed.
    for (let i = 0; i < 40; i++) await page.mouse.wheel(0, 0.1);
    await expect.poll(() => param(page, 'zoom')).toBe((15 * Math.exp(-40 * 0.1 * 0.0015)).toPrecision(4));
  });

  test("a slow drag's sub-pixel moves add up, though the link keeps hundredths of a degree", async ({ page }) => {
    await open(page, 'curve=viviani&yaw=0&pitch=0');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    const canvas = page.getByTestId('space-view').locator('canvas').first();
    await canvas.scrollIntoViewIfNeeded();
    const box = (await canvas.boundingBox())!;
    // A corner, away from the control points: the drag turns the camera, 0.4 degrees a pixel.
    await page.mouse.move(box.x + 20, box.y + 20);
    await page.mouse.down();
    // Each move alone turns it 0.004 degrees, under the hundredth kept: taken from the kept angle, none.
    for (let i = 1; i <= 100; i++) await page.mouse.move(box.x + 20 + i * 0.01, box.y + 20);
    await page.mouse.up();
    await expect.poll(() => param(page, 'yaw')).toBe('-0.4');
  });

  test('the error table falls with the level', async ({ page }) => {
    for (const curve of ['viviani', 'baseball']) {
      await open(page, `curve=${curve}`);
      const rows = page.getByTestId('error-table').locator('tbody tr');
      await expect(rows).toHaveCount(5); // levels 0..4
      const table = await rows.evaluateAll((trs) =>
        trs.map((tr) => ({
          level: Number(tr.getAttribute('data-level')),
          vertex: Number(tr.getAttribute('data-vertex-error')),
          polygon: Number(tr.getAttribute('data-polygon-error')),
        })),
      );
      expect(table.map((r) => r.level)).toEqual([0, 1, 2, 3, 4]);
      expect(table[0].vertex).toBeLessThan(1e-12); // control points are on the curve
      // The drawn polygon approaches the curve level by level and settles at the limit curve.
      expect(table[1].polygon).toBeLessThan(table[0].polygon);
      expect(table[2].polygon).toBeLessThan(table[1].polygon);
      expect(table[4].polygon).toBeLessThan(table[0].polygon / 1.5);
      expect(Math.abs(table[4].polygon - table[3].polygon)).toBeLessThan(Math.abs(table[2].polygon - table[1].polygon));
    }
  });

  test('control points at rounding distance read as on the curve, relative to its size', async ({ page }) => {
    // Three samples of Viviani's curve measure 1.85e-13 at r = 1 and 1.85e-10 at r = 1000: rounding.
    for (const r of ['1', '1000']) {
      await open(page, `curve=viviani&n=3&r=${r}`);
      const level0 = page.getByTestId('error-table').locator('tbody tr[data-level="0"]');
      await expect(level0).toHaveCount(1);
      expect(Number(await level0.getAttribute('data-vertex-error'))).toBeGreaterThan(0);
      await expect(level0.locator('td').nth(2)).toHaveText('0 (on the curve)');
      await expect(level0.locator('td').nth(2)).toHaveAttribute('title', /^measured .*: rounding$/);
    }
  });

  test('a shown level beyond the readout is said to be unmeasured, with the limit', async ({ page }) => {
    // 16 samples, a = 5: level 6 is 250,000 points, drawn but over the readout's 200,000.
    await open(page, 'curve=baseball&pts=5&a=5&L=2,6');
    const table = page.getByTestId('error-table');
    await expect(table.locator('tbody tr')).toHaveCount(3); // levels 0..2
    await expect(table.getByTestId('error-table-unmeasured')).toHaveText(
      'Levels over 200,000 points are not measured: level 6 (250,000 points).',
    );
    // Every shown level measured: no such line.
    await page.getByTestId('space-level-6').uncheck();
    await expect(table.locator('tbody tr')).toHaveCount(3);
    await expect(table.getByTestId('error-table-unmeasured')).toHaveCount(0);
  });

  test('more samples bring the refined curve closer to the exact one', async ({ page }) => {
    const finest = async (n: number): Promise<number> => {
      await open(page, `curve=viviani&n=${n}`);
      await expect(page.getByTestId('error-table').locator('tbody tr')).toHaveCount(5);
      return Number(
        await page.getByTestId('error-table').locator('tbody tr[data-level="4"]').getAttribute('data-vertex-error'),
      );
    };
    const e16 = await finest(16),
      e32 = await finest(32);
    expect(e16 / e32).toBeGreaterThan(5); // the 3-point scheme: about 2^3 per doubling
  });

  test('dragging a control point moves it in the view plane and into the URL', async ({ page }) => {
    await open(page, 'curve=viviani&yaw=0&pitch=0');
    const moved = await dragVivianiPoint2(page);
    // Front view: screen right is +x; the point moved by 30 px / scale in x only.
    const x = Number(await page.getByLabel('point 2 x').inputValue());
    expect(x).toBeCloseTo(moved, 2);
    expect(Number(await page.getByLabel('point 2 z').inputValue())).toBeCloseTo(-1, 6);
    await expect.poll(() => param(page, 'cp')).toMatch(/;/);
    expect((await camera(page)).yaw).toBe(0); // grabbing a point does not turn the camera
  });

  test('during a drag the point table follows a few times a second, and shows the end exactly', async ({ page }) => {
    await open(page, 'curve=viviani&yaw=0&pitch=0');
    const { canvas, at, scale } = await vivianiPoint2(page);
    // A move every frame for a second (and at least 40 moves), in the page (Playwright's own
    // moves are too slow to be every frame), reading the field after each one.
    const seen = await canvas.evaluate(
      (el, { x, y, ms }) =>
        new Promise<{ moves: number; values: string[]; elapsed: number }>((resolve) => {
          const field = document.querySelector('[aria-label="point 2 x"]') as HTMLInputElement;
          const box = el.getBoundingClientRect();
          const fire = (type: string, dx: number) =>
            el.dispatchEvent(
              new PointerEvent(type, {
                clientX: box.left + x + dx,
                clientY: box.top + y,
                bubbles: true,
                pointerId: 5,
                pointerType: 'mouse',
                button: 0,
              }),
            );
          fire('pointerdown', 0);
          const values = [field.value];
          const start = performance.now();
          let moves = 0;
          const tick = (t: number) => {
            if (field.value !== values[values.length - 1]) values.push(field.value);
            if (t - start >= ms && moves >= 40) {
              fire('pointerup', moves);
              resolve({ moves, values, elapsed: t - start });
              return;
            }
            moves++;
            fire('pointermove', moves);
            requestAnimationFrame(tick);
          };
          requestAnimationFrame(tick);
        }),
      { x: at.x, y: at.y, ms: 1000 },
    );
    // At most one write each LIVE_WRITE_MS (250 ms), not one a move...
    expect(seen.values.length - 1).toBeLessThanOrEqual(Math.floor(seen.elapsed / 250) + 2);
    expect(seen.values.length - 1).toBeLessThan(seen.moves / 4);
    expect(seen.values.length - 1).toBeGreaterThanOrEqual(2); // ...but it does follow
    // ...and the pointer's release writes where the point ended, which the URL holds too.
    const x = Number(await page.getByLabel('point 2 x').inputValue());
    expect(x).toBeCloseTo(seen.moves / scale, 2);
    await expect.poll(() => Math.abs(Number(param(page, 'cp')?.split(';')[2]?.split(',')[0]) - x)).toBeLessThan(1e-5);
  });

  test('control points edit numerically; a bad number is explained, not applied', async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=viviani');
    const z = page.getByLabel('point 1 z');
    await z.fill('0.25');
    await z.press('Enter');
    await expect.poll(() => param(page, 'cp')).toContain('0.25');
    await z.fill('NaN');
    await z.press('Enter');
    await expect(page.getByTestId('notice')).toBeVisible();
    await expect(page.getByTestId('notice')).toContainText('not a usable number');
    await expect(z).toHaveValue('0.25');
    // Too large is said as such, with the limit.
    await z.fill('1e8');
    await z.press('Enter');
    await expect(page.getByTestId('notice')).toContainText('“1e8” is beyond ±1e+6; kept 0.25');
    await expect(z).toHaveValue('0.25');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    expect(errors).toEqual([]);
  });

  test('at 256 samples the point table has every point, its z column whole in the box', async ({ page }) => {
    await open(page, 'curve=viviani&n=256');
    await expect(page.getByLabel('point 255 z')).toHaveCount(1);
    await expect(page.getByTestId('control-point-table').locator('tbody tr')).toHaveCount(256);
    // The table fits its scrolling box, as it is and with 20 px less (what a scroll bar can take).
    for (const narrower of [0, 20]) {
      const fit = await page.getByTestId('control-point-table').evaluate((table, less) => {
        const box = table.parentElement as HTMLElement;
        if (less > 0) box.style.width = `${box.clientWidth - less}px`;
        const right = box.getBoundingClientRect().left + box.clientWidth;
        const z = table.querySelector('[aria-label="point 255 z"]') as HTMLElement;
        const zHead = table.querySelectorAll('thead th')[3] as HTMLElement;
        return {
          overflow: box.scrollWidth - box.clientWidth,
          zField: z.getBoundingClientRect().right - right,
          zHead: zHead.getBoundingClientRect().right - right,
        };
      }, narrower);
      expect(fit.overflow).toBeLessThanOrEqual(0);
      expect(fit.zField).toBeLessThanOrEqual(0);
      expect(fit.zHead).toBeLessThanOrEqual(0);
    }
  });

  test('an absurd sample count is refused with a notice', async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=viviani');
    const samples = page.getByTestId('space-samples');
    await samples.fill('100000');
    await samples.press('Enter');
    await expect(page.getByTestId('notice')).toContainText('Samples');
    await expect(samples).toHaveValue('8');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    expect(errors).toEqual([]);
  });

  test('an invalid scheme is explained in place', async ({ page }) => {
    await open(page, 'curve=viviani&a=4');
    await expect(page.getByTestId('notice')).toContainText('odd arity');
    if (IN_APP) {
      // The app's URL decoder yields the arity (the scheme is shared with the 2D view) and says so.
      await expect(page.getByTestId('space-arity')).toHaveValue('3');
      await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    } else {
      await expect(page.getByTestId('space-arity')).toHaveValue('4');
      await expect(page.getByTestId('refined-curve')).toHaveCount(0);
    }
  });

  test('a hostile URL falls back to defaults with a notice and no crash', async ({ page }) => {
    const errors = watchErrors(page);
    await open(
      page,
      'curve=%3Cimg%20src%3Dx%20onerror%3Dalert(1)%3E&n=1e9&yaw=NaN&L=1,99&zoom=-3&proj=evil&cp=1,2&ctx=maybe',
    );
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    await expect(page.getByTestId('notice')).toBeVisible();
    // Both pages read the link with the same codec: "curve: … is not one of viviani, baseball".
    await expect(page.getByTestId('notice')).toContainText('curve: ');
    expect(await page.locator('img').count()).toBe(0);
    expect(await camera(page)).toEqual({ yaw: 70, pitch: 20, zoom: 1 });
    expect(errors).toEqual([]);
  });

  test('levels are toggled as panels', async ({ page }) => {
    await open(page, 'curve=baseball&L=1,2');
    await expect(page.getByTestId('space-view').locator('canvas')).toHaveCount(3);
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '144');
    await page.getByTestId('space-level-3').check();
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '432');
    await expect.poll(() => param(page, 'L')).toBe('1,2,3');
  });

  test('every level a link may show has its box, so that it can be taken off again', async ({ page }) => {
    await open(page, 'curve=viviani&L=1,2,7');
    await expect(page.getByTestId('space-view').locator('canvas')).toHaveCount(4);
    await expect(page.getByTestId('space-level-7')).toBeChecked();
    await page.getByTestId('space-level-7').uncheck();
    await expect(page.getByTestId('space-view').locator('canvas')).toHaveCount(3);
    await expect.poll(() => param(page, 'L')).toBe('1,2');
  });

  test('touch: one finger turns, two fingers pinch to zoom', async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=viviani');
    await page.getByTestId('refined-curve').scrollIntoViewIfNeeded();
    const before = await camera(page);
    await page.getByTestId('refined-curve').evaluate(async (canvas) => {
      const box = canvas.getBoundingClientRect();
      const fire = (type: string, id: number, x: number, y: number): void => {
        canvas.dispatchEvent(
          new PointerEvent(type, {
            pointerId: id,
            pointerType: 'touch',
            isPrimary: id === 11,
            clientX: box.left + x,
            clientY: box.top + y,
            bubbles: true,
          }),
        );
      };
      const x = box.width * 0.95,
        y = box.height * 0.5;
      fire('pointerdown', 11, x, y);
      for (let i = 1; i <= 5; i++) fire('pointermove', 11, x - 10 * i, y);
      fire('pointerup', 11, x - 50, y);
      // Pinch: two fingers moving apart.
      fire('pointerdown', 12, x - 100, y);
      fire('pointerdown', 13, x - 60, y);
      for (let i = 1; i <= 5; i++) fire('pointermove', 13, x - 60 + 10 * i, y);
      fire('pointerup', 13, x - 10, y);
      fire('pointerup', 12, x - 100, y);
    });
    const after = await camera(page);
    expect(after.yaw).toBeCloseTo(before.yaw + 50 * 0.4, 6);
    expect(after.zoom).toBeCloseTo(2.25, 6); // the spread went from 40 to 90 pixels
    expect(errors).toEqual([]);
  });

  test('keyboard: arrows turn a focused panel', async ({ page }) => {
    await open(page, 'curve=viviani');
    const canvas = page.getByTestId('refined-curve');
    await canvas.focus();
    await page.keyboard.press('ArrowRight');
    expect((await camera(page)).yaw).toBeCloseTo(65, 9);
  });

  test('each curve opens with its own camera; preset cameras', async ({ page }) => {
    await open(page, 'curve=viviani');
    expect(await camera(page)).toEqual({ yaw: 70, pitch: 20, zoom: 1 });
    await expect(page.getByTestId('space-camera')).toHaveValue('figure-eight');
    await page.getByTestId('space-camera').selectOption('top');
    await expect.poll(() => camera(page)).toEqual({ yaw: 0, pitch: 90, zoom: 1 });
    await expect.poll(() => param(page, 'pitch')).toBe('90');
    await page.getByTestId('curve-preset').selectOption('baseball');
    await expect.poll(() => camera(page)).toEqual({ yaw: -37.5, pitch: 30, zoom: 1 });
    await expect(page.getByTestId('space-camera')).toHaveValue('oblique');
  });
});

test.describe('3D view inside the app', () => {
  test.skip(!IN_APP, 'the app shell only');

  test('the shared scheme controls drive the 3D view', async ({ page }) => {
    const errors = watchErrors(page);
    await open(page, 'curve=viviani');
    await page.getByTestId('scheme-arity').fill('5');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 5 ** 4));
    await expect(page.getByTestId('space-arity')).toHaveValue('5');
    await expect.poll(() => param(page, 'a')).toBe('5');
    await page.getByTestId('scheme-points').selectOption('5');
    await expect(page.getByTestId('space-points')).toHaveValue('5');
    // And the other way: the 3D view's own field sets the shared scheme.
    await page.getByTestId('space-arity').fill('7');
    await page.getByTestId('space-arity').press('Enter');
    await expect(page.getByTestId('scheme-arity')).toHaveValue('7');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 7 ** 4));
    expect(errors).toEqual([]);
  });

  test("an arity the 2D picture's level cannot take lowers that level, and says so", async ({ page }) => {
    // The 2D playground's 20 points at level 4 and a = 27 would make 10,628,820 points: the 3D
    // view refused the arity for a picture it does not show, where its link took it.
    const errors = watchErrors(page);
    await open(page, 'curve=viviani&L=1,2');
    await page.getByTestId('space-arity').fill('27');
    await page.getByTestId('space-arity').press('Enter');
    await expect(page.getByTestId('notice')).toContainText('its level goes from 4 to 3');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(8 * 27 ** 2));
    await expect.poll(() => param(page, 'a')).toBe('27');
    await expect.poll(() => param(page, 'lv')).toBe('3');
    await expect(page.getByTestId('scheme-levels')).toHaveValue('3');
    expect(errors).toEqual([]);
  });

  test('a preset sets the paper scheme, samples and levels; a refused scheme keeps the picture', async ({ page }) => {
    await open(page, 'curve=viviani&pts=5&a=5&L=1,2&n=12');
    await page.getByTestId('curve-preset').selectOption('baseball');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(16 * 81));
    await expect(page.getByTestId('scheme-points')).toHaveValue('5');
    await expect(page.getByTestId('scheme-arity')).toHaveValue('3');
    await expect(page.getByTestId('space-b')).toHaveValue('0.4');
    await expect(page.getByTestId('space-view').locator('canvas')).toHaveCount(4);
    await page.getByTestId('curve-preset').selectOption('viviani');
    await expect(page.getByTestId('scheme-points')).toHaveValue('3');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    // An even arity with the 3-point scheme: refused by the core, said in place, nothing changes.
    await page.getByTestId('space-arity').fill('4');
    await page.getByTestId('space-arity').press('Enter');
    await expect(page.getByTestId('notice')).toContainText('odd arity');
    await expect(page.getByTestId('space-arity')).toHaveValue('3');
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    await expect.poll(() => param(page, 'a')).toBe('3');
  });

  test('a 3D link builds no 2D playground, and a long point table a batch of rows per task', async ({ page }) => {
    // A start that built everything in one task held the page for 250 ms: the 2D playground was
    // built though not shown, and 256 rows of three text fields were made and laid out at once.
    await page.addInitScript(() => {
      const w = window as unknown as { __rowBatches: number[] };
      w.__rowBatches = [];
      new MutationObserver((records) => {
        let n = 0;
        for (const r of records) for (const node of r.addedNodes) if ((node as Element).tagName === 'TR') n++;
        if (n > 0) w.__rowBatches.push(n);
      }).observe(document, { childList: true, subtree: true });
    });
    const errors = watchErrors(page);
    await open(page, 'curve=viviani&n=256');
    await expect(page.getByLabel('point 255 z')).toHaveCount(1);
    const batches = await page.evaluate(() => (window as unknown as { __rowBatches: number[] }).__rowBatches);
    expect(batches.reduce((a, b) => a + b, 0)).toBeGreaterThanOrEqual(256);
    expect(Math.max(...batches)).toBeLessThanOrEqual(ROWS_PER_TASK);
    await expect(page.locator('#view-2d')).toHaveCount(0);
    // The 2D playground comes when first shown, and the 3D view keeps working after it.
    await page.getByTestId('view-2d').click();
    await expect(page.getByTestId('playground-svg')).toBeVisible();
    await page.getByTestId('view-3d').click();
    await expect(page.getByLabel('point 255 z')).toHaveCount(1);
    expect(errors).toEqual([]);
  });

  test('test ids stay unique across views; a 3D edit is undone from the 2D toolbar', async ({ page }) => {
    await open(page, 'curve=viviani');
    await expect(page.getByTestId('refined-curve')).toHaveCount(1);
    const z = page.getByLabel('point 1 z');
    await z.fill('0.5');
    await z.press('Enter');
    await expect.poll(() => param(page, 'cp')).toContain('0.5');
    await page.getByTestId('view-2d').click();
    await expect(page.getByTestId('refined-curve')).toHaveCount(1);
    await expect(page.getByTestId('playground-svg')).toBeVisible();
    await page.getByTestId('undo').click();
    await expect.poll(() => param(page, 'cp')).toBeNull();
    await page.getByTestId('view-3d').click();
    await expect(page.getByTestId('refined-curve')).toHaveCount(1);
    await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '648');
    expect(Number(await page.getByLabel('point 1 z').inputValue())).not.toBeCloseTo(0.5, 6);
  });
});
