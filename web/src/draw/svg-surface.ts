// The Surface as SVG: markup for a standalone file, or live elements under a parent on the page.
// Both write the same elements and attributes; text always goes in escaped (string) or through
// textContent (elements), never as markup.

import { SVG_NS } from '../ui/svg';
import type { Paint, Surface, Tag, TextStyle } from './surface';
import { SvgPath } from './svg-path';

type Attrs = [string, string | number][];

function paintAttrs(p: Paint): Attrs {
  const out: Attrs = [
    ['fill', p.fill ?? 'none'],
    ['stroke', p.stroke ?? 'none'],
  ];
  if (p.stroke) out.push(['stroke-width', p.width ?? 1]);
  if (p.stroke && p.dash && p.dash.length > 0) out.push(['stroke-dasharray', p.dash.join(' ')]);
  if (p.stroke && p.cap) out.push(['stroke-linecap', p.cap]);
  if (p.opacity !== undefined && p.opacity !== 1) out.push(['opacity', p.opacity]);
  if (p.fill && p.fillOpacity !== undefined && p.fillOpacity !== 1)
    out.push(['fill-opacity', round(p.fillOpacity, 1000)]);
  return out;
}

/** A halo's own stroke, under the path's (see Paint.halo). */
function haloAttrs(halo: NonNullable<Paint['halo']>): Attrs {
  return [
    ['class', 'halo'],
    ['fill', 'none'],
    ['stroke', halo.stroke],
    ['stroke-width', round(halo.width, 1000)],
    ['stroke-linecap', 'butt'],
  ];
}

function tagAttrs(tag: Tag | undefined): Attrs {
  const out: Attrs = [];
  if (tag?.class) out.push(['class', tag.class]);
  for (const [k, v] of Object.entries(tag?.data ?? {})) out.push([`data-${k}`, v]);
  return out;
}

function textAttrs(s: TextStyle): Attrs {
  const out: Attrs = [
    ['font-family', s.family],
    ['font-size', s.size],
    ['fill', s.fill],
  ];
  if (s.italic) out.push(['font-style', 'italic']);
  if (s.halo) out.push(['stroke', s.halo], ['stroke-width', 3], ['paint-order', 'stroke']);
  if (s.anchor === 'middle') out.push(['text-anchor', 'middle']);
  // Canvas 'middle' is the em box's middle (SVG 'central'); its 'top' the em box's top ('hanging' is near).
  if (s.baseline === 'middle') out.push(['dominant-baseline', 'central']);
  if (s.baseline === 'top') out.push(['dominant-baseline', 'hanging']);
  if (s.opacity !== undefined && s.opacity !== 1) out.push(['opacity', round(s.opacity, 1000)]);
  return out;
}

/** `x` to a hundredth (or 1 / `per`). */
const round = (x: number, per = 100): string => String(Math.round(x * per) / per);

/** Escapes text for an XML text node or attribute. */
export function xmlEscape(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** How elements are made: as markup or in the DOM. */
interface Writer {
  element(name: string, attrs: Attrs, text?: string): void;
  /** Opens an element with children (a <g>, a <clipPath>). */
  open(name: string, attrs: Attrs): void;
  close(name: string): void;
}

/**
 * A framed group: a <g> moved to its place and clipped by a <clipPath> of its own, whose id is
 * `prefix` and a count (unique within one surface's drawing).
 */
function openFramed(w: Writer, tag: Tag, frame: NonNullable<Tag['frame']>, id: string): void {
  w.open('g', [
    ...tagAttrs(tag),
    ['transform', `translate(${round(frame.x)} ${round(frame.y)})`],
    ['clip-path', `url(#${id})`],
  ]);
  w.open('clipPath', [['id', id]]);
  w.element('rect', [
    ['width', round(frame.width)],
    ['height', round(frame.height)],
  ]);
  w.close('clipPath');
}

function surfaceOver(w: Writer, prefix: string): Surface {
  let clips = 0;
  return {
    minStep: 0,
    path(p, trace, tag) {
      const d = new SvgPath();
      trace(d);
      const data = d.toString();
      if (p.halo && p.stroke) w.element('path', [...haloAttrs(p.halo), ['d', data]]);
      w.element('path', [...tagAttrs(tag), ...paintAttrs(p), ['d', data]]);
    },
    circle(x, y, r, p, tag) {
      w.element('circle', [...tagAttrs(tag), ['cx', round(x)], ['cy', round(y)], ['r', r], ...paintAttrs(p)]);
    },
    text(x, y, text, s, tag) {
      w.element('text', [...tagAttrs(tag), ['x', round(x)], ['y', round(y)], ...textAttrs(s)], text);
    },
    group(tag, body) {
      if (tag.frame) openFramed(w, tag, tag.frame, `${prefix}${++clips}`);
      else w.open('g', tagAttrs(tag));
      body();
      w.close('g');
    },
  };
}

/** A surface that writes SVG markup; `markup()` gives what was drawn. */
export function svgStringSurface(): Surface & { markup(): string } {
  const out: string[] = [];
  const attrs = (a: Attrs): string => a.map(([k, v]) => ` ${k}="${xmlEscape(String(v))}"`).join('');
  const surface = surfaceOver(
    {
      element(name, a, text) {
        out.push(text === undefined ? `<${name}${attrs(a)}/>` : `<${name}${attrs(a)}>${xmlEscape(text)}</${name}>`);
      },
      open: (name, a) => out.push(`<${name}${attrs(a)}>`),
      close: (name) => out.push(`</${name}>`),
    },
    'clip-',
  );
  return { ...surface, markup: () => out.join('') };
}

/** Live surfaces made so far: each gives its clip paths ids of its own within the page. */
let domSurfaces = 0;

/** A surface that appends SVG elements under `parent` (an <svg> or <g> on the page). */
export function svgDomSurface(parent: Element): Surface {
  const stack: Element[] = [parent];
  const make = (name: string, a: Attrs): Element => {
    const el = document.createElementNS(SVG_NS, name);
    for (const [k, v] of a) el.setAttribute(k, String(v));
    stack[stack.length - 1].append(el);
    return el;
  };
  return surfaceOver(
    {
      element(name, a, text) {
        const el = make(name, a);
        if (text !== undefined) el.textContent = text;
      },
      open: (name, a) => stack.push(make(name, a)),
      close: () => void stack.pop(),
    },
    `clip-${++domSurfaces}-`,
  );
}
