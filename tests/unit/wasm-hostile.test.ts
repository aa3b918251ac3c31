// Every exported wasm function called with wrong types and sizes (issue 7): each call returns a
// value or throws an Error with a message, never a WebAssembly.RuntimeError (a trap), never a
// non-Error. Arguments are varied one position at a time around a valid call (and the coordinate
// buffer against dim pairwise), so that each hostile value is what the call actually meets.

import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { beforeAll, describe, expect, it } from 'vitest';
import * as wasm from '../../core-rs/pkg/asub.js';

const root = fileURLToPath(new URL('../../', import.meta.url));

beforeAll(() => {
  wasm.initSync({ module: readFileSync(`${root}core-rs/pkg/asub_bg.wasm`) });
});

// What the calls meet where a number, a buffer, a flag or a list of strings belongs.
const NUMBERS: unknown[] = [
  NaN,
  -1,
  -0,
  0,
  0.5,
  1.5,
  3,
  2 ** 31,
  2 ** 32 + 3,
  2 ** 53,
  1e308,
  Infinity,
  -Infinity,
  '3',
  'abc',
  '',
  {},
  [],
  [5],
  null,
  undefined,
  true,
  10n,
  Symbol('s'),
];
const BUFFERS: unknown[] = [
  new Float64Array(0),
  new Float64Array(5), // not a multiple of dim 2 (or 3, or 4)
  new Float64Array(7),
  [1, 2, 3],
  new Float64Array([NaN, 0, 1, 1, 2, 0]),
  new Float64Array([Infinity, 0, 1, 1, 2, 0]),
  new Float64Array([1e300, -1e300, 1e300, 1, 0, 1e-320]),
  new Float64Array([5e-324, 0, 1, 1, 2, 0]),
  new Float32Array(6),
  new Int32Array(6),
  new Uint8Array(6),
  [1, 'x', {}, 2, null, 3],
  'abcdef',
  {},
  { length: 6 },
  { length: 1e6 },
  null,
  undefined,
  42,
];
const FLAGS: unknown[] = [true, false, 0, 1, 'yes', '', null, undefined, {}, NaN];
const STRING_LISTS: unknown[] = [
  [],
  ['x'],
  [''],
  ['1/0'],
  ['0/0'],
  ['1e400'],
  ['NaN'],
  ['Infinity'],
  [' 1', '1 ', '1'],
  ['1', '1', '1'],
  ['-3', '6'],
  ['99999999999999999999999999999999999999/7', '1', '1'],
  ['1/3', '1/3', '1/3', '1/3', '1/3', '1/3', '1/3', '1/3', '1/3'],
  [1, 1, 1],
  [null, '1', '2'],
  [{}, '3'],
  'abc',
  {},
  null,
  undefined,
  3,
  Array.from({ length: 5000 }, () => '0').concat(['3']),
];

type Failure = string;

function describeArg(x: unknown): string {
  if (typeof x === 'bigint') return `${x}n`;
  if (typeof x === 'symbol') return 'Symbol()';
  if (x instanceof Float64Array || x instanceof Float32Array || x instanceof Int32Array || x instanceof Uint8Array) {
    return `${x.constructor.name}(${x.length > 8 ? x.length : `[${Array.from(x).join(',')}]`})`;
  }
  if (Array.isArray(x) && x.length > 8) return `Array(${x.length})`;
  try {
    return JSON.stringify(x) ?? String(x);
  } catch {
    return String(x);
  }
}

/** Runs one call; returns a failure line when it trapped or threw something that is not a proper Error. */
function check(label: string, args: readonly unknown[], call: () => unknown): Failure | null {
  const shown = `${label}(${args.map(describeArg).join(', ')})`;
  try {
    call();
    return null;
  } catch (e) {
    if (e instanceof WebAssembly.RuntimeError) return `TRAP ${shown}: ${e.message}`;
    if (!(e instanceof Error)) return `non-Error thrown by ${shown}: ${String(e)}`;
    if (e.message.trim() === '') return `Error without a message from ${shown}`;
    return null;
  }
}

/** Each argument in turn takes every value of its list while the others keep the valid value. */
function oneAtATime(valid: readonly unknown[], lists: readonly (readonly unknown[])[]): unknown[][] {
  const out: unknown[][] = [];
  lists.forEach((list, i) => {
    for (const v of list) {
      const args = [...valid];
      args[i] = v;
      out.push(args);
    }
  });
  return out;
}

