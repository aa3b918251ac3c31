// The levels as a story, for a projector: level by level, first the new points next to one vertex
// from their stencils (with the Fig. 3 construction for the ternary 3-point scheme), then the whole
// level; play with a speed, pause, step by keyboard; in the URL; embedded and locked too.
import { expect, type Page, test } from '@playwright/test';

const LINK = 'view=2d&pts=3&a=3&lv=3&closed=1&p=0,0;4,3;8.5,0.8;4.5,-3';
const param = (page: Page): string | null => new URL(page.url()).searchParams.get('story');
const status = (page: Page) => page.getByTestId('story-status');

async function step(page: Page, level: number, part: 'stencil' | 'all'): Promise<void> {
  await expect(status(page)).toHaveAttribute('data-level', String(level));
  await expect(status(page)).toHaveAttribute('data-part', part);
}

test('a story starts at level 1 at a vertex, steps by buttons and keys, and lives in the URL', async ({ page }) => {
  await page.goto(`./?${LINK}`);
  await page.getByTestId('story-toggle').click();
  await step(page, 1, 'stencil');
  await expect.poll(() => param(page)).toBe('1,0,1,s,1');
  // Vertex 1 of the 4-point polygon: the new points 2 and 4 of level 1, with the construction.
  const fresh = page.locator('.story-new');
  await expect(fresh).toHaveCount(2);
  expect(await fresh.evaluateAll((els) => els.map((e) => e.getAttribute('data-index')))).toEqual(['2', '4']);
  await expect(page.locator('.story .f3-new')).toHaveCount(2);
  await page.getByTestId('story-forward').click();
  await step(page, 1, 'all');
  await expect(fresh).toHaveCount(0);
  await page.getByTestId('story-forward').focus();
  await page.keyboard.press('ArrowRight');
  await step(page, 2, 'stencil');
  // At level 2 the vertex's coarse index is 3: the new points 8 and 10.
  expect(await fresh.evaluateAll((els) => els.map((e) => e.getAttribute('data-index')))).toEqual(['8', '10']);
  await page.keyboard.press('ArrowLeft');
  await step(page, 1, 'all');
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => param(page)).toBe('2,0,1,s,1');
  // The link reproduces the step.
  const url = page.url();
  await page.goto(url);
  await step(page, 2, 'stencil');
  await expect(fresh).toHaveCount(2);
  await page.getByTestId('story-toggle').click();
  await expect.poll(() => param(page)).toBeNull();
});

test('play runs to the last level at the chosen speed and stops; pause holds the step', async ({ page }) => {
  await page.goto(`./?${LINK}&story=1,0,1,s,0.5`);
  await step(page, 1, 'stencil');
  await expect(page.getByTestId('story-speed')).toHaveValue('0.5');
  const play = page.getByTestId('story-play');
  await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'true');
  await step(page, 3, 'all');
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  await expect(page.getByTestId('story-forward')).toBeDisabled();
  // Again from the start, then pause: the step holds.
  await play.click();
  await expect(status(page)).toHaveAttribute('data-level', '1');
  await play.click();
  await expect(play).toHaveAttribute('aria-pressed', 'false');
  const held = await status(page).getAttribute('data-part');
  const level = await status(page).getAttribute('data-level');
  await page.waitForTimeout(1200);
  await expect(status(page)).toHaveAttribute('data-level', level ?? '');
  await expect(status(page)).toHaveAttribute('data-part', held ?? '');
});

test('the story works embedded and with every lock', async ({ page }) => {
  const lock = 'points,arity,levels,closed,edit,layers,compare,view,preset';
  await page.goto(`./?${LINK}&story=1,0,2,s,1&embed=1&lock=${lock}`);
  await expect(page.getByTestId('story')).toBeVisible();
  await step(page, 1, 'stencil');
  await page.getByTestId('story-forward').click();
  await step(page, 1, 'all');
  await page.getByTestId('story-forward').press('ArrowRight');
  await step(page, 2, 'stencil');
  await expect.poll(() => param(page)).toBe('2,0,2,s,1');
  await expect(page.getByTestId('notice')).toHaveCount(0);
});

test('a story step that is not in the picture is reported and left out', async ({ page }) => {
  await page.goto(`./?${LINK}&story=9,0,1,s,1`);
  await expect(page.getByTestId('notice')).toContainText('story:');
  await expect(status(page)).toHaveText('');
});

test('a vertex the shape has not is refused with a notice, and the story stays where it was', async ({ page }) => {
  // Before, 5 or -1 left the story on its vertex without a word, and 2.5 went to vertex 3.
  await page.goto(`./?${LINK}&story=1,0,1,s,1`);
  const vertex = page.getByTestId('story-vertex');
  await expect(vertex).toHaveAttribute('max', '3');
  for (const typed of ['4', '-1', '2.5']) {
    await vertex.fill(typed);
    await vertex.press('Enter');
    await expect(page.getByTestId('story').getByTestId('notice')).toHaveText(
      'Shape 1 has vertices 0 to 3. The story stays at vertex 1.',
    );
    await expect(vertex).toHaveValue('1');
    await expect.poll(() => param(page)).toBe('1,0,1,s,1');
  }
  await vertex.fill('3');
  await vertex.press('Enter');
  await expect.poll(() => param(page)).toBe('1,0,3,s,1');
  await expect(page.getByTestId('story').getByTestId('notice')).toHaveCount(0);
  await expect(status(page)).toContainText('next to vertex 3');
});
