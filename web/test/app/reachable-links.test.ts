// Whatever state the app can reach, its own link reloads to that state with no notice. The states
// are made the way the app makes them (the actions the controls call, the 3D view's edits, the
// stage's zoom and fit), not decoded from links, so that what the app writes is what is tested.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import fc from 'fast-check';
import { beforeAll, describe, expect, it } from 'vitest';
import { initSync } from '../../../core-rs/pkg/asub.js';
import { readArity, readCoefficients, readFirst } from '../../src/analysis/mask-input';
import { linkOf, readLink, SERVER_LIMIT } from '../../src/app/link';
import { maskError, schemeOf } from '../../src/core/schemes';
import { setParamRange, setParamValue } from '../../src/design/design-actions';
import { fitBox, viewBoxOfView } from '../../src/draw/fit';
import { scene2dFromState } from '../../src/export/from-state';
import { addPoint, bounds, deletePoint, movePoint } from '../../src/playground/editor';
import { PlaneActions } from '../../src/playground/plane-actions';
import { nextStep, previousStep, startStory } from '../../src/playground/story';
import { readScalingArities } from '../../src/scaling/scaling-url';
import { controlEdit, pointEdit } from '../../src/space/edits';
import { controlPointsOf } from '../../src/space/geometry';
import { orbit, zoomByWheel } from '../../src/space/projection';
import { toSpaceState } from '../../src/space/slice';
import { withSpaceState } from '../../src/space/space-app';
import { cameraOf, type SpaceViewState, sanitizeState, withCamera } from '../../src/space/state';
import { pinLocked } from '../../src/state/locks';
import {
  type AppState,
  DEFAULT_STATE,
  keepStory,
  LOCKABLE,
  SCALING_TABS,
  STORY_SPEEDS,
  VIEWS,
  viewBoxProblem,
} from '../../src/state/state';
import { Store } from '../../src/state/store';

beforeAll(() => {
  initSync({ module: readFileSync(fileURLToPath(new URL('../../../core-rs/pkg/asub_bg.wasm', import.meta.url))) });
});

interface App {
  readonly store: Store;
  readonly actions: PlaneActions;
}
type Move = (app: App) => void;

const s = (app: App): AppState => app.store.get();

/** Numbers as a person or a drag makes them: wide, tiny, huge, negative, and round ones. */
const anyNumber = fc.oneof(
  fc.double({ min: -3e9, max: 3e9, noNaN: true }),
  fc.double({ min: -1e-3, max: 1e-3, noNaN: true }),
  fc.integer({ min: -1000, max: 1000 }).map((i) => i / 8),
);
const pt = fc.tuple(anyNumber, anyNumber);
const text = fc.oneof(anyNumber.map(String), fc.constantFrom('', 'x', '1e400', '-0', '1/3', ' 2 ', '0x10'));

/** The 3D view's commit: the view sanitises, then the app stores it (scheme through the actions). */
function commit3d(app: App, next: SpaceViewState): void {
  const cur = toSpaceState(s(app));
  const v = sanitizeState(next, cur).state;
  if (v.points !== cur.points || v.arity !== cur.arity) {
    if (app.actions.setScheme(v.points, v.arity) !== null) return;
  }
  app.store.set(withSpaceState(s(app), v));
}

const planeMoves: fc.Arbitrary<Move>[] = [
  fc.tuple(fc.nat(5), fc.array(pt, { minLength: 1, maxLength: 8 })).map(([shape, pts]) => (app: App) => {
    let shapes = s(app).shapes;
    for (const p of pts) shapes = addPoint(shapes, Math.min(shape, shapes.length), p);
    app.actions.setShapes(shapes);
  }),
  fc.tuple(fc.nat(), fc.nat(), pt).map(([i, j, p]) => (app: App) => {
    const shapes = s(app).shapes;
    if (shapes.length === 0) return;
    const shape = i % shapes.length;
    app.actions.setShapes(movePoint(shapes, { shape, index: j % shapes[shape].length }, p));
  }),
  fc.tuple(fc.nat(), fc.nat()).map(([i, j]) => (app: App) => {
    const shapes = s(app).shapes;
    if (shapes.length === 0) return;
    const shape = i % shapes.length;
    app.actions.setShapes(deletePoint(shapes, { shape, index: j % shapes[shape].length }));
  }),
  fc.tuple(fc.integer({ min: 2, max: 12 }), fc.constantFrom(2, 3, 4, 5, 7, 9, 25, 101, 1001)).map(
    ([n, a]) =>
      (app: App) =>
        void app.actions.setScheme(n, a),
  ),
  fc.integer({ min: 0, max: 16 }).map((l) => (app: App) => void app.actions.setLevels(l)),
  fc.boolean().map((closed) => (app: App) => void app.actions.setClosed(closed)),
  fc.tuple(fc.boolean(), fc.boolean(), fc.subarray([1, 2, 3, 4, 5, 6, 7, 8])).map(
    ([poly, marks, levels]) =>
      (app: App) =>
        void app.actions.setHide({ poly, marks, levels }),
  ),
  fc
    .oneof(
      fc.constant({ kind: 'none' } as const),
      fc.constant({ kind: 'catmull-rom' } as const),
      fc.tuple(fc.integer({ min: 2, max: 12 }), fc.constantFrom(2, 3, 5)).map(([points, arity]) => ({
        kind: 'scheme' as const,
        points,
        arity,
      })),
    )
    .map((c) => (app: App) => void app.actions.setCompare(c)),
  fc.tuple(fc.nat(3), fc.nat(12)).map(
    ([shape, vertex]) =>
      (app: App) =>
        void app.actions.setFig3({ shape, vertex }),
  ),
  // The stage: a pan or zoom stores the box it shows unless a link could not hold it; a fit.
  fc
    .tuple(
      fc.integer({ min: -6, max: 9 }),
      fc.double({ min: 1, max: 10, noNaN: true }),
      fc.double({ min: -1e12, max: 1e12, noNaN: true }),
      fc.double({ min: -1e12, max: 1e12, noNaN: true }),
      fc.integer({ min: 200, max: 3000 }),
      fc.integer({ min: 200, max: 2000 }),
    )
    .map(([e, m, x, y, w, h]) => (app: App) => {
      const box = viewBoxOfView({ k: m * 10 ** e, x, y }, w, h);
      if (viewBoxProblem(box) === null) app.store.set({ ...s(app), viewBox: box }, { record: false });
    }),
  fc.constant((app: App) => app.store.set({ ...s(app), viewBox: fitBox(bounds(s(app).shapes)) }, { record: false })),
  // "Fit view": the box around everything drawn (as the exports fit it).
  fc.constant((app: App) => {
    const fitted = scene2dFromState({ ...s(app), viewBox: null }, { width: 900, height: 600 }, schemeOf).viewBox;
    app.store.set({ ...s(app), viewBox: fitted }, { record: false });
  }),
];

