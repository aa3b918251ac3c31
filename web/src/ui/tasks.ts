// Work cut into tasks of the main thread: a long task blocks input, and it is what the browser
// reports as jank. The page's start (main.ts) and the control points' circles of a large paste
// (playground/handles.ts) both wait for the browser's rendering between their pieces.

/** The most a hidden page waits for a frame: a background tab runs none until it is shown. */
const FRAME_WAIT_MS = 100;

/**
 * Runs `run` in a task of its own right after the browser's next rendering (style, layout,
 * paint): a timer set inside the frame callback runs after that frame. The work then neither lengthens
 * the frame's task nor leaves its style and layout to it, and a layout it forces is cheap (the page
 * was just laid out). After `waitAtMostMs` without a frame it runs anyway. Returns a cancel.
 */
export function afterNextFrame(run: () => void, waitAtMostMs = Number.POSITIVE_INFINITY): () => void {
  let timer: ReturnType<typeof setTimeout> | null = null;
  let fallback: ReturnType<typeof setTimeout> | null = null;
  let done = false;
  const finish = (): void => {
    if (done) return;
    cancel();
    run();
  };
  const frame = requestAnimationFrame(() => {
    timer = setTimeout(finish, 0);
  });
  if (Number.isFinite(waitAtMostMs)) fallback = setTimeout(finish, waitAtMostMs);
  const cancel = (): void => {
    done = true;
    cancelAnimationFrame(frame);
    if (timer !== null) clearTimeout(timer);
    if (fallback !== null) clearTimeout(fallback);
  };
  return cancel;
}

/** Resolves after the next rendering (afterNextFrame), or after FRAME_WAIT_MS in a hidden tab. */
export function pageRendered(): Promise<void> {
  return new Promise((resolve) => afterNextFrame(resolve, FRAME_WAIT_MS));
}

/** Resolves in a task of its own (the browser may handle input and other tasks before it). */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
