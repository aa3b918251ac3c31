// `npm run bench:ui`: drags a control point for a few seconds in headless Chromium and prints the
// median and 95th-percentile frame time at 1k, 100k, 1M and 10M refined points in the 2D view and
// at a million points in a 3D panel. Frames are paced by the display (16.7 ms at 60 Hz), so it also
// prints what the frames hide: the playground's own render time per redraw (refinement on the page
// included, below the worker threshold), how many refined curves per second reached the screen
// (from the worker above the threshold, while the control polygon follows the pointer every
// frame), how many points of the chosen level the page drew, and the main thread's long tasks
// (over 50 ms: the page was blocked) during the drag. A script, not a test: it prints figures and
// asserts nothing about speed. BENCH_DIST=folder measures another built folder (one built before a
// change, say) with the same script.
import { cpus } from 'node:os';
import { chromium, type Page } from '@playwright/test';
import { CHROMIUM, startPreview } from './preview.js';

const PORT = Number(process.env.BENCH_PORT ?? 4391);
const DRAG_MS = Number(process.env.BENCH_DRAG_MS ?? 3000);
/**
 * The drag's first part, not measured: the worker's wasm runs in V8's baseline compiler until its
 * kernels are hot enough to be optimized (about 10-16 refinements), and a page loads its worker.
 */
const WARM_MS = Number(process.env.BENCH_WARM_MS ?? 1000);
const BASE = `http://127.0.0.1:${PORT}/`; // the same as startPreview's base
/** Only the cases whose label contains this (e.g. BENCH_ONLY=10M); all when unset. */
const ONLY = process.env.BENCH_ONLY ?? '';
/** The cores the page sees (navigator.hardwareConcurrency): 1 gives it one refinement worker. */
const PAGE_CORES = process.env.BENCH_PAGE_CORES ? Number(process.env.BENCH_PAGE_CORES) : null;
const DIST = process.env.BENCH_DIST ?? 'dist';

// The 4-point scheme with arity 10 on 10 control points gives exactly 10 * 10^L points.
const CONTROL = Array.from({ length: 10 }, (_, i) => {
  const t = (2 * Math.PI * i) / 10;
  return `${(4 * Math.cos(t)).toFixed(3)},${(3 * Math.sin(t)).toFixed(3)}`;
}).join(';');
const CASES_2D = [
  { label: '2D 1k', levels: 2 },
  { label: '2D 100k', levels: 4 },
  { label: '2D 1M', levels: 5 },
  { label: '2D 10M', levels: 6 },
];
// The seam's 64 samples refined 6 times by the 5-ary 5-point scheme: 64 * 5^6 = 1,000,000 points.
const LINK_3D = '?view=3d&curve=baseball&n=64&pts=5&a=5&L=6&yaw=0&pitch=0';

interface Drag {
  frames: number[];
  renders: number[];
  pictures: number;
  moves: number;
  seconds: number;
  longTasks: number[];
  drawn: string;
}

function quantile(xs: number[], q: number): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length === 0 ? Number.NaN : s[Math.min(s.length - 1, Math.floor(q * s.length))];
}

/**
 * Drags inside the page, one pointer move per display frame: Playwright's own mouse moves cost a
 * round trip each (about 7 a second on this machine), too few to load the app. `kind` 'mouse' is
 * d3-drag's (mousedown on the handle, then moves and the mouseup on the window), 'pointer' the 3D
 * panel's (pointer events on its canvas). `counter` is the element whose `data-pictures` counts
 * the refined pictures taken; `rendered` the one stamped with `data-render-ms` per redraw.
 */
