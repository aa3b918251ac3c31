import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { encode, parse, readNumber } from '../../src/app/url-state';
import {
  type AppState,
  type Compare,
  CURVES,
  DEFAULT_STATE,
  LOCKABLE,
  MAX_ARITY,
  POINT_BUDGET,
  PROJECTIONS,
  SCALING_TABS,
  type Shape,
  schemeProblem,
  totalCount,
  VIEWS,
} from '../../src/state/state';

// Finite doubles without -0, within the coordinate limit.
const coord = fc.double({ min: -1e9, max: 1e9, noNaN: true, noDefaultInfinity: true }).map((x) => (x === 0 ? 0 : x));
const niceCoord = fc.integer({ min: -100000, max: 100000 }).map((i) => (i === 0 ? 0 : i / 100));
const point = fc.tuple(fc.oneof(coord, niceCoord), fc.oneof(coord, niceCoord)) as fc.Arbitrary<
  readonly [number, number]
>;
const shapes = fc.array(fc.array(point, { minLength: 1, maxLength: 12 }), { maxLength: 4 }) as fc.Arbitrary<Shape[]>;

const scheme = fc
  .tuple(fc.integer({ min: 2, max: 12 }), fc.integer({ min: 2, max: MAX_ARITY }))
  .filter(([n, a]) => schemeProblem(n, a) === null);

const compare: fc.Arbitrary<Compare> = fc.oneof(
  fc.constant({ kind: 'none' } as const),
  fc.constant({ kind: 'catmull-rom' } as const),
  fc.constant({ kind: 'mask' } as const),
  scheme.map(([points, arity]) => ({ kind: 'scheme', points, arity }) as const),
);

const num = (min: number, max: number) =>
  fc.double({ min, max, noNaN: true, noDefaultInfinity: true }).map((x) => (x === 0 ? 0 : x));

const viewBox = fc
  .tuple(
    fc.integer({ min: -1000, max: 1000 }),
    fc.integer({ min: -1000, max: 1000 }),
    fc.integer({ min: 1, max: 500 }),
    fc.integer({ min: 1, max: 500 }),
  )
  .map(([x, y, w, h]) => [x / 10, y / 10, (x + w) / 10, (y + h) / 10] as const);

