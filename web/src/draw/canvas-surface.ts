// The Surface over a canvas 2D context.

import type { Paint, Surface, Tag, TextStyle } from './surface';

const NO_DASH: number[] = [];

/** Strokes the halo (if any), fills, then strokes, the context's current path. */
function paint(ctx: CanvasRenderingContext2D, p: Paint): void {
  if (p.halo) {
    ctx.globalAlpha = 1;
    ctx.setLineDash(NO_DASH);
    ctx.lineCap = 'butt';
    ctx.strokeStyle = p.halo.stroke;
    ctx.lineWidth = p.halo.width;
    ctx.stroke();
  }
  if (p.fill) {
    ctx.globalAlpha = p.fillOpacity ?? p.opacity ?? 1;
    ctx.fillStyle = p.fill;
    ctx.fill();
  }
  if (p.stroke) {
    ctx.globalAlpha = p.opacity ?? 1;
    ctx.strokeStyle = p.stroke;
    ctx.lineWidth = p.width ?? 1;
    ctx.lineCap = p.cap ?? 'round';
    ctx.setLineDash((p.dash ?? NO_DASH) as number[]);
    ctx.stroke();
  }
  ctx.globalAlpha = 1;
}

const ALIGN = { start: 'start', middle: 'center' } as const;

function text(ctx: CanvasRenderingContext2D, x: number, y: number, text: string, s: TextStyle): void {
  ctx.font = `${s.italic ? 'italic ' : ''}${s.size}px ${s.family}`;
  ctx.setLineDash(NO_DASH);
  const align = ctx.textAlign;
  const baseline = ctx.textBaseline;
  if (s.anchor) ctx.textAlign = ALIGN[s.anchor];
  if (s.baseline) ctx.textBaseline = s.baseline;
  ctx.globalAlpha = s.opacity ?? 1;
  if (s.halo) {
    ctx.strokeStyle = s.halo;
    ctx.lineWidth = 3;
    ctx.strokeText(text, x, y);
  }
  ctx.fillStyle = s.fill;
  ctx.fillText(text, x, y);
  ctx.globalAlpha = 1;
  ctx.textAlign = align;
  ctx.textBaseline = baseline;
}

/** A framed group: moved to its place and clipped to it, the context as it was after. */
function framed(ctx: CanvasRenderingContext2D, frame: NonNullable<Tag['frame']>, body: () => void): void {
  ctx.save();
  try {
    ctx.translate(frame.x, frame.y);
    ctx.beginPath();
    ctx.rect(0, 0, frame.width, frame.height);
    ctx.clip();
    body();
  } finally {
    ctx.restore();
  }
}

export function canvasSurface(ctx: CanvasRenderingContext2D): Surface {
  ctx.lineJoin = 'round';
  ctx.lineCap = 'round';
  return {
    minStep: 0.5,
    path(p, trace) {
      ctx.beginPath();
      trace(ctx);
      paint(ctx, p);
    },
    circle(x, y, r, p) {
      ctx.beginPath();
      ctx.arc(x, y, r, 0, 2 * Math.PI);
      paint(ctx, p);
    },
    text(x, y, t, s) {
      text(ctx, x, y, t, s);
    },
    group(tag, body) {
      if (tag.frame) framed(ctx, tag.frame, body);
      else body();
    },
  };
}