async function drag(
  page: Page,
  at: { x: number; y: number; target: string; kind: 'mouse' | 'pointer'; counter: string; rendered: string },
): Promise<Drag> {
  return page.evaluate(
    ({ x0, y0, ms, warm, target, kind, counter, rendered }) =>
      new Promise<Drag>((resolve) => {
        const handle = document.querySelector(target) as Element;
        const counting = document.querySelector(counter) as HTMLElement;
        const stamped = document.querySelector(rendered) as HTMLElement | null;
        const renders: number[] = [];
        const longTasks: number[] = [];
        let measuring = false;
        const tasks = new PerformanceObserver((list) => {
          // Reported after they end: counted by when they began.
          for (const e of list.getEntries()) if (measuring && e.startTime >= start) longTasks.push(e.duration);
        });
        tasks.observe({ type: 'longtask' });
        let pictures0 = 0;
        const observer = new MutationObserver((records) => {
          if (!measuring) return;
          for (let r = 0; r < records.length; r++) renders.push(Number(stamped?.dataset.renderMs));
        });
        if (stamped) observer.observe(stamped, { attributes: true, attributeFilter: ['data-render-ms'] });
        const fire = (type: string, on: EventTarget, x: number, y: number) => {
          const init = { clientX: x, clientY: y, bubbles: true, cancelable: true, view: window, button: 0 };
          if (kind === 'mouse') on.dispatchEvent(new MouseEvent(type, init));
          else
            on.dispatchEvent(
              new PointerEvent(type.replace('mouse', 'pointer'), { ...init, pointerId: 7, pointerType: 'mouse' }),
            );
        };
        fire('mousedown', handle, x0, y0);
        const moveTarget = kind === 'mouse' ? window : handle;
        const frames: number[] = [];
        let start = performance.now() + warm;
        let last = start;
        let moves = 0;
        let moved = 0;
        const tick = (t: number) => {
          if (!measuring && t >= start) {
            // The measured part begins.
            measuring = true;
            start = t;
            last = t;
            moves = 0;
            pictures0 = Number(counting.dataset.pictures);
          } else if (measuring) {
            frames.push(t - last);
            last = t;
          }
          if (!measuring || t - start < ms) {
            moves++;
            moved++;
            fire('mousemove', moveTarget, x0 + 40 * Math.sin(moved / 10), y0 + 40 * Math.cos(moved / 13));
            requestAnimationFrame(tick);
          } else {
            fire('mouseup', moveTarget, x0, y0);
            observer.disconnect();
            // Long tasks are reported after they end: give the last one a moment.
            setTimeout(() => {
              tasks.disconnect();
              resolve({
                frames,
                renders,
                pictures: Number(counting.dataset.pictures) - pictures0,
                moves,
                seconds: (t - start) / 1000,
                longTasks,
                drawn: (stamped ?? counting).dataset.drawnPoints ?? '-',
              });
            }, 200);
          }
        };
        requestAnimationFrame(tick);
      }),
    {
      x0: at.x,
      y0: at.y,
      ms: DRAG_MS,
      warm: WARM_MS,
      target: at.target,
      kind: at.kind,
      counter: at.counter,
      rendered: at.rendered,
    },
  );
}

function row(label: string, count: string | null, d: Drag): string {
  const over = d.longTasks.filter((t) => t > 50);
  const longest = d.longTasks.length > 0 ? Math.max(...d.longTasks).toFixed(0) : '0';
  const cells = [
    `${label} (${count})`,
    (d.moves / d.seconds).toFixed(0),
    String(d.frames.length),
    quantile(d.frames, 0.5).toFixed(1),
    quantile(d.frames, 0.95).toFixed(1),
    d.renders.length > 0 ? quantile(d.renders, 0.5).toFixed(1) : '-',
    d.renders.length > 0 ? quantile(d.renders, 0.95).toFixed(1) : '-',
    (d.pictures / d.seconds).toFixed(0),
    d.drawn,
    `${over.length} (longest ${longest} ms)`,
  ];
  return `| ${cells.join(' | ')} |`;
}

/** Waits until the picture is drawn and nothing waits for the worker. */
async function settled(page: Page, selector: string): Promise<void> {
  const el = page.locator(selector);
  await el.waitFor();
  for (let i = 0; i < 600; i++) {
    if ((await el.getAttribute('data-refining')) === 'false' && Number(await el.getAttribute('data-pictures')) > 0)
      return;
    await page.waitForTimeout(100);
  }
}

