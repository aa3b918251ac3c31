// A heavy 2D picture is stroked over several display frames (playground/progressive-canvas.ts):
// without a GPU the canvas's strokes are rasterised in the frame's own task, at about a
// microsecond a segment, and the 64 polygons of 31 points at level 5 made frames of 60-75 ms.
import { expect, type Page, test } from '@playwright/test';
import { SEGMENTS_PER_FRAME } from '../../web/src/playground/progressive-canvas';
import { manyPolygons } from './playground.helpers';

const LINK = './?view=2d&pts=3&a=3&lv=5&closed=1&cmp=cr&p=0,0;1,0;1,1';

/**
 * Logs, for each animation-frame callback of the page, the segments (lines and curves) of each
 * path it stroked, in order.
 */
function logStrokesPerCallback(): void {
  const w = window as unknown as { __segments: number; __strokes: number[]; __callbacks: number[][] };
  w.__segments = 0;
  w.__strokes = [];
  w.__callbacks = [];
  const proto = CanvasRenderingContext2D.prototype;
  for (const name of ['lineTo', 'bezierCurveTo'] as const) {
    const original = proto[name] as (...a: number[]) => void;
    (proto as unknown as Record<string, unknown>)[name] = function (this: CanvasRenderingContext2D, ...a: number[]) {
      w.__segments++;
      original.apply(this, a);
    };
  }
  const stroke = proto.stroke as (...a: unknown[]) => void;
  proto.stroke = function (this: CanvasRenderingContext2D, ...a: unknown[]) {
    w.__strokes.push(w.__segments);
    w.__segments = 0;
    stroke.apply(this, a);
  };
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (cb) =>
    raf((t) => {
      w.__strokes = [];
      cb(t);
      if (w.__strokes.length > 0) w.__callbacks.push(w.__strokes);
    });
}

const strokesPerCallback = (page: Page): Promise<number[][]> =>
  page.evaluate(() => (window as unknown as { __callbacks: number[][] }).__callbacks);

/** Pastes the 64 polygons and waits for their picture: every level in, drawn to its last call. */
async function pasteHeavyPicture(page: Page): Promise<void> {
  await page.goto(LINK);
  await expect(page.getByTestId('control-point')).toHaveCount(3);
  await page.getByTestId('import-text').fill(manyPolygons());
  await page.getByTestId('import-apply').click();
  const curve = page.getByTestId('refined-curve');
  await expect(curve).toHaveAttribute('data-point-count', '482112', { timeout: 30_000 });
  await expect(curve).toHaveAttribute('data-refining', 'false', { timeout: 30_000 });
  await expect(curve).toHaveAttribute('data-drawing', 'complete');
}

const pixels = (page: Page): Promise<number[]> =>
  page
    .getByTestId('refined-curve')
    .evaluate((c: HTMLCanvasElement) =>
      Array.from((c.getContext('2d') as CanvasRenderingContext2D).getImageData(0, 0, c.width, c.height).data),
    );

test('a heavy picture is stroked over several frames, each stopping once past its budget, and is the same', async ({
  page,
  browser,
}) => {
  test.setTimeout(120_000);
  await page.addInitScript(logStrokesPerCallback);
  await pasteHeavyPicture(page);
  const inFrames = await pixels(page);
  const callbacks = await strokesPerCallback(page);

  const other = await browser.newPage({ viewport: page.viewportSize() ?? undefined });
  await other.addInitScript(logStrokesPerCallback);
  await other.addInitScript(() => {
    (window as unknown as { __asubTestOneFramePictures: boolean }).__asubTestOneFramePictures = true;
  });
  await pasteHeavyPicture(other);
  const inOne = await pixels(other);
  const wholeFrames = await strokesPerCallback(other);
  await other.close();

  const sum = (xs: number[]) => xs.reduce((a, b) => a + b, 0);
  // Drawn in one frame, the picture is several frames' budget.
  const whole = Math.max(...wholeFrames.map(sum));
  expect(whole).toBeGreaterThan(3 * SEGMENTS_PER_FRAME);
  // Over several frames: no frame strokes another path once its budget is passed, and none the whole.
  for (const strokes of callbacks) expect(sum(strokes.slice(0, -1))).toBeLessThan(SEGMENTS_PER_FRAME);
  expect(Math.max(...callbacks.map(sum))).toBeLessThan(whole / 2);

  let inked = 0;
  for (let i = 3; i < inOne.length; i += 4) if (inOne[i] > 128) inked++;
  expect(inked, 'the picture shows its curves').toBeGreaterThan(5000);
  expect(inFrames.length).toBe(inOne.length);
  let differing = 0;
  for (let i = 0; i < inOne.length; i++) if (inFrames[i] !== inOne[i]) differing++;
  expect(differing, 'pixels that differ from the picture drawn in one frame').toBe(0);
});
