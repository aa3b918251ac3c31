// Where a picture is drawn: one interface over a canvas, an SVG string and live SVG elements, so that
// the screen, the SVG export and the PNG export come from the same drawing code (as d3-shape's
// line() draws to a canvas context or returns a path string). Coordinates are screen pixels.

/** The path-building calls a canvas context, d3-path and SvgPath share. */
export interface PathSink {
  moveTo(x: number, y: number): void;
  lineTo(x: number, y: number): void;
  bezierCurveTo(x1: number, y1: number, x2: number, y2: number, x: number, y: number): void;
  closePath(): void;
  /** A full circle (the only arc the pictures use), starting at angle 0. */
  arc(x: number, y: number, r: number, a0: number, a1: number): void;
  rect(x: number, y: number, w: number, h: number): void;
}

/** How a path or circle is painted; absent fields are not painted. */
export interface Paint {
  readonly stroke?: string;
  readonly width?: number;
  readonly dash?: readonly number[];
  readonly fill?: string;
  readonly opacity?: number;
  /** The fill's own opacity, in place of `opacity` (the stroke keeps `opacity`). */
  readonly fillOpacity?: number;
  /** Line ends; absent: round (the 2D picture's, and the SVG root's default). */
  readonly cap?: 'round' | 'butt';
  /**
   * A stroke of this colour and width drawn first, under the path's own: opaque, solid, butt ends
   * (a gap the background's colour cuts into what lies behind, as the 3D curves have).
   */
  readonly halo?: { readonly stroke: string; readonly width: number };
}

export interface TextStyle {
  readonly fill: string;
  readonly size: number;
  readonly family: string;
  readonly italic: boolean;
  /** A halo of this colour behind the glyphs, so that labels stay readable over lines. */
  readonly halo?: string;
  /** Where x is: the text's start (absent) or middle. */
  readonly anchor?: 'start' | 'middle';
  /** Where y is: the alphabetic baseline (absent), the middle or the top of the em box. */
  readonly baseline?: 'alphabetic' | 'middle' | 'top';
  readonly opacity?: number;
}

/** What surfaces that keep elements (SVG) attach to them: a class and data-* attributes. */
export interface Tag {
  readonly class?: string;
  readonly data?: Readonly<Record<string, string | number>>;
  /**
   * A group's own frame (groups only): its drawing is moved to (x, y) and clipped to the
   * width x height rectangle there, as a 3D panel in a picture of several.
   */
  readonly frame?: { readonly x: number; readonly y: number; readonly width: number; readonly height: number };
}

export interface Surface {
  /**
   * Screen distance (px) below which a polyline may skip a vertex: 0.5 on a canvas, which draws
   * a million points in a frame; 0 in an SVG, which keeps every refined vertex.
   */
  readonly minStep: number;
  path(paint: Paint, trace: (p: PathSink) => void, tag?: Tag): void;
  circle(x: number, y: number, r: number, paint: Paint, tag?: Tag): void;
  text(x: number, y: number, text: string, style: TextStyle, tag?: Tag): void;
  /** Draws `body` as one group (an SVG <g>; on a canvas, just in order). */
  group(tag: Tag, body: () => void): void;
}