const numberFields = ['samples', 'phase', 'r', 'b', 'points', 'arity'] as const;
const spaceMoves: fc.Arbitrary<Move>[] = [
  fc.tuple(fc.constantFrom(...numberFields), text).map(([field, t]) => (app: App) => {
    const e = controlEdit(toSpaceState(s(app)), { kind: 'number', field, text: t });
    if ('next' in e) commit3d(app, e.next);
  }),
  fc.constantFrom('viviani', 'baseball').map((value) => (app: App) => {
    const e = controlEdit(toSpaceState(s(app)), { kind: 'curve', value });
    if ('next' in e) commit3d(app, e.next);
  }),
  fc.tuple(fc.integer({ min: 1, max: 7 }), fc.boolean()).map(([level, on]) => (app: App) => {
    const e = controlEdit(toSpaceState(s(app)), { kind: 'level', level, on });
    if ('next' in e) commit3d(app, e.next);
  }),
  fc.tuple(anyNumber, anyNumber, fc.double({ min: -2000, max: 2000, noNaN: true })).map(([dx, dy, wheel]) => {
    return (app: App) => {
      const v = toSpaceState(s(app));
      const turned = withCamera(v, orbit(cameraOf(v), dx % 5000, dy % 5000));
      commit3d(app, { ...turned, zoom: zoomByWheel(turned.zoom, wheel) });
    };
  }),
  fc.tuple(fc.nat(300), fc.constantFrom(0, 1, 2) as fc.Arbitrary<0 | 1 | 2>, text).map(([i, axis, t]) => {
    return (app: App) => {
      const v = toSpaceState(s(app));
      const e = pointEdit(v, controlPointsOf(v), i % v.samples, axis, t);
      if ('next' in e) commit3d(app, e.next);
    };
  }),
];

