// The browser examples of the wasm package's README (core-rs/README.md) run in Chromium as written,
// each line's stated value checked (tests/unit/readme-blocks.ts): the page without a bundler (its
// import map and main.js, served with the built package under node_modules/asub), and the Vite
// examples (a page, and a page with its worker) built by `vite build` and served by Vite's
// development server, in a project where the package is installed as npm would install it.

import { cpSync, mkdirSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { extname, join } from 'node:path';
import { expect, type Page, test } from '@playwright/test';
import { build, createServer } from 'vite';
import { type Block, checksPath, pkgDir, readmeBlocks, runnable } from '../unit/readme-blocks';

const ORIGIN = 'http://readme.test';
const blocks = readmeBlocks();
const CHECKS = "import './readme-checks.js';";
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
};

/** Serves `files` (URL path to file path, or a function of the path) at ORIGIN. */
async function serve(page: Page, file: (path: string) => string | null): Promise<void> {
  await page.route(`${ORIGIN}/**`, async (route) => {
    const path = new URL(route.request().url()).pathname;
    const found = file(path);
    if (found === null) return route.fulfill({ status: 404, body: `no ${path}` });
    return route.fulfill({ body: readFileSync(found), contentType: TYPES[extname(found)] ?? 'text/plain' });
  });
}

/** Opens `url`, waits for the example's checks to finish, and asserts that all ran and held. */
async function expectExample(page: Page, url: string, checks: number): Promise<void> {
  const errors: string[] = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    // A failed load is reported below with its URL (a browser's own favicon request is no error).
    if (m.text().startsWith('Failed to load resource')) return;
    if (m.type() === 'error' || m.type() === 'warning') errors.push(m.text());
  });
  page.on('response', (r) => {
    if (r.status() >= 400 && !r.url().endsWith('/favicon.ico')) errors.push(`${r.status()} ${r.url()}`);
  });
  await page.goto(url);
  const handle = await page.waitForFunction(() => (globalThis as { __readmeResult?: unknown }).__readmeResult, null, {
    timeout: 20_000,
  });
  const record = (await handle.jsonValue()) as { checks: number; failures: string[] };
  expect(record.failures).toEqual([]);
  expect(record.checks, 'every check the example states ran').toBe(checks);
  expect(errors).toEqual([]);
}

function only(lang: string, tag: string): Block {
  const found = blocks.filter((b) => b.lang === lang && b.tag === tag);
  expect(found).toHaveLength(1);
  return found[0];
}

test('the browser example runs without a bundler, from its import map', async ({ page }) => {
  const dir = mkdtempSync(join(tmpdir(), 'asub-readme-page-'));
  try {
    const main = runnable(only('js', 'browser'), CHECKS);
    expect(main.checks).toBeGreaterThan(0);
    writeFileSync(join(dir, 'index.html'), only('html', '').code);
    writeFileSync(join(dir, 'main.js'), main.code);
    cpSync(checksPath, join(dir, 'readme-checks.js'));
    await serve(page, (path) => {
      if (path.startsWith('/node_modules/asub/')) return join(pkgDir, path.slice('/node_modules/asub/'.length));
      return ['/index.html', '/main.js', '/readme-checks.js'].includes(path) ? join(dir, path) : null;
    });
    await expectExample(page, `${ORIGIN}/index.html`, main.checks);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});

test.describe('the Vite examples', () => {
  // One Vite project for both tests: the package copied into node_modules (as npm installs it,
  // so that the development server pre-bundles it as it would), each `js vite` block a page, each
  // `js worker` block the file its first line names.
  let dir = '';
  const pages: { name: string; checks: number }[] = [];

  test.beforeAll(() => {
    dir = mkdtempSync(join(tmpdir(), 'asub-readme-vite-'));
    mkdirSync(join(dir, 'node_modules'));
    cpSync(pkgDir, join(dir, 'node_modules', 'asub'), { recursive: true });
    cpSync(checksPath, join(dir, 'readme-checks.js'));
    for (const block of blocks.filter((b) => b.lang === 'js' && b.tag === 'worker')) {
      expect(block.file, `README line ${block.line}: a worker block names its file`).toBeTruthy();
      expect(runnable(block, '').checks, 'checks run on the page, not in a worker').toBe(0);
      writeFileSync(join(dir, block.file as string), block.code);
    }
    for (const block of blocks.filter((b) => b.lang === 'js' && b.tag === 'vite')) {
      const name = `page-${block.line}`;
      const made = runnable(block, CHECKS);
      expect(made.checks).toBeGreaterThan(0);
      writeFileSync(join(dir, `${name}.js`), made.code);
      writeFileSync(join(dir, `${name}.html`), `<!doctype html>\n<script type="module" src="./${name}.js"></script>\n`);
      pages.push({ name, checks: made.checks });
    }
    expect(pages.length).toBeGreaterThanOrEqual(2);
  });

  test.afterAll(() => rmSync(dir, { recursive: true, force: true }));

  test('run when built by vite build', async ({ page }) => {
    test.setTimeout(120_000);
    const input = Object.fromEntries(pages.map((p) => [p.name, join(dir, `${p.name}.html`)]));
    await build({
      root: dir,
      configFile: false,
      logLevel: 'warn',
      build: { outDir: 'dist', rollupOptions: { input } },
    });
    await serve(page, (path) => (path.includes('..') ? null : join(dir, 'dist', path)));
    for (const p of pages) await expectExample(page, `${ORIGIN}/${p.name}.html`, p.checks);
  });

  test("run on Vite's development server", async ({ page }) => {
    test.setTimeout(120_000);
    const server = await createServer({
      root: dir,
      configFile: false,
      logLevel: 'warn',
      server: { host: '127.0.0.1', port: 0 },
    });
    try {
      await server.listen();
      const url = server.resolvedUrls?.local[0];
      expect(url).toBeTruthy();
      for (const p of pages) await expectExample(page, `${url}${p.name}.html`, p.checks);
    } finally {
      await server.close();
    }
  });
});