type AnyFn = (...args: unknown[]) => unknown;

/** Calls a method on a fresh object each time: a failed call must not be able to poison the next. */
function sweep(
  label: string,
  make: () => object,
  method: string,
  valid: readonly unknown[],
  lists: readonly (readonly unknown[])[],
  extra: unknown[][] = [],
): Failure[] {
  const failures: Failure[] = [];
  for (const args of [...oneAtATime(valid, lists), ...extra]) {
    let obj: object;
    try {
      obj = make();
    } catch (e) {
      failures.push(`could not make the object for ${label}: ${String(e)}`);
      continue;
    }
    const f = check(`${label}.${method}`, args, () => (obj as Record<string, AnyFn>)[method].apply(obj, args));
    if (f) failures.push(f);
    try {
      (obj as { free(): void }).free();
    } catch {
      // Freed already or poisoned by the call above: what matters was the call.
    }
  }
  return failures;
}

const scheme = () => new wasm.Scheme(3, 3);
const userMask = () => new wasm.UserMask(3, ['1', '1', '1']);
const coords = () => new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]);

/** The methods each class is tested with; the test also fails when the classes grow new ones. */
const SCHEME_METHODS = [
  'analyze',
  'arity',
  'checkRefine',
  'coefficientCount',
  'coefficients',
  'firstIndex',
  'name',
  'outputCount',
  'points',
  'prepareStep',
  'refineCurve',
  'refineInWorkspace',
  'refine',
  'reproductionDegree',
  'scalingExact',
  'scalingFunction',
  'scalingGrid',
  'setBudget',
  'setCompositeLevels',
  'stencilIndices',
  'stencilWeights',
  'supportValues',
  'support',
  'symbolFactor',
  'symbolShift',
  'weights',
  'workspacePtr',
];
const CURVE_METHODS = [
  'coords',
  'coordsPtr',
  'dim',
  'id',
  'nearest2d',
  'outsideBounds',
  'pointCount',
  'reduce2d',
  'reduce3d',
  'reducedCoords',
  'reducedIndices',
];
const curve2d = () => new wasm.Curve(coords(), 2);
const curve3d = () => new wasm.Curve(new Float64Array([1, 0, 0, 0, 1, 0, -1, 0, 0.5, 0, -1, 0]), 3);
const VIEW = new Float64Array([100, 0, 0, -100, 50, 50]);
const ROTATION = new Float64Array([1, 0, 0, 0, 0, 1, 0, -1, 0]);
/** What a curve argument meets: other objects, a freed curve, nothing. */
const curves = (): unknown[] => [null, undefined, {}, coords(), 3, 'curve', new wasm.UserMask(3, ['1', '1', '1'])];

const USER_MASK_METHODS = [
  'analyze',
  'arity',
  'boundaryBetween',
  'checkRefine',
  'coefficients',
  'firstIndex',
  'outputCount',
  'parameter',
  'refineCurve',
  'refineInWorkspace',
  'refine',
  'scalingExact',
  'scalingFunction',
  'scalingGrid',
  'setBudget',
  'setCompositeLevels',
  'setValue',
  'smoothnessAt',
  'snapped',
  'stencilIndices',
  'stencilWeights',
  'supportValues',
  'support',
  'sweepValues',
  'value',
  'weights',
  'workspacePtr',
];
const tension = () => new wasm.UserMask(2, ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], undefined, '1/16');
// Where the text of a parameter value belongs.
const VALUES: unknown[] = [
  '1/16',
  '',
  'w',
  '1/0',
  '(',
  '1e999',
  '9'.repeat(300),
  ' -0.05 ',
  3,
  null,
  undefined,
  {},
  [],
  NaN,
  true,
];
const methodsOf = (cls: { prototype: object }): string[] =>
  Object.getOwnPropertyNames(cls.prototype)
    .filter(
      (m) =>
        m !== 'constructor' &&
        m !== 'free' &&
        m !== '__destroy_into_raw' &&
        typeof (cls.prototype as Record<string, unknown>)[m] === 'function',
    )
    .sort();

