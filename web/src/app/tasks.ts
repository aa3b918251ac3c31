// Startup work cut into tasks: the page builds its shell in one task, lets the browser lay it out
// and paint it, then builds the shown view in another, so that no single task holds the main
// thread for the whole start (a long task blocks input and is what the browser reports as jank).

/** The most a hidden page waits: a background tab runs no animation frames until it is shown. */
const FRAME_WAIT_MS = 100;

/**
 * Resolves in a task of its own after the browser's next rendering (style, layout, paint), or after
 * FRAME_WAIT_MS when no frame comes (a hidden tab). A layout the next task forces is then cheap: the
 * document was laid out between the two.
 */
export function afterNextFrame(): Promise<void> {
  return new Promise((resolve) => {
    let done = false;
    const finish = (): void => {
      if (done) return;
      done = true;
      resolve();
    };
    // A timer set inside the frame callback runs after that frame's rendering.
    requestAnimationFrame(() => setTimeout(finish, 0));
    setTimeout(finish, FRAME_WAIT_MS);
  });
}

/** Resolves in a task of its own (the browser may handle input and other tasks before it). */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}
