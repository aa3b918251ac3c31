// The refined points as CSV and JSON: plain data in (flat coordinates per shape), text out.
// Numbers are written as their shortest round-trip text, so reading them back gives the same doubles.

import { shortest } from '../ui/format';

export interface PointSet {
  /** Coordinates per point: 2 (the plane) or 3 (space). */
  readonly dim: 2 | 3;
  /** Each shape's points, flat [x0, y0, (z0,) x1, ...]. */
  readonly shapes: readonly Float64Array[];
}

/** The points JSON's `mask` field (a drawn mask only; the family's files have none). */
export interface MaskFields {
  readonly arity: number;
  /** Index of coefficients[0]. */
  readonly first: number;
  /** Exact, as refined: trimmed, the parameter substituted, decimals snapped. */
  readonly coefficients: readonly string[];
  /** The shape parameter and its exact value as typed, or null. */
  readonly parameter: { readonly name: string; readonly value: string | null } | null;
  /** The editor's mask as typed (URL `um`, `uf`): first null is centred. */
  readonly typed: { readonly coefficients: readonly string[]; readonly first: number | null };
}

export interface PointsMeta {
  readonly scheme: string;
  /** The family's N; null for a drawn mask (the key stays: the fields are a contract). */
  readonly points: number | null;
  /** The arity of what was refined: the family's a or the mask's. */
  readonly arity: number;
  readonly level: number;
  readonly closed: boolean;
  /** A drawn mask's own description (absent for the family, whose files stay as they were). */
  readonly mask?: MaskFields;
}

const AXES = ['x', 'y', 'z'];

/** A header line, then one row per point: shape, index, x, y (, z). */
export function pointsCsv(set: PointSet): string {
  const { dim } = set;
  const out: string[] = [['shape', 'index', ...AXES.slice(0, dim)].join(',')];
  set.shapes.forEach((c, si) => {
    const n = Math.floor(c.length / dim);
    for (let i = 0; i < n; i++) {
      let row = `${si},${i}`;
      for (let d = 0; d < dim; d++) row += `,${shortest(c[dim * i + d])}`;
      out.push(row);
    }
  });
  return `${out.join('\n')}\n`;
}

/** JSON: the scheme and level, then each shape as an array of [x, y(, z)] points. */
export function pointsJson(meta: PointsMeta, set: PointSet): string {
  const { dim } = set;
  const shapes = set.shapes.map((c) => {
    const pts: string[] = [];
    const n = Math.floor(c.length / dim);
    for (let i = 0; i < n; i++) {
      const xs: string[] = [];
      for (let d = 0; d < dim; d++) xs.push(shortest(c[dim * i + d]));
      pts.push(`[${xs.join(',')}]`);
    }
    return `[${pts.join(',')}]`;
  });
  const head = JSON.stringify({ ...meta, dimension: dim, counts: set.shapes.map((c) => Math.floor(c.length / dim)) });
  // One shape a line keeps a large file readable and the string building linear.
  return `${head.slice(0, -1)},"shapes":[\n${shapes.join(',\n')}\n]}\n`;
}