describe('every wasm export under hostile arguments', () => {
  it('covers every exported function and method', () => {
    const fns = Object.entries(wasm)
      .filter(([k, v]) => typeof v === 'function' && k !== 'default' && k !== 'initSync')
      .map(([k]) => k)
      .sort();
    expect(fns).toEqual(['Curve', 'Scheme', 'UserMask', 'bSplinePreset', 'checkMask', 'dividedDifferences', 'presets']);
    // A method added to the core must be added here too (and so be tested).
    for (const m of methodsOf(wasm.Scheme)) expect(SCHEME_METHODS).toContain(m);
    for (const m of methodsOf(wasm.UserMask)) expect(USER_MASK_METHODS).toContain(m);
    for (const m of methodsOf(wasm.Curve)) expect(CURVE_METHODS).toContain(m);
  });

  it('new Scheme(points, arity)', () => {
    const failures: Failure[] = [];
    for (const p of NUMBERS) {
      for (const a of [3, ...NUMBERS]) {
        const f = check('new Scheme', [p, a], () => new wasm.Scheme(p as number, a as number).free());
        if (f) failures.push(f);
      }
    }
    expect(failures).toEqual([]);
  });

  it('Scheme.refine, refineInWorkspace and checkRefine: buffers of every wrong size and type, with every dim', () => {
    const failures: Failure[] = [];
    for (const method of ['refine', 'refineInWorkspace', 'checkRefine']) {
      const pairs = BUFFERS.flatMap((b) => [1, 2, 3, 4, 5, 0, -1, NaN, 2.5, 2 ** 32 + 2].map((d) => [b, d, 1, true]));
      failures.push(
        ...sweep('Scheme', scheme, method, [coords(), 2, 2, true], [BUFFERS, NUMBERS, NUMBERS, FLAGS], pairs),
      );
    }
    expect(failures).toEqual([]);
  });

  it('Scheme: counts, stencils, budget and the scaling function', () => {
    const failures: Failure[] = [
      ...sweep('Scheme', scheme, 'outputCount', [8, 2, true], [NUMBERS, NUMBERS, FLAGS]),
      ...sweep(
        'Scheme',
        scheme,
        'stencilIndices',
        [8, 1, true],
        [NUMBERS, NUMBERS, FLAGS],
        [
          [0, 0, true],
          [1, 5, false],
          [2 ** 32 - 1, 2 ** 32 - 2, true],
        ],
      ),
      ...sweep(
        'Scheme',
        scheme,
        'stencilWeights',
        [8, 1, true],
        [NUMBERS, NUMBERS, FLAGS],
        [
          [0, 0, true],
          [1, 5, false],
          [2 ** 32 - 1, 2 ** 32 - 2, true],
        ],
      ),
      ...sweep('Scheme', scheme, 'setBudget', [1000], [NUMBERS]),
      ...sweep('Scheme', scheme, 'setCompositeLevels', [true], [FLAGS]),
      ...sweep('Scheme', scheme, 'scalingFunction', [2], [NUMBERS]),
      ...sweep('Scheme', scheme, 'scalingGrid', [2], [NUMBERS]),
    ];
    // A budget of every kind, then a refinement that the budget must still bound.
    for (const budget of NUMBERS) {
      const s = scheme();
      const f = check('Scheme.setBudget+refine', [budget], () => {
        try {
          s.setBudget(budget as number);
        } catch {
          /* refused: fine */
        }
        s.refine(coords(), 2, 40, true);
      });
      if (f) failures.push(f);
      s.free();
    }
    expect(failures).toEqual([]);
  });

  it('Scheme: getters ignore stray arguments', () => {
    const failures: Failure[] = [];
    for (const m of [
      'arity',
      'coefficientCount',
      'coefficients',
      'firstIndex',
      'name',
      'points',
      'prepareStep',
      'reproductionDegree',
      'scalingExact',
      'supportValues',
      'support',
      'symbolFactor',
      'symbolShift',
      'weights',
      'workspacePtr',
    ]) {
      failures.push(...sweep('Scheme', scheme, m, [], [], [[], ['x', {}, NaN]]));
    }
    failures.push(...sweep('Scheme', scheme, 'analyze', [], [], [[]]));
    expect(failures).toEqual([]);
  });

  it('a freed Scheme is refused with an Error, not a trap', () => {
    const failures: Failure[] = [];
    for (const m of SCHEME_METHODS) {
      const s = scheme();
      s.free();
      const f = check(`freed Scheme.${m}`, [], () =>
        (s as unknown as Record<string, AnyFn>)[m].call(s, coords(), 2, 1, true),
      );
      if (f) failures.push(f);
    }
    expect(failures).toEqual([]);
  });

  it('new Curve(coords, dim) and its getters', () => {
    const failures: Failure[] = [];
    for (const args of oneAtATime([coords(), 2], [BUFFERS, NUMBERS])) {
      const f = check('new Curve', args, () => new wasm.Curve(args[0] as Float64Array, args[1] as number).free());
      if (f) failures.push(f);
    }
    for (const m of [
      'coords',
      'coordsPtr',
      'dim',
      'id',
      'outsideBounds',
      'pointCount',
      'reducedCoords',
      'reducedIndices',
    ])
      failures.push(...sweep('Curve', curve2d, m, [], [], [[], ['x', {}, NaN]]));
    expect(failures).toEqual([]);
  });

  it('Curve.reduce2d and reduce3d: views, screens and tolerances of every kind', () => {
    const views = [...BUFFERS, new Float64Array(5), new Float64Array(7), new Float64Array([NaN, 0, 0, 1, 0, 0])];
    const failures: Failure[] = [
      ...sweep(
        'Curve',
        curve2d,
        'reduce2d',
        [VIEW, 100, 100, 4, 0.5, Infinity],
        [views, NUMBERS, NUMBERS, NUMBERS, NUMBERS, NUMBERS],
      ),
      ...sweep(
        'Curve',
        curve3d,
        'reduce3d',
        [ROTATION, new Float64Array(3), 1, 50, 50, 50, 0, 20, 100, 100, 4, 0.5, Infinity],
        [views, views, ...Array.from({ length: 11 }, () => NUMBERS)],
      ),
      ...sweep('Curve', curve2d, 'nearest2d', [VIEW, 50, 50, 8], [views, NUMBERS, NUMBERS, NUMBERS]),
      // The wrong dimension for the call.
      ...sweep('Curve', curve3d, 'reduce2d', [VIEW, 100, 100, 4, 0.5, Infinity], [], [[VIEW, 100, 100, 4, 0.5, 1]]),
      ...sweep('Curve', curve3d, 'nearest2d', [VIEW, 50, 50, 8], [], [[VIEW, 50, 50, 8]]),
    ];
    expect(failures).toEqual([]);
  });

  for (const [label, make] of [
    ['Scheme', scheme],
    ['UserMask', userMask],
  ] as const) {
    it(`${label}.refineCurve(from, levels, closed, into): curves named by their id()`, () => {
      const failures: Failure[] = [];
      const valid = (): unknown[] => [curve2d().id(), 2, true, curve2d().id()];
      for (const [i, list] of [[...curves(), ...NUMBERS], NUMBERS, FLAGS, [...curves(), ...NUMBERS]].entries()) {
        for (const v of list) {
          const args = valid();
          args[i] = v;
          const f = check(`${label}.refineCurve`, args, () =>
            make().refineCurve(...(args as [number, number, boolean, number])),
          );
          if (f) failures.push(f);
        }
      }
      // One curve as source and target, a freed curve, and a budget the refinement breaks.
      const same = curve2d();
      const gone = curve2d();
      const goneId = gone.id();
      gone.free();
      for (const [what, call] of [
        ['same curve', () => make().refineCurve(same.id(), 1, true, same.id())],
        ['freed from', () => make().refineCurve(goneId, 1, true, curve2d().id())],
        ['freed into', () => make().refineCurve(curve2d().id(), 1, true, goneId)],
        ['over budget', () => make().refineCurve(curve2d().id(), 40, true, curve2d().id())],
      ] as const) {
        const f = check(`${label}.refineCurve ${what}`, [], call);
        if (f) failures.push(f);
      }
      expect(failures).toEqual([]);
    });
  }

  it('a freed Curve is refused with an Error, not a trap', () => {
    const failures: Failure[] = [];
    for (const m of CURVE_METHODS) {
      const c = curve2d();
      c.free();
      const f = check(`freed Curve.${m}`, [], () =>
        (c as unknown as Record<string, AnyFn>)[m].call(c, VIEW, 1, 1, 1, 1, 1),
      );
      if (f) failures.push(f);
    }
    expect(failures).toEqual([]);
  });

  it('new UserMask(arity, coefficients, first, value)', () => {
    const failures: Failure[] = [];
    const make = (args: unknown[]) => () =>
      new wasm.UserMask(args[0] as number, args[1] as string[], args[2] as number, args[3] as string).free();
    for (const args of oneAtATime(
      [3, ['1', '1', '1'], undefined, undefined],
      [NUMBERS, STRING_LISTS, NUMBERS, VALUES],
    )) {
      const f = check('new UserMask', args, make(args));
      if (f) failures.push(f);
    }
    const params = [['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'], ...STRING_LISTS];
    for (const args of oneAtATime([2, params[0], undefined, '1/16'], [NUMBERS, params, NUMBERS, VALUES])) {
      const f = check('new UserMask', args, make(args));
      if (f) failures.push(f);
    }
    expect(failures).toEqual([]);
  });

  it('checkMask, presets and bSplinePreset', () => {
    const failures: Failure[] = [];
    for (const args of oneAtATime([2, ['1/2', '1', '1/2'], undefined], [NUMBERS, STRING_LISTS, NUMBERS])) {
      const call = () => wasm.checkMask(args[0] as number, args[1] as string[], args[2] as number);
      const f = check('checkMask', args, call);
      if (f) failures.push(f);
    }
    for (const args of oneAtATime([2, 3], [NUMBERS, NUMBERS])) {
      const f = check('bSplinePreset', args, () => wasm.bSplinePreset(args[0] as number, args[1] as number));
      if (f) failures.push(f);
    }
    const f = check('presets', [], () => wasm.presets());
    if (f) failures.push(f);
    expect(failures).toEqual([]);
  });

  it('UserMask methods', () => {
    const failures: Failure[] = [
      ...sweep('UserMask', userMask, 'scalingFunction', [2], [NUMBERS]),
      ...sweep('UserMask', userMask, 'scalingGrid', [2], [NUMBERS]),
    ];
    const getters = [
      'arity',
      'coefficients',
      'firstIndex',
      'scalingExact',
      'supportValues',
      'analyze',
      'parameter',
      'value',
      'snapped',
      'weights',
      'support',
      'workspacePtr',
    ];
    for (const m of getters) {
      failures.push(...sweep('UserMask', userMask, m, [], [], [[], [{}, NaN]]));
    }
    for (const make of [userMask, tension]) {
      failures.push(
        ...sweep('UserMask', make, 'outputCount', [8, 2, true], [NUMBERS, NUMBERS, FLAGS]),
        ...sweep('UserMask', make, 'stencilIndices', [8, 1, true], [NUMBERS, NUMBERS, FLAGS], [[0, 0, false]]),
        ...sweep('UserMask', make, 'stencilWeights', [8, 1, true], [NUMBERS, NUMBERS, FLAGS], [[2, 3, false]]),
        ...sweep('UserMask', make, 'setBudget', [1000], [NUMBERS]),
        ...sweep('UserMask', make, 'setCompositeLevels', [true], [FLAGS]),
        ...sweep('UserMask', make, 'setValue', ['1/8'], [VALUES]),
      );
      for (const method of ['refine', 'refineInWorkspace', 'checkRefine']) {
        for (const closed of [true, false]) {
          const lists = [BUFFERS, NUMBERS, NUMBERS, FLAGS];
          failures.push(...sweep('UserMask', make, method, [coords(), 2, 2, closed], lists));
        }
      }
    }
    expect(failures).toEqual([]);
  });

  // A stencil of an open polyline of 10^8 points held 10^8 exact weights: 917 MB of wasm memory for
  // 3e7 points, and a trap at 10^8 that left the object unusable ("recursive use of an object").
  it('stencils and counts of any size: (n, index, levels, closed) up to 2^32 - 1, one object each', () => {
    const failures: Failure[] = [];
    const chaikin = () => new wasm.UserMask(2, ['1/4', '3/4', '3/4', '1/4']);
    const makers = [
      ['Scheme', () => new wasm.Scheme(4, 2)],
      ['Scheme', () => new wasm.Scheme(3, 3)],
      ['UserMask', chaikin],
      ['UserMask', tension],
    ] as const;
    const counts = [0, 1, 2, 3, 8, 3e7, 1e8, 2 ** 31, 2 ** 32 - 2, 2 ** 32 - 1];
    const indices = (n: number) =>
      [0, 1, 5, n - 1, 2 * n - 3, 2 * n - 2, 2 * n - 1, 2 * n, 3 * n, 2 ** 32 - 1].filter((i) => i >= 0 && i < 2 ** 32);
    for (const [label, make] of makers) {
      const obj = make();
      // The default budget (most of these are refused as refine would refuse them), then none.
      for (const budget of [null, 2 ** 53 - 1]) {
        if (budget !== null) obj.setBudget(budget);
        for (const n of counts) {
          for (const closed of [true, false]) {
            for (const index of indices(n)) {
              for (const m of ['stencilIndices', 'stencilWeights'] as const) {
                const f = check(`${label}.${m}`, [n, index, closed], () => obj[m](n, index, closed));
                if (f) failures.push(f);
              }
            }
            for (const levels of [0, 1, 2, 31, 32, 2 ** 32 - 1]) {
              const f = check(`${label}.outputCount`, [n, levels, closed], () => obj.outputCount(n, levels, closed));
              if (f) failures.push(f);
            }
          }
        }
        // The object is as usable as before all that.
        expect(obj.stencilIndices(8, 1, true).length, label).toBeGreaterThan(0);
      }
      obj.free();
    }
    expect(failures).toEqual([]);
  });

  // The analyses take up to a few hundred milliseconds each (a bisection a dozen of them).
  it('UserMask: smoothness at a value, sweep values, boundaries', () => {
    const failures: Failure[] = [];
    for (const make of [userMask, tension]) {
      failures.push(
        ...sweep('UserMask', make, 'smoothnessAt', ['1/8'], [VALUES]),
        ...sweep('UserMask', make, 'sweepValues', ['0', '1/4', 5], [VALUES, VALUES, NUMBERS]),
        ...sweep('UserMask', make, 'boundaryBetween', ['1/8', '3/16'], [VALUES, VALUES]),
      );
    }
    expect(failures).toEqual([]);
  }, 120_000);

  // wasm-bindgen's own `&[f64]` glue would `malloc(arg.length * 8)` for any array-like before Rust
  // runs, and a failed allocation aborts (`unreachable`). The core takes these arrays as JsValue and
  // checks them first, so these lying array-likes get an Error like every other bad argument.
  it('array-likes that lie about their length get an Error, not a trap', () => {
    const failures: Failure[] = [];
    for (const bogus of [{ length: -1 }, { length: 2 ** 28 }, { length: 2 ** 31 }]) {
      for (const [label, call] of [
        ['Scheme.refine', () => scheme().refine(bogus as unknown as Float64Array, 2, 1, true)],
        ['Scheme.refineInWorkspace', () => scheme().refineInWorkspace(bogus as unknown as Float64Array, 2, 1, true)],
        ['dividedDifferences', () => wasm.dividedDifferences(bogus as unknown as Float64Array, 0.5, 1)],
        ['new UserMask', () => new wasm.UserMask(2, bogus as unknown as string[])],
        ['new Curve', () => new wasm.Curve(bogus as unknown as Float64Array, 2)],
        ['Curve.reduce2d', () => curve2d().reduce2d(bogus as unknown as Float64Array, 1, 1, 1, 1, 1)],
      ] as const) {
        const f = check(label, [bogus], call);
        if (f) failures.push(f);
        // And it really was refused, not silently accepted.
        expect(() => (call as () => unknown)()).toThrow(Error);
      }
    }
    expect(failures).toEqual([]);
  });

  it('dividedDifferences(values, h, order)', () => {
    const failures: Failure[] = [];
    for (const args of oneAtATime([new Float64Array([0, 1, 4, 9, 16]), 0.5, 1], [BUFFERS, NUMBERS, NUMBERS])) {
      const f = check('dividedDifferences', args, () =>
        wasm.dividedDifferences(args[0] as Float64Array, args[1] as number, args[2] as number),
      );
      if (f) failures.push(f);
    }
    expect(failures).toEqual([]);
  });
});
