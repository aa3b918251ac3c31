// One value's analysis (the core's JSON) as a point of the sweep plot.

import { classText, readAnalysis } from '../../core/analysis-report';
import type { SweepPoint } from './sweep-run';

type PointData = Omit<SweepPoint, 'value' | 'x'>;

/** The numbers of one value as the core gives them (the smoothnessAt row; analyze() read into it). */
interface SmoothnessRow {
  readonly holder_lower: number | null;
  readonly holder_upper: number | null;
  readonly sobolev: number | null;
  readonly continuity: number | null;
  readonly not_continuity?: number | null;
  readonly class: string | null;
  readonly error: string | null;
  readonly work_limited?: boolean;
  readonly stopped_early?: boolean;
}

/** The row as a point; when the core refused (`read` threw), the point carries the message. */
function pointOf(read: () => SmoothnessRow): PointData {
  try {
    const r = read();
    return {
      holderLower: r.holder_lower,
      holderUpper: r.holder_upper,
      sobolev: r.sobolev,
      continuity: typeof r.continuity === 'number' ? r.continuity : -1,
      // A mask without a sum rule does not converge: not even C^0 (as the core's sweep row says).
      notContinuity:
        typeof r.not_continuity === 'number' ? r.not_continuity : r.class === 'does not converge' ? 0 : null,
      workLimited: r.work_limited === true,
      stoppedEarly: r.stopped_early === true,
      label: classText(r.class ?? 'not determined'),
      error: r.error,
    };
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    return {
      holderLower: null,
      holderUpper: null,
      sobolev: null,
      continuity: -1,
      notContinuity: null,
      workLimited: false,
      stoppedEarly: false,
      label: 'no analysis',
      error: message,
    };
  }
}

/** The plot's numbers from the core's `smoothnessAt` JSON (one value of a parametric mask). */
export const pointOfSmoothness = (json: () => string): PointData => pointOf(() => JSON.parse(json()) as SmoothnessRow);

/** The plot's numbers from a whole analysis (`analyze()` JSON). */
export function pointOfAnalysis(json: () => string): PointData {
  return pointOf(() => {
    const a = readAnalysis(json());
    const h = a.holder;
    const row = { holder_lower: h?.lower ?? null, holder_upper: h?.upper ?? null, sobolev: a.sobolev };
    const facts = { not_continuity: a.not_continuity, work_limited: a.work_limited, stopped_early: a.stopped_early };
    return { ...row, ...facts, continuity: a.continuity, class: a.class, error: a.smoothness_error };
  });
}
