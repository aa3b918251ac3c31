// `npm run bench:longtasks`: opens links in headless Chromium and prints the main thread's long
// tasks (PerformanceObserver 'longtask': every task over 50 ms) from the first script to two
// seconds after the picture is drawn, and apart from them those of a paste after the load: how
// many and the longest (over BENCH_RUNS runs: the median and the worst), and the most
// control-point circles one task made (a mutation observer's largest delivery). A script, not a
// test: it prints figures and asserts nothing about speed. BENCH_DIST=folder measures another
// build; BENCH_DIST=a,b measures several, taking turns load by load (timings drift 2x minute to
// minute on a shared machine, so two builds are compared in one run), a row per link and build.
// BENCH_ONLY=text,text measures only the links whose label contains one of them.
//
// Two figures tell the app's own work from the browser's. "Script" is the longest script in any
// long animation frame (the Long Animation Frames API: one event handler, timer or module
// evaluation, with the style and layout it forced): the app's JavaScript in one piece. And each
// link is also loaded as a static copy of itself (the page as the first build drew it, after the
// paste if it pastes, without its scripts, served at the same origin): its long tasks are what
// this browser takes to parse, lay out and paint that page with no app code at all, the floor
// under the link's figure on this machine. The copy takes its turn with the builds, load by load.

import { cpus } from 'node:os';
import { chromium, type Page } from '@playwright/test';
import { bigPolygon, manyPolygons } from '../tests/fixtures/polygons.js';
import { CHROMIUM, startPreview } from './preview.js';

const PORT = Number(process.env.BENCH_PORT ?? 4393);
const RUNS = Number(process.env.BENCH_RUNS ?? 5);
const DISTS = (process.env.BENCH_DIST ?? 'dist').split(',');
const ONLY = process.env.BENCH_ONLY?.split(',') ?? null;

async function paste(page: Page, csv: string, count: number): Promise<void> {
  await page.getByTestId('import-text').fill(csv);
  await page.getByTestId('import-apply').click();
  await page
    .locator('[data-testid="control-point"]')
    .nth(count - 1)
    .waitFor({ timeout: 60_000 });
}

interface Case {
  readonly label: string;
  readonly link: string;
  /** What to do once the page is up (the 64 polygons are pasted: their query is too long to load). */
  readonly afterLoad?: (page: Page) => Promise<void>;
}

const CASES: Case[] = [
  { label: '3D Viviani n=256 a=1001 L=1..7', link: '?view=3d&curve=viviani&n=256&L=1,2,3,4,5,6,7&a=1001&pts=3' },
  {
    label: '2D 64 polygons x 31 points lv=5 cmp=cr (pasted)',
    link: '?view=2d&pts=3&a=3&lv=5&closed=1&cmp=cr&p=0,0;1,0;1,1',
    afterLoad: async (page) => {
      await paste(page, manyPolygons(), 64 * 31);
      await page.locator('canvas[data-point-count="482112"]').waitFor({ timeout: 60_000 });
    },
  },
  {
    label: '2D one polygon of 2,000 points lv=1 (pasted)',
    link: '?view=2d&pts=3&a=3&lv=1&p=0,0;1,0;1,1',
    afterLoad: (page) => paste(page, bigPolygon(), 2000),
  },
  { label: '2D default (Fig. 4 polygons, lv=4)', link: '?view=2d' },
  { label: 'scaling view, a=3', link: '?view=scaling&pts=3&a=3&sa=3,5' },
  // The family's largest scheme (12 points, a = 1000) in each view: its exact mask is the most to make.
  { label: '3D Viviani, 12 points a=1000', link: '?view=3d&curve=viviani&pts=12&a=1000' },
  { label: '2D default, 12 points a=1000', link: '?view=2d&pts=12&a=1000' },
  { label: 'scaling view, 12 points a=1000', link: '?view=scaling&pts=12&a=1000' },
];

interface Seen {
  readonly tasks: number[];
  /** The longest script of each long animation frame (ms). */
  readonly scripts: number[];
  /** The most control-point circles added in one mutation-observer delivery (one task). */
  readonly circles: number;
}

/** The long tasks while the link loads, and those of the paste after it (if the case pastes). */
interface Load {
  readonly load: number[];
  readonly paste: number[];
  readonly scripts: number[];
  readonly circles: number;
}

const seenNow = (page: Page): Promise<Seen> =>
  page.evaluate(() => {
    const s = (window as unknown as { __seen: Seen }).__seen;
    return { tasks: [...s.tasks], scripts: [...s.scripts], circles: s.circles };
  });

async function measure(page: Page, c: Case): Promise<Load> {
  await page.goto(c.link);
  await page.locator('canvas:visible, .scaling-plot').first().waitFor({ timeout: 60_000 });
  await page.waitForTimeout(c.afterLoad ? 1000 : 2000);
  const loaded = await seenNow(page);
  if (!c.afterLoad) return { load: loaded.tasks, paste: [], scripts: loaded.scripts, circles: loaded.circles };
  await c.afterLoad(page);
  await page.waitForTimeout(2000);
  const after = await seenNow(page);
  const paste = after.tasks.slice(loaded.tasks.length);
  return { load: loaded.tasks, paste, scripts: loaded.scripts, circles: after.circles };
}

