// A lesson from end to end: a teacher's embedded links in a course page's iframe, and a student
// who reads them with the mouse, the keyboard and a screen reader's view, on a laptop and a phone.
import { expect, type FrameLocator, type Page, test } from '@playwright/test';

/** A plain course page with the link in an iframe of the given size; returns the frame. */
async function coursePage(page: Page, baseURL: string | undefined, query: string, w: number, h: number) {
  const src = new URL(`./?${query}`, baseURL).href;
  await page.setContent(
    `<!doctype html><body style="margin:0"><iframe src="${src}" width="${w}" height="${h}" ` +
      'title="lesson" style="border:0;display:block"></iframe></body>',
  );
  return page.frameLocator('iframe');
}

/** Whether the element's box lies inside the iframe's box (the part of the page the student sees). */
async function inFrame(page: Page, frame: FrameLocator, testid: string): Promise<boolean> {
  const outer = await page.locator('iframe').boundingBox();
  const inner = await frame.getByTestId(testid).boundingBox();
  if (!outer || !inner) return false;
  return inner.y >= outer.y - 1 && inner.y + inner.height <= outer.y + outer.height + 1;
}

test('an embedded scaling view taller than its frame scrolls: the last table rows can be read', async ({
  page,
  baseURL,
}) => {
  // The smoothness tab is a plot and a table of 30-odd rows: far more than 480 px.
  const frame = await coursePage(page, baseURL, 'view=scaling&pts=3&a=3&tab=smooth&embed=1', 640, 480);
  const rows = frame.getByTestId('smoothness-table').locator('tbody tr');
  await expect(rows.first()).toBeVisible();
  await rows.last().evaluate((el) => el.setAttribute('data-testid', 'last-row'));
  expect(await inFrame(page, frame, 'last-row')).toBe(false);
  // The wheel, as a student would: the frame's content moves until the last row is in sight.
  const box = (await page.locator('iframe').boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await expect
    .poll(async () => {
      await page.mouse.wheel(0, 600);
      return inFrame(page, frame, 'last-row');
    })
    .toBe(true);
});

test('the Share dialog takes the keyboard focus when opened and gives it back when closed', async ({ page }) => {
  await page.goto('./?view=2d&pts=3&a=3&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '36');
  const open = page.getByTestId('share-open');
  const panel = page.getByTestId('share-panel');
  const focusInPanel = () => panel.evaluate((el) => el.contains(document.activeElement));
  // Enter on the header's button: the dialog is at the end of the page, after every control point,
  // so its options must be where the focus goes, not a hundred Tab presses away.
  await open.focus();
  await page.keyboard.press('Enter');
  await expect(panel).toBeVisible();
  expect(await focusInPanel()).toBe(true);
  await page.keyboard.press('Space');
  await expect(page.getByTestId('share-embed')).not.toBeChecked();
  await expect
    .poll(async () => new URL(await page.getByTestId('share-url').inputValue()).searchParams.get('embed'))
    .toBeNull();
  // Escape closes it and the focus is back on the button, not lost to the page's body.
  await page.keyboard.press('Escape');
  await expect(panel).toBeHidden();
  await expect(open).toBeFocused();
  // The same with the close button.
  await page.keyboard.press('Enter');
  await expect(panel).toBeVisible();
  await page.getByTestId('share-close').focus();
  await page.keyboard.press('Enter');
  await expect(panel).toBeHidden();
  await expect(open).toBeFocused();
});

test('no view sits inside a live region: a screen reader hears the notices, not every redraw', async ({ page }) => {
  // A live region around the app (it was on <main>, for the "Loading the core…" line) made every
  // change inside it an announcement: the readouts on each drag step, the tables, the point labels.
  const liveAround = (sel: string) =>
    page.locator(sel).evaluate((el) => {
      const found: string[] = [];
      for (let e: Element | null = el; e; e = e.parentElement) {
        const live = e.getAttribute('aria-live');
        const role = e.getAttribute('role');
        if ((live !== null && live !== 'off') || role === 'status' || role === 'alert' || role === 'log')
          found.push(`${e.tagName.toLowerCase()}#${e.id}`);
      }
      return found;
    });
  await page.goto('./?view=2d&pts=3&a=3&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '36');
  expect(await liveAround('#view-2d')).toEqual([]);
  expect(await liveAround('#side-panel')).toEqual([]);
  // The analysis section is rewritten whole on every analysis: one status line says what it found.
  await expect(page.getByTestId('smoothness-class')).toBeVisible();
  expect(await liveAround('[data-testid=smoothness-class]')).toEqual([]);
  await expect(page.getByTestId('analysis-status')).toHaveText(/^Analysis of .*ternary 3-point.*: .+\.$/);
  await page.goto('./space.html');
  await expect(page.locator('canvas').first()).toBeVisible();
  expect(await liveAround('canvas >> nth=0')).toEqual([]);
});

test('an embedded 3D view in a portrait frame (a phone) stacks its panels instead of squeezing them', async ({
  page,
  baseURL,
}) => {
  // Two panels (the control polygon and level 3) side by side in 390 px were 195 px wide each, the
  // sphere a third of the frame's height and the panel's caption cut off at its edge.
  const frame = await coursePage(page, baseURL, 'view=3d&curve=baseball&L=3&embed=1', 390, 844);
  const canvases = frame.locator('.space-panel canvas');
  await expect(canvases).toHaveCount(2);
  await expect.poll(async () => (await canvases.first().boundingBox())?.width ?? 0).toBeGreaterThan(0.9 * 390);
  for (const c of await canvases.all()) {
    const b = (await c.boundingBox())!;
    expect(b.width).toBeGreaterThan(0.9 * 390);
    expect(b.height).toBeGreaterThan(0.4 * 844);
  }
  // A landscape frame keeps them side by side.
  await page.locator('iframe').evaluate((f: HTMLIFrameElement) => {
    f.width = '640';
    f.height = '360';
  });
  await expect.poll(async () => (await canvases.first().boundingBox())?.width ?? 0).toBeLessThan(0.6 * 640);
});

test.describe('a phone-sized screen', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  test('the scaling view: Undo and Redo do not cover the tabs', async ({ page }) => {
    await page.goto('./?view=scaling&pts=3&a=3&tab=mask');
    await expect(page.getByTestId('scaling-tab-smooth')).toBeVisible();
    await expect(page.getByTestId('scaling-undo')).toBeVisible();
    const boxes = async (ids: string[]) =>
      Promise.all(ids.map(async (id) => (await page.getByTestId(id).boundingBox())!));
    const tabs = await boxes(['scaling-tab-plot', 'scaling-tab-mask', 'scaling-tab-smooth']);
    const history = await boxes(['scaling-undo', 'scaling-redo']);
    const overlap = (a: (typeof tabs)[0], b: (typeof tabs)[0]) =>
      a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
    for (const t of tabs) for (const b of history) expect(overlap(t, b)).toBe(false);
    // And all of them within the screen's width.
    for (const b of [...tabs, ...history]) expect(b.x + b.width).toBeLessThanOrEqual(390);
    // The tab the student chose takes a tap (not the Undo button drawn over it).
    await page.getByTestId('scaling-tab-smooth').tap();
    await expect(page.getByTestId('smoothness-table')).toBeVisible();
  });
});

test('a number field left empty or holding no number keeps the lesson and says so (it asked for 0)', async ({
  page,
}) => {
  const params = () => new URL(page.url()).searchParams;
  /** Clears the field, types `text` (maybe nothing) and leaves it with Tab, as a student would. */
  const typeAndLeave = async (testid: string, text: string) => {
    const field = page.getByTestId(testid);
    await field.click();
    await page.keyboard.press('Control+a');
    await page.keyboard.press('Backspace');
    if (text) await page.keyboard.type(text);
    await page.keyboard.press('Tab');
  };
  await page.goto('./?view=scaling&pts=3&a=3&lv=4&sa=5');
  await expect(page.getByTestId('scaling-level')).toHaveValue('4');
  for (const text of ['', 'abc', '1e309']) {
    // The cascade level is the 2D picture's level too: an empty field set it to 0 for every view.
    await typeAndLeave('scaling-level', text);
    await expect(page.locator('#view-scaling').getByTestId('notice')).toContainText('Cascade level L');
    await expect(page.getByTestId('scaling-level')).toHaveValue('4');
    expect(params().get('lv')).toBe('4');
    // The side panel's arity: the message said 'got 0' for a field that held no 0.
    await typeAndLeave('scheme-arity', text);
    const notice = page.locator('#side-panel').getByTestId('notice').first();
    await expect(notice).toContainText('Arity a');
    await expect(notice).not.toContainText('got 0');
    await expect(page.getByTestId('scheme-arity')).toHaveValue('3');
  }
  await page.goto('./?view=2d&pts=3&a=3&lv=1&closed=1&p=0,0;3,0;3,3;0,3&f3=0,2');
  await expect(page.getByTestId('fig3-vertex')).toHaveValue('2');
  for (const text of ['', 'abc']) {
    await typeAndLeave('fig3-vertex', text);
    await expect(page.locator('#side-panel').getByTestId('notice').first()).toContainText('vertex');
    await expect(page.getByTestId('fig3-vertex')).toHaveValue('2');
    await typeAndLeave('fig3-shape', text);
    await expect(page.locator('#side-panel').getByTestId('notice').first()).not.toContainText('shape 0');
    await expect(page.locator('#side-panel').getByTestId('notice').first()).toContainText(
      'The polygon of the construction',
    );
    await expect(page.getByTestId('fig3-shape')).toHaveValue('1');
  }
  await expect.poll(() => params().get('f3')).toBe('0,2');
  expect(params().get('lv')).toBe('1');
});

test('a number on its way in is not called "not a number" before the field is left', async ({ page }) => {
  await page.goto('./?view=2d&pts=3&a=3&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
  const levels = page.getByTestId('scheme-levels');
  await levels.click();
  await page.keyboard.press('Control+a');
  await page.keyboard.type('1e');
  await expect(page.locator('#side-panel').getByText('is not a number')).toHaveCount(0);
  await page.keyboard.press('Tab');
  await expect(page.locator('#side-panel').getByText('is not a number')).toHaveCount(1);
  // The "1" waited for a pause in the typing, and "1e" came before it: the level stayed 2.
  await expect(levels).toHaveValue('2');
  expect(new URL(page.url()).searchParams.get('lv')).toBe('2');
});

test('typed digits wait for a pause: typing 10 asks for level 10, not 1 on the way; a step applies at once', async ({
  page,
}) => {
  await page.goto('./?view=2d&pts=4&a=2&lv=2&closed=1&p=0,0;3,0;3,3;0,3');
  const levels = page.getByTestId('scheme-levels');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '16');
  await levels.click();
  await page.keyboard.press('Control+a');
  await page.keyboard.type('10'); // "1", then "10", a keystroke apart
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', String(4 * 2 ** 10));
  await expect.poll(() => new URL(page.url()).searchParams.get('lv')).toBe('10');
  // One step in the history: undo goes back to level 2, not to a level 1 nobody asked for.
  await page.getByTestId('undo').click();
  await expect(levels).toHaveValue('2');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '16');
  // The arrow keys step the field, each step applied (at once: web/test/ui/number-field.test.ts).
  await levels.focus();
  await page.keyboard.press('ArrowUp');
  await expect(page.getByTestId('refined-curve')).toHaveAttribute('data-point-count', '32');
});
