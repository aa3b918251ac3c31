// A Surface that keeps the drawing calls made on it, to be made again on another surface later:
// the screen draws a heavy picture over several frames from them (playground/progressive-canvas.ts)
// with the same drawing code as the SVG and PNG exports.

import type { Surface } from './surface';

/** One call of a picture's drawing (a path, a circle, a text, or a whole group), made on `target`. */
export type DrawCall = (target: Surface) => void;

/**
 * A surface that draws nothing and returns what was asked of it, in order. `minStep` is that of the
 * surface the calls will be made on (the drawing code reads it while it traces).
 */
export function recordingSurface(minStep: number): { surface: Surface; calls: DrawCall[] } {
  const calls: DrawCall[] = [];
  let into = calls;
  const surface: Surface = {
    minStep,
    path: (paint, trace, tag) => into.push((t) => t.path(paint, trace, tag)),
    circle: (x, y, r, paint, tag) => into.push((t) => t.circle(x, y, r, paint, tag)),
    text: (x, y, text, style, tag) => into.push((t) => t.text(x, y, text, style, tag)),
    group(tag, body) {
      // A group is made again whole, as one call (an SVG target keeps its element).
      const outer = into;
      const inner: DrawCall[] = [];
      into = inner;
      try {
        body();
      } finally {
        into = outer;
      }
      into.push((t) =>
        t.group(tag, () => {
          for (const call of inner) call(t);
        }),
      );
    },
  };
  return { surface, calls };
}
