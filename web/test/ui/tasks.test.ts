import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { afterNextFrame, pageRendered } from '../../src/ui/tasks';

// Frames are driven by hand: a fake requestAnimationFrame queue beside vitest's fake timers.
let frames: (() => void)[] = [];
const renderFrame = (): void => {
  const now = frames;
  frames = [];
  for (const f of now) f();
};

beforeEach(() => {
  vi.useFakeTimers();
  frames = [];
  vi.stubGlobal('requestAnimationFrame', (f: () => void) => frames.push(f));
  vi.stubGlobal('cancelAnimationFrame', (id: number) => {
    frames[id - 1] = () => undefined;
  });
});
afterEach(() => {
  vi.useRealTimers();
  vi.unstubAllGlobals();
});

describe('afterNextFrame', () => {
  it('runs once, in a task after the frame, not inside it', () => {
    const run = vi.fn();
    afterNextFrame(run);
    vi.advanceTimersByTime(1000);
    expect(run).not.toHaveBeenCalled(); // no frame yet, no fallback asked for
    renderFrame();
    expect(run).not.toHaveBeenCalled(); // the frame's own task is left alone
    vi.advanceTimersByTime(0);
    expect(run).toHaveBeenCalledTimes(1);
    renderFrame();
    vi.advanceTimersByTime(1000);
    expect(run).toHaveBeenCalledTimes(1);
  });

  it('runs after the fallback when no frame comes, once, and never after a cancel', () => {
    const late = vi.fn();
    afterNextFrame(late, 100);
    vi.advanceTimersByTime(100);
    expect(late).toHaveBeenCalledTimes(1);
    renderFrame();
    vi.advanceTimersByTime(1000);
    expect(late).toHaveBeenCalledTimes(1);

    const cancelled = vi.fn();
    const cancel = afterNextFrame(cancelled, 100);
    renderFrame();
    cancel();
    vi.advanceTimersByTime(1000);
    expect(cancelled).not.toHaveBeenCalled();
  });

  it('pageRendered resolves in a hidden tab too', async () => {
    let done = false;
    void pageRendered().then(() => {
      done = true;
    });
    await vi.advanceTimersByTimeAsync(100);
    expect(done).toBe(true);
  });
});