/**
 * The page as it stands, without its scripts (and their preloads), as an HTML document: what the
 * browser must parse, lay out and paint for the same picture with no app code running.
 */
const staticCopy = (page: Page): Promise<string> =>
  page.evaluate(() => {
    const root = document.documentElement.cloneNode(true) as HTMLElement;
    for (const el of root.querySelectorAll('script, link[rel="modulepreload"]')) el.remove();
    return `<!doctype html>\n${root.outerHTML}`;
  });

/** Loads `html` at `url` (a path of the preview's origin, so the page's stylesheets load as they do for the app). */
async function measureCopy(page: Page, url: string, html: string): Promise<Load> {
  await page.route(url, (route) => route.fulfill({ body: html, contentType: 'text/html' }));
  return measure(page, { label: 'static copy', link: url });
}

function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
}

/** Installed before any script of the page: records long tasks and circles added per delivery. */
function observe(): void {
  const seen = { tasks: [] as number[], scripts: [] as number[], circles: 0 };
  (window as unknown as { __seen: typeof seen }).__seen = seen;
  new PerformanceObserver((list) => {
    for (const e of list.getEntries()) seen.tasks.push(e.duration);
  }).observe({ type: 'longtask', buffered: true });
  // Chromium's Long Animation Frames (not in TypeScript's DOM types yet): each frame's scripts.
  new PerformanceObserver((list) => {
    for (const e of list.getEntries() as unknown as { scripts: { duration: number }[] }[])
      seen.scripts.push(Math.max(0, ...e.scripts.map((x) => x.duration)));
  }).observe({ type: 'long-animation-frame', buffered: true });
  new MutationObserver((records) => {
    let n = 0;
    for (const r of records)
      for (const node of r.addedNodes) if ((node as Element).getAttribute?.('data-testid') === 'control-point') n++;
    seen.circles = Math.max(seen.circles, n);
  }).observe(document, { childList: true, subtree: true });
}

/** The link the app writes for a 2,000-point polygon (its points travel in the #z= fragment). */
async function bigLink(page: Page, base: string): Promise<string> {
  await page.goto(`${base}?view=2d&pts=3&a=3&lv=3&p=0,0;1,0;1,1`);
  await paste(page, bigPolygon(), 2000);
  for (let i = 0; i < 100 && !page.url().includes('#z='); i++) await page.waitForTimeout(100);
  await page.waitForTimeout(400); // the throttled writer's last write
  return page.url().slice(base.length);
}

/** The row of a link's runs on one build. */
function row(c: Case, runs: readonly Load[]): string {
  const load = runs.map((r) => Math.max(0, ...r.load));
  const paste = runs.map((r) => Math.max(0, ...r.paste));
  const pasted = c.afterLoad
    ? [median(runs.map((r) => r.paste.length)), median(paste).toFixed(0), Math.max(...paste).toFixed(0)]
    : ['', '', ''];
  const circles = Math.max(...runs.map((r) => r.circles));
  const script = runs.map((r) => Math.max(0, ...r.scripts));
  const cells = [median(load), Math.max(...load), median(script), Math.max(...script)].map((x) => x.toFixed(0));
  return `| ${[c.label, ...cells, ...pasted, circles].join(' | ')} |`;
}

const previews = await Promise.all(DISTS.map((dist, i) => startPreview(PORT + i, dist)));
try {
  const browser = await chromium.launch(CHROMIUM);
  const setup = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  CASES.push({ label: '2D link of a 2,000-point polygon (#z=) lv=3', link: await bigLink(setup, previews[0].base) });
  await setup.close();
  console.log(`asub long tasks: headless Chromium, ${cpus().length} cores, ${RUNS} loads per link and build`);
  console.log(`builds: ${DISTS.join(', ')} (in turns); the longest task: the median run's and the worst run's`);
  console.log(
    '| link | load: longest task, median (ms) | load: worst (ms) | longest script, median (ms) |' +
      ' script: worst (ms) | paste: long tasks (median) | paste: longest, median (ms) | paste: worst (ms) |' +
      ' most circles in one task |',
  );
  console.log('|---|---|---|---|---|---|---|---|---|');
  for (const c of CASES.filter((c) => !ONLY || ONLY.some((t) => c.label.includes(t)))) {
    const runs: Load[][] = DISTS.map(() => []);
    const copies: Load[] = [];
    let copy = '';
    for (let run = 0; run < RUNS; run++) {
      for (const [i, preview] of previews.entries()) {
        const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
        await page.addInitScript(observe);
        runs[i].push(await measure(page, { ...c, link: `${preview.base}${c.link}` }));
        if (i === 0 && run === 0) copy = await staticCopy(page);
        await page.close();
      }
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
      await page.addInitScript(observe);
      copies.push(await measureCopy(page, `${previews[0].base}static-copy.html`, copy));
      await page.close();
    }
    for (const [i, dist] of DISTS.entries())
      console.log(row(DISTS.length > 1 ? { ...c, label: `${c.label} [${dist}]` } : c, runs[i]));
    console.log(row({ ...c, label: `${c.label} [static copy, no script]`, afterLoad: undefined }, copies));
  }
  await browser.close();
} finally {
  for (const preview of previews) preview.stop();
}