/** Valid states: every field in range, levels within the budget, the Fig. 3 vertex existing. */
const state: fc.Arbitrary<AppState> = fc
  .record({
    view: fc.constantFrom(...VIEWS),
    scheme,
    levels: fc.integer({ min: 0, max: 16 }),
    closed: fc.boolean(),
    shapes,
    hide: fc.record({
      poly: fc.boolean(),
      marks: fc.boolean(),
      levels: fc.uniqueArray(fc.integer({ min: 1, max: 16 })).map((l) => [...l].sort((a, b) => a - b)),
    }),
    compare,
    fig3: fc.option(fc.tuple(fc.nat(), fc.nat()), { nil: null }),
    story: fc.option(fc.tuple(fc.nat(), fc.nat(), fc.nat(), fc.boolean(), fc.constantFrom(0.5, 1, 2, 4, 0.1, 60)), {
      nil: null,
    }),
    viewBox: fc.option(viewBox, { nil: null }),
    curve: fc.constantFrom(...CURVES),
    samples: fc.integer({ min: 3, max: 256 }),
    phase: num(-3600, 3600),
    r: num(1e-6, 1e6),
    b: num(-10, 10),
    levels3d: fc
      .uniqueArray(fc.integer({ min: 1, max: 7 }), { minLength: 1, maxLength: 7 })
      .map((l) => [...l].sort((a, b) => a - b)),
    yaw: num(-180, 180),
    pitch: num(-90, 90),
    zoom: num(0.2, 20),
    projection: fc.constantFrom(...PROJECTIONS),
    context: fc.boolean(),
    exact: fc.boolean(),
    cp: fc.option(fc.array(fc.tuple(num(-1e6, 1e6), num(-1e6, 1e6), num(-1e6, 1e6)), { minLength: 3, maxLength: 20 }), {
      nil: null,
    }),
    embed: fc.boolean(),
    lock: fc.subarray([...LOCKABLE]),
    // The scaling view and the mask editor.
    tab: fc.constantFrom(...SCALING_TABS),
    sa: fc.uniqueArray(fc.integer({ min: 2, max: 40 }), { maxLength: 5 }),
    deriv: fc.constantFrom(0 as const, 1 as const, 2 as const),
    decimals: fc.boolean(),
    userMask: fc.option(
      fc.record({
        arity: fc.integer({ min: 2, max: 50 }),
        coefficients: fc.array(
          fc.oneof(
            fc.integer({ min: -999, max: 999 }).map(String),
            fc
              .tuple(fc.integer({ min: -999, max: 999 }), fc.integer({ min: 1, max: 9999 }))
              .map(([p, q]) => `${p}/${q}`),
            fc.integer({ min: 0, max: 99999 }).map((i) => `0.${i}`),
            fc.constantFrom('1/2+w', '-w', 'w*(3*w-1)', '(1-2*w)^2/4', '-1/18+w/6', '1e-3*w'),
          ),
          { minLength: 1, maxLength: 12 },
        ),
        first: fc.option(
          fc.integer({ min: -50, max: 50 }).map((k) => (k === 0 ? 0 : k)),
          { nil: null },
        ),
      }),
      { nil: null },
    ),
    // What is drawn, and the parameter's value.
    drawMask: fc.boolean(),
    pv: fc.option(
      fc.oneof(
        fc.tuple(fc.integer({ min: -99, max: 99 }), fc.integer({ min: 1, max: 999 })).map(([p, q]) => `${p}/${q}`),
        fc.integer({ min: -9999, max: 9999 }).map((i) => `${i / 1000}`),
        fc.constantFrom('3e-2', '-.5', '0.0625'),
      ),
      { nil: null },
    ),
    // The parameter's range: two exact texts, the first below the second.
    pr: fc.option(
      fc.oneof(
        fc
          .tuple(fc.integer({ min: -99, max: 99 }), fc.integer({ min: 1, max: 99 }), fc.integer({ min: 1, max: 999 }))
          .map(([p, d, q]) => ({ lo: `${p}/${q}`, hi: `${p + d}/${q}` })),
        fc
          .tuple(fc.integer({ min: -9999, max: 9999 }), fc.integer({ min: 1, max: 9999 }))
          .map(([i, d]) => ({ lo: `${i / 1000}`, hi: `${(i + d) / 1000}` })),
        fc.constant({ lo: '-1/16', hi: '1e-1' }),
      ),
      { nil: null },
    ),
  })
  .map(({ scheme: [points, arity], fig3, cp, sa, story, drawMask, pv, pr, ...rest }) => {
    const scalingArities = sa.filter((x) => schemeProblem(points, x) === null).sort((x, y) => x - y);
    // Edited 3D control points come with their own count n.
    const controlPoints3d = cp ? cp.flat() : null;
    if (cp) rest.samples = cp.length;
    const source = drawMask && rest.userMask ? ('mask' as const) : ('family' as const);
    const drawn = source === 'mask' && rest.userMask ? rest.userMask.arity : arity;
    let levels = rest.levels;
    while (levels > 0 && totalCount(rest.shapes, Math.max(arity, drawn), levels, rest.closed) > POINT_BUDGET) levels--;
    const f =
      fig3 && rest.shapes.length > 0
        ? { shape: fig3[0] % rest.shapes.length, vertex: fig3[1] % rest.shapes[fig3[0] % rest.shapes.length].length }
        : null;
    const shapeOf = story && rest.shapes.length > 0 ? story[1] % rest.shapes.length : 0;
    const st =
      story && levels > 0 && rest.shapes.length > 0
        ? {
            level: 1 + (story[0] % levels),
            shape: shapeOf,
            vertex: story[2] % rest.shapes[shapeOf].length,
            part: story[3] ? ('stencil' as const) : ('all' as const),
            speed: story[4],
          }
        : null;
    const hasParameter = rest.userMask?.coefficients.some((c) => c.includes('w')) ?? false;
    const paramValue = hasParameter ? pv : null;
    const paramRange = hasParameter ? pr : null;
    return {
      ...rest,
      ...{ points, arity, levels, fig3: f, controlPoints3d, scalingArities, source, paramValue, paramRange, story: st },
    };
  });