const otherMoves: fc.Arbitrary<Move>[] = [
  fc.constantFrom(...SCALING_TABS).map((tab) => (app: App) => void app.actions.setScaling({ tab })),
  fc.constantFrom(0, 1, 2).map((d) => (app: App) => void app.actions.setScaling({ deriv: d as 0 | 1 | 2 })),
  fc.array(fc.integer({ min: 2, max: 30 }), { maxLength: 4 }).map((as) => (app: App) => {
    const r = readScalingArities(as.join(','), s(app).points);
    if (r.ok) app.actions.setScaling({ scalingArities: r.value });
  }),
  fc
    .tuple(
      fc.constantFrom('2', '3', ' 5 '),
      fc.constantFrom('-1/16, 0, 9/16, 1, 9/16, 0, -1/16', '1 2 1', '+0.5,1,0.5', '-1/9 0 2/9 8/9 1 8/9 2/9 0 -1/9'),
      fc.constantFrom('', '-3', ' -1'),
    )
    .map(([a, c, f]) => (app: App) => {
      const arity = readArity(a);
      const coefficients = readCoefficients(c);
      const first = readFirst(f);
      if (!arity.ok || !coefficients.ok || !first.ok) return;
      const spec = { arity: arity.value, coefficients: coefficients.value, first: first.value };
      if (maskError(spec) === null) app.actions.setMask(spec, s(app).paramValue);
    }),
  // A mask with a parameter (the library's tension mask, and one of the user's own), its value and
  // its range as the design panel sets them (a value may pin the range it had: the link says so).
  fc
    .constantFrom(['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], ['-t/2', '1/2+t', '1/2+t', '-t/2'])
    .map((coefficients) => (app: App) => void app.actions.setMask({ arity: 2, coefficients, first: null }, '1/16')),
  fc
    .constantFrom('1/16', '5', '-0.3', '1e3', '0.25', 'x', '-40')
    .map((v) => (app: App) => void setParamValue(app.actions, v)),
  fc.constantFrom(['0', '1/8'], ['-2', '3.5'], ['1', '0'], ['1e-3', '2e-3'], [' 0', '+1']).map(
    ([lo, hi]) =>
      (app: App) =>
        void setParamRange(app.actions, { lo, hi }),
  ),
  fc.constantFrom(...VIEWS).map((view) => (app: App) => void app.actions.setView(view)),
  // A shared link's embed flag and locks (the Share dialog writes them in LOCKABLE's order).
  fc.tuple(fc.boolean(), fc.subarray([...LOCKABLE])).map(([embed, lock]) => (app: App) => {
    app.store.set({ ...s(app), embed, lock }, { record: false });
  }),
];

// The story bar: start, step forward and back, speed and vertex.
const storyMoves: fc.Arbitrary<Move>[] = [
  fc.constant((app: App) => void app.actions.setStory(startStory(s(app)))),
  fc.integer({ min: 1, max: 6 }).map((n) => (app: App) => {
    for (let i = 0; i < n; i++) {
      const t = s(app).story;
      if (t) app.actions.setStory(nextStep(t, s(app).levels));
    }
  }),
  fc.constant((app: App) => {
    const t = s(app).story;
    if (t) app.actions.setStory(previousStep(t));
  }),
  fc.tuple(fc.constantFrom(...STORY_SPEEDS), fc.nat(20)).map(([speed, vertex]) => (app: App) => {
    const t = s(app).story;
    if (t) app.actions.setStory({ ...t, speed, vertex });
  }),
  fc.constant((app: App) => void app.actions.setStory(null)),
];

const moves = fc.oneof(...planeMoves, ...spaceMoves, ...otherMoves, ...storyMoves);

async function reload(state: AppState): Promise<{ server: string; state: AppState; ignored: string[] }> {
  const url = new URL(await linkOf(state, '/'), 'https://example.org/');
  const back = await readLink(url.search, url.hash);
  return { server: `${url.pathname}${url.search}`, ...back };
}

describe('the app’s own links', () => {
  it('reload every reachable state exactly, with no notice, and stay short for servers', async () => {
    await fc.assert(
      fc.asyncProperty(fc.array(moves, { maxLength: 30 }), async (sequence) => {
        const store = new Store(DEFAULT_STATE);
        store.setGuard((next, prev) => keepStory(pinLocked(next, prev))); // as the page does
        const app = { store, actions: new PlaneActions(store) };
        for (const move of sequence) move(app);
        const back = await reload(s(app));
        expect(back.ignored).toEqual([]);
        expect(back.state).toEqual(s(app));
        expect(back.server.length).toBeLessThan(SERVER_LIMIT);
      }),
      { numRuns: 300 },
    );
    // 300 sequences of up to 30 moves: 1.5 s alone, over 5 s beside the other test files on a
    // loaded 2-core machine. The limit is for a hang, not a measure of speed.
  }, 60_000);

  it('reload the points at ±1e9 and the box the app fits around them (not only decoded states)', async () => {
    const store = new Store(DEFAULT_STATE);
    const actions = new PlaneActions(store);
    actions.setShapes([
      [
        [1e9, 1e9],
        [-1e9, 1e9],
        [1e9, -1e9],
      ],
    ]);
    actions.setLevels(8);
    store.set({ ...store.get(), viewBox: fitBox(bounds(store.get().shapes)) });
    const back = await reload(store.get());
    expect(back.ignored).toEqual([]);
    expect(back.state.viewBox).toEqual(store.get().viewBox);
  });

  it('carry 2,000 points in the fragment, compressed, with a short server part', async () => {
    const shape = Array.from({ length: 2000 }, (_, i): [number, number] => [
      Math.cos(i) * 123456.789 + i / 7,
      Math.sin(i) * 98765.4321 - i / 3,
    ]);
    const state: AppState = { ...DEFAULT_STATE, shapes: [shape], levels: 2 };
    const link = await linkOf(state, '/sub/asub/');
    const [server, fragment] = link.split('#');
    expect(`/sub/asub/${server}`.length).toBeLessThan(SERVER_LIMIT);
    expect(fragment.startsWith('z=')).toBe(true);
    const back = await reload(state);
    expect(back.ignored).toEqual([]);
    expect(back.state.shapes).toEqual(state.shapes);
  });

  it('report a fragment that is not theirs and keep the query', async () => {
    const bad = await readLink('?view=2d&pts=5&a=3', '#z=AAAA-not-deflate');
    expect(bad.state.points).toBe(5);
    expect(bad.ignored[0]).toMatch(/#z= fragment could not be read/);
    const other = await readLink('?view=2d&pts=5&a=3', '#section-2');
    expect(other.ignored).toEqual([]);
  });
});