async function drag2d(page: Page, label: string, levels: number): Promise<string> {
  await page.goto(`${BASE}?view=2d&pts=4&a=10&lv=${levels}&closed=1&p=${CONTROL}`);
  const curve = page.getByTestId('refined-curve');
  await curve.waitFor();
  await settled(page, '[data-testid="refined-curve"]');
  const count = await curve.getAttribute('data-point-count');
  const box = await page.getByTestId('control-point').first().boundingBox();
  if (!box) throw new Error('no control point on screen');
  const target = '[data-testid="control-point"]';
  const canvas = '[data-testid="refined-curve"]';
  const at = { x: box.x + box.width / 2, y: box.y + box.height / 2, target, kind: 'mouse' as const };
  return row(label, count, await drag(page, { ...at, counter: canvas, rendered: canvas }));
}

async function drag3d(page: Page, perspective: boolean): Promise<string> {
  await page.goto(`${BASE}${LINK_3D}${perspective ? '&proj=persp' : ''}`);
  const panel = page.getByTestId('refined-curve');
  await panel.waitFor();
  await settled(page, '[data-testid="space-view"]');
  const count = await panel.getAttribute('data-point-count');
  await panel.scrollIntoViewIfNeeded();
  const box = await panel.boundingBox();
  if (!box) throw new Error('no 3D panel on screen');
  // Where control point 0 of the seam (25) is drawn, t = 0: theta = pi/2 - b, phi = 0, so
  // (cos theta, 0, sin theta) with r = 1, b = 0.4. The front view (yaw 0, pitch 0) shows x to the
  // right and z up, at 0.88 of the half-panel per unit (the bounding sphere fills 88%). In
  // perspective, with the eye at 3.5 radii, the sphere's outline is fitted instead: the scale is
  // sqrt(3.5^2 - 1) / 3.5 of that, and the point (depth 0) is not magnified.
  const theta = Math.PI / 2 - 0.4;
  const fit = perspective ? Math.sqrt(3.5 ** 2 - 1) / 3.5 : 1;
  const scale = (fit * 0.88 * Math.min(box.width, box.height)) / 2;
  const p = { x: box.width / 2 + scale * Math.cos(theta), y: box.height / 2 - scale * Math.sin(theta) };
  const at = { x: box.x + p.x, y: box.y + p.y, target: '[data-testid="refined-curve"]', kind: 'pointer' as const };
  const label = perspective ? '3D 1M, perspective' : '3D 1M';
  const view = page.getByTestId('space-view');
  const camera = async () => `${await view.getAttribute('data-yaw')},${await view.getAttribute('data-pitch')}`;
  const before = await camera();
  const measured = await drag(page, { ...at, counter: '[data-testid="space-view"]', rendered: '#none' });
  // A drag that missed the point would turn the camera instead (and measure something else).
  if ((await camera()) !== before) throw new Error(`${label}: no point grabbed`);
  return row(label, count, measured);
}

const preview = await startPreview(PORT, DIST);
try {
  const browser = await chromium.launch(CHROMIUM);
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  if (PAGE_CORES !== null)
    await page.addInitScript(
      (n) => Object.defineProperty(navigator, 'hardwareConcurrency', { get: () => n }),
      PAGE_CORES,
    );
  const cores = cpus().length;
  console.log(
    `asub UI benchmark: headless Chromium, ${cores} cores, drag for ${WARM_MS} ms, then measured for ${DRAG_MS} ms`,
  );
  const columns = [
    ...['refined points', 'pointer moves/s', 'frames', 'median frame (ms)', 'p95 frame (ms)', 'median render (ms)'],
    ...['p95 render (ms)', 'refined curves/s', 'points drawn (level L)', 'long tasks > 50 ms'],
  ];
  console.log(`| ${columns.join(' | ')} |`);
  console.log('|---|---|---|---|---|---|---|---|---|---|');
  for (const c of CASES_2D.filter((c) => c.label.includes(ONLY))) console.log(await drag2d(page, c.label, c.levels));
  if ('3D 1M'.includes(ONLY)) console.log(await drag3d(page, false));
  if ('3D 1M, perspective'.includes(ONLY)) console.log(await drag3d(page, true));
  await browser.close();
} finally {
  preview.stop();
}