describe('URL codec', () => {
  it('round-trips every valid state exactly, with nothing ignored', () => {
    fc.assert(
      fc.property(state, (s) => {
        const q = encode(s);
        const back = parse(q);
        expect(back.ignored).toEqual([]);
        expect(back.state).toEqual(s);
        // Through a real URL too (what the browser does with location.search).
        const url = new URL(`http://x/?${q}`);
        expect(parse(url.search).state).toEqual(s);
        expect(parse(url.searchParams).state).toEqual(s);
      }),
      { numRuns: 300 },
    );
  });

  it('reads anything without throwing, and what it reads is a fixed point', () => {
    const junk = fc.oneof(
      fc.string(),
      fc.string({ unit: 'binary' }),
      fc
        .array(
          fc.tuple(
            fc.constantFrom(
              'pts',
              'n',
              'a',
              'lv',
              'L',
              'cp',
              'p',
              'closed',
              'hide',
              'cmp',
              'f3',
              'vb',
              'view',
              'lock',
              'zoom',
              'x',
            ),
            fc.string(),
          ),
        )
        .map((kv) => kv.map(([k, v]) => `${k}=${encodeURIComponent(v)}`).join('&')),
    );
    fc.assert(
      fc.property(junk, (q) => {
        const r = parse(q);
        const again = parse(encode(r.state));
        expect(again.ignored).toEqual([]);
        expect(again.state).toEqual(r.state);
      }),
      { numRuns: 500 },
    );
  });

  it('writes compact, readable queries', () => {
    const q = encode({
      ...DEFAULT_STATE,
      shapes: [
        [
          [0, 0],
          [1, 0.5],
          [-2, 3],
        ],
        [
          [4, 4],
          [5, 5],
        ],
      ],
      viewBox: [-1, -1, 6, 6],
    });
    expect(q).toBe('view=2d&pts=3&a=3&lv=4&closed=1&p=0,0;1,0.5;-2,3~4,4;5,5&vb=-1,-1,6,6');
  });

  it('falls back per parameter on hostile input and says what it ignored', () => {
    const r = parse('?pts=<script>alert(1)</script>&a=5&lv=2&p=0,0;1,0;1,1&closed=maybe&vb=NaN,0,1,1&zzz=1');
    expect(r.state.points).toBe(DEFAULT_STATE.points);
    expect(r.state.arity).toBe(5);
    expect(r.state.levels).toBe(2);
    expect(r.state.shapes).toEqual([
      [
        [0, 0],
        [1, 0],
        [1, 1],
      ],
    ]);
    expect(r.state.closed).toBe(DEFAULT_STATE.closed);
    expect(r.state.viewBox).toBeNull();
    const params = r.ignored.map((l) => l.split(':')[0]);
    expect(params).toEqual(expect.arrayContaining(['pts', 'closed', 'vb', 'zzz']));
    expect(r.ignored.find((l) => l.startsWith('pts:'))).toContain('"<script>alert(1)</script>"');
  });

  it.each([
    ['p=1e999,0;1,1', 'p'],
    ['p=Infinity,0', 'p'],
    ['p=0x10,1', 'p'],
    ['p=1,2,3', 'p'],
    [`p=${'0,0;'.repeat(3000)}0,0`, 'p'],
    ['pts=3.5', 'pts'],
    ['pts=13', 'pts'],
    ['n=2', 'n'],
    ['L=0,9', 'L'],
    ['cp=1,2', 'cp'],
    ['n=4&cp=1,2,3', 'cp'],
    ['a=1002', 'a'],
    ['a=', 'a'],
    ['lv=-1', 'lv'],
    ['lv=99', 'lv'],
    ['hide=poly,evil', 'hide'],
    ['cmp=3,4', 'cmp'],
    ['f3=0,99', 'f3'],
    ['vb=1,1,0,0', 'vb'],
    ['view=4d', 'view'],
    ['zoom=1e308', 'zoom'],
    ['lock=everything', 'lock'],
    ['__proto__=1', '__proto__'],
  ])('%s falls back to the default for %s only', (q, param) => {
    const r = parse(q);
    expect(r.ignored.some((l) => l.startsWith(`${param}:`))).toBe(true);
    const again = parse(encode(r.state));
    expect(again.ignored).toEqual([]);
  });

  it.each([
    ['a=1e9', 'a: "1e9" is outside 2..1001'],
    ['n=1e9', 'n: "1e9" is outside'],
    ['view=3d&n=3&cp=1e7,0,0;0,1,0;0,0,1', 'cp: point 1 is beyond ±1000000'],
    ['view=3d&n=3&cp=1,0,0;0,x,0;0,0,1', 'cp: point 2 is "0,x,0", not x,y,z'],
  ])('%s is refused for what it is', (q, why) => {
    expect(parse(q).ignored.join('\n')).toContain(why);
  });

  it('keeps an invalid scheme pair out: an even arity with 3 points falls back to a = 3', () => {
    const r = parse('pts=3&a=4');
    expect(r.state.points).toBe(3);
    expect(r.state.arity).toBe(3);
    expect(r.ignored[0]).toMatch(/^a: .*odd arity/);
    expect(parse('pts=4&a=4').state.arity).toBe(4);
  });

  it('refuses levels over the point budget and uses the highest level that fits', () => {
    const r = parse('pts=3&a=1001&lv=5&p=0,0;1,0;1,1');
    expect(totalCount(r.state.shapes, 1001, r.state.levels, true)).toBeLessThanOrEqual(POINT_BUDGET);
    expect(totalCount(r.state.shapes, 1001, r.state.levels + 1, true)).toBeGreaterThan(POINT_BUDGET);
    expect(r.state.levels).toBe(2);
    expect(r.ignored[0]).toMatch(/^lv: /);
  });

  it('distinguishes no points (p=) from a missing p (the default)', () => {
    expect(parse('p=').state.shapes).toEqual([]);
    expect(parse('').state.shapes).toEqual(DEFAULT_STATE.shapes);
  });

  it('reads numbers strictly', () => {
    expect(readNumber('1.5')).toBe(1.5);
    expect(readNumber('-0')).toBe(0);
    expect(Object.is(readNumber('-0'), -0)).toBe(false);
    expect(readNumber('1e-3')).toBe(0.001);
    for (const bad of ['', ' 1', '1 ', '0x1f', 'Infinity', 'NaN', '1e400', '1,5', '--1', '+1'])
      expect(readNumber(bad)).toBeNull();
  });
});

describe('what a link asks for', () => {
  it('reports a repeated parameter, its value quoted, and uses the first', () => {
    const r = parse('view=2d&pts=5&pts=<img src=x onerror=alert(1)>&a=3');
    expect(r.state.points).toBe(5);
    expect(r.ignored).toEqual([
      'pts: given more than once; the first value is used and "<img src=x onerror=alert(1)>" ignored',
    ]);
  });
  it('lets the default level yield to the budget in silence, and reports a level it asked for', () => {
    const quiet = parse('view=2d&a=1001');
    expect(quiet.ignored).toEqual([]);
    expect(totalCount(quiet.state.shapes, 1001, quiet.state.levels, true)).toBeLessThanOrEqual(POINT_BUDGET);
    expect(parse('view=2d&a=1001&lv=4').ignored[0]).toMatch(/^lv: level 4 would make more than/);
  });
});
