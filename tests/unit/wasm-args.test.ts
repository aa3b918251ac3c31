// Arguments the wasm face must refuse, or read correctly, without running the caller's code:
// valueOf, toPrimitive, getters and Proxy traps (which may free the very object being called),
// typed arrays that lie about or throw on their length, detached buffers, and values that used to
// be coerced silently (3.9 -> 3, 2**32 + 3 -> 3, NaN -> 0, "x" -> a boolean).
//
// Each case that could poison a module runs in a fresh instance: the glue module is imported
// again (a new query) and instantiated from the compiled wasm, so its memory and tables are new.
// After every refusal the object and the module must still work. ASUB_PKG=<dir> runs the same
// tests against another build (to see them fail on one without these checks).

import { readFileSync } from 'node:fs';
import { fileURLToPath, pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';

type Wasm = typeof import('../../core-rs/pkg/asub.js');
type AnyFn = (...args: unknown[]) => unknown;

const root = fileURLToPath(new URL('../../', import.meta.url));
const pkg = process.env.ASUB_PKG ?? `${root}core-rs/pkg`;
const compiled = new WebAssembly.Module(readFileSync(`${pkg}/asub_bg.wasm`));
let instances = 0;

/** A new instance of the wasm face: new glue module state, new memory. */
async function fresh(): Promise<{ w: Wasm; memory: WebAssembly.Memory }> {
  instances += 1;
  const url = `${pathToFileURL(pkg).href}/asub.js?instance=${instances}`;
  const w = (await import(/* @vite-ignore */ url)) as Wasm;
  const exports = w.initSync({ module: compiled }) as unknown as { memory: WebAssembly.Memory };
  return { w, memory: exports.memory };
}

const SQUARE = [0, 0, 1, 0, 1, 1, 0, 1];
const FOUR_POINT = ['-1/16', '0', '9/16', '1', '9/16', '0', '-1/16'];
const VALUES = [0, 1, 4, 9, 16];

/** The error a call throws; fails the test when the call returns instead. */
function refusal(call: () => unknown): Error {
  try {
    call();
  } catch (e) {
    expect(e).toBeInstanceOf(Error);
    expect(e).not.toBeInstanceOf(WebAssembly.RuntimeError);
    return e as Error;
  }
  throw new Error('the call was accepted');
}

/** The module still makes schemes and refines; the object (if any) still answers and frees. */
function expectHealthy(w: Wasm, obj?: { free(): void; scalingGrid(levels: number): Float64Array }): void {
  const s = new w.Scheme(3, 3);
  expect(s.refine(new Float64Array(SQUARE), 2, 1, true).length).toBe(24);
  s.free();
  if (obj) {
    expect(Array.from(obj.scalingGrid(1)).length).toBe(3);
    obj.free();
  }
}

/** One argument of one export: how to make the object (if a method) and the call's valid arguments. */
interface Arg {
  label: string;
  name: string;
  index: number;
  kind: 'integer' | 'boolean' | 'number' | 'string' | 'float64' | 'strings';
  make: ((w: Wasm) => { free(): void; scalingGrid(levels: number): Float64Array }) | null;
  call: (w: Wasm, obj: unknown, args: unknown[]) => unknown;
  /** Valid arguments (curve ids name curves made in `w`). */
  valid: (w: Wasm) => unknown[];
}

const method = (name: string) => (_w: Wasm, obj: unknown, args: unknown[]) =>
  (obj as Record<string, AnyFn>)[name].apply(obj, args);
const scheme = (w: Wasm) => new w.Scheme(3, 3);
const userMask = (w: Wasm) => new w.UserMask(2, FOUR_POINT);
const TENSION = ['-w', '0', '1/2+w', '1', '1/2+w', '0', '-w'];
const tension = (w: Wasm) => new w.UserMask(2, TENSION, undefined, '1/16');

function args(
  label: string,
  names: [string, Arg['kind']][],
  make: Arg['make'],
  call: Arg['call'],
  valid: (w: Wasm) => unknown[],
): Arg[] {
  return names.map(([name, kind], index) => ({ label, name, index, kind, make, call, valid }));
}

const REFINE: [string, Arg['kind']][] = [
  ['coords', 'float64'],
  ['dim', 'integer'],
  ['levels', 'integer'],
  ['closed', 'boolean'],
];
const STENCIL: [string, Arg['kind']][] = [
  ['n', 'integer'],
  ['index', 'integer'],
  ['closed', 'boolean'],
];
const curve = (w: Wasm) => new w.Curve(new Float64Array(SQUARE), 2);
const curve3d = (w: Wasm) => new w.Curve(new Float64Array([1, 0, 0, 0, 1, 0, -1, 0, 0.5]), 3);
/** A curve that answers expectHealthy's scalingGrid through a scheme (the object must free too). */
const withGrid = (c: InstanceType<Wasm['Curve']>, w: Wasm) =>
  Object.assign(c, { scalingGrid: (levels: number) => new w.Scheme(3, 3).scalingGrid(levels) });
const VIEW = [100, 0, 0, -100, 50, 50];
const REFINE_CURVE: [string, Arg['kind']][] = [
  ['from', 'integer'],
  ['levels', 'integer'],
  ['closed', 'boolean'],
  ['into', 'integer'],
];
const SCREEN: [string, Arg['kind']][] = [
  ['width', 'number'],
  ['height', 'number'],
  ['margin', 'number'],
  ['tolerance', 'number'],
  ['lengthError', 'number'],
];
const CURVE_ARGS: Arg[] = [
  ...args(
    'new Curve',
    [
      ['coords', 'float64'],
      ['dim', 'integer'],
    ],
    null,
    (w, _o, a) => {
      const c = new w.Curve(a[0] as Float64Array, a[1] as number);
      const coords = c.coords();
      c.free();
      return coords;
    },
    () => [new Float64Array(SQUARE), 2],
  ),
  ...args('Scheme.refineCurve', REFINE_CURVE, scheme, method('refineCurve'), (w) => [
    curve(w).id(),
    2,
    true,
    curve(w).id(),
  ]),
  ...args('UserMask.refineCurve', REFINE_CURVE, userMask, method('refineCurve'), (w) => [
    curve(w).id(),
    2,
    false,
    curve(w).id(),
  ]),
  ...args(
    'Curve.reduce2d',
    [['view', 'float64'], ...SCREEN],
    (w) => withGrid(curve(w), w),
    method('reduce2d'),
    () => [new Float64Array(VIEW), 100, 100, 4, 0.5, Infinity],
  ),
  ...args(
    'Curve.reduce3d',
    [
      ['rotation', 'float64'],
      ['center', 'float64'],
      ['radius', 'number'],
      ['scale', 'number'],
      ['originX', 'number'],
      ['originY', 'number'],
      ['eye', 'number'],
      ['layers', 'integer'],
      ...SCREEN,
    ],
    (w) => withGrid(curve3d(w), w),
    method('reduce3d'),
    () => [
      new Float64Array([1, 0, 0, 0, 0, 1, 0, -1, 0]),
      new Float64Array(3),
      1,
      50,
      50,
      50,
      0,
      20,
      100,
      100,
      4,
      0.5,
      1,
    ],
  ),
  ...args(
    'Curve.nearest2d',
    [
      ['view', 'float64'],
      ['x', 'number'],
      ['y', 'number'],
      ['tolerance', 'number'],
    ],
    (w) => withGrid(curve(w), w),
    method('nearest2d'),
    () => [new Float64Array(VIEW), 50, 50, 8],
  ),
];
/** The drawing calls Scheme and UserMask share (wasm/drawing.rs emits them from one macro). */
function drawingArgs(owner: string, make: NonNullable<Arg['make']>): Arg[] {
  const square = () => new Float64Array(SQUARE);
  const count: [string, Arg['kind']][] = [
    ['n', 'integer'],
    ['levels', 'integer'],
    ['closed', 'boolean'],
  ];
  return [
    ...args(`${owner}.scalingFunction`, [['levels', 'integer']], make, method('scalingFunction'), () => [2]),
    ...args(`${owner}.scalingGrid`, [['levels', 'integer']], make, method('scalingGrid'), () => [2]),
    ...args(`${owner}.setBudget`, [['budget', 'integer']], make, method('setBudget'), () => [1000]),
    ...args(`${owner}.setCompositeLevels`, [['enabled', 'boolean']], make, method('setCompositeLevels'), () => [true]),
    ...args(`${owner}.outputCount`, count, make, method('outputCount'), () => [8, 2, true]),
    ...args(`${owner}.refine`, REFINE, make, method('refine'), () => [square(), 2, 2, true]),
    ...args(`${owner}.refine (open)`, REFINE, make, method('refine'), () => [square(), 2, 2, false]),
    ...args(`${owner}.refineInWorkspace`, REFINE, make, method('refineInWorkspace'), () => [square(), 2, 2, true]),
    ...args(`${owner}.checkRefine`, REFINE, make, method('checkRefine'), () => [square(), 2, 2, true]),
    ...args(`${owner}.stencilIndices`, STENCIL, make, method('stencilIndices'), () => [8, 1, true]),
    ...args(`${owner}.stencilWeights`, STENCIL, make, method('stencilWeights'), () => [8, 1, true]),
    ...args(`${owner}.stencilWeights (open)`, STENCIL, make, method('stencilWeights'), () => [8, 1, false]),
  ];
}

const ARGS: Arg[] = [
  ...CURVE_ARGS,
  ...drawingArgs('Scheme', scheme),
  ...drawingArgs('UserMask', userMask),
  ...args(
    'new Scheme',
    [
      ['points', 'integer'],
      ['arity', 'integer'],
    ],
    null,
    (w, _o, a) => new w.Scheme(a[0] as number, a[1] as number).free(),
    () => [3, 3],
  ),
  ...args('UserMask.setValue', [['value', 'string']], tension, method('setValue'), () => ['1/8']),
  ...args('UserMask.smoothnessAt', [['value', 'string']], tension, method('smoothnessAt'), () => ['1/8']),
  ...args(
    'UserMask.sweepValues',
    [
      ['lo', 'string'],
      ['hi', 'string'],
      ['count', 'integer'],
    ],
    tension,
    method('sweepValues'),
    () => ['0', '1/4', 5],
  ),
  ...args(
    'UserMask.boundaryBetween',
    [
      ['lo', 'string'],
      ['hi', 'string'],
    ],
    tension,
    method('boundaryBetween'),
    () => ['1/8', '3/16'],
  ),
  ...args(
    'new Scheme',
    [
      ['points', 'integer'],
      ['arity', 'integer'],
    ],
    null,
    (w, _o, a) => new w.Scheme(a[0] as number, a[1] as number).free(),
    () => [3, 3],
  ),
  ...args(
    'new UserMask',
    [
      ['arity', 'integer'],
      ['coefficients', 'strings'],
      ['first', 'integer'],
      ['value', 'string'],
    ],
    null,
    (w, _o, a) => new w.UserMask(a[0] as number, a[1] as string[], a[2] as number, a[3] as string).free(),
    () => [2, TENSION, -3, '1/16'],
  ),
  ...args(
    'bSplinePreset',
    [
      ['arity', 'integer'],
      ['degree', 'integer'],
    ],
    null,
    (w, _o, a) => w.bSplinePreset(a[0] as number, a[1] as number),
    () => [2, 3],
  ),
  ...args(
    'checkMask',
    [
      ['arity', 'integer'],
      ['coefficients', 'strings'],
      ['first', 'integer'],
    ],
    null,
    (w, _o, a) => w.checkMask(a[0] as number, a[1] as string[], a[2] as number),
    () => [2, TENSION, -3],
  ),
  ...args(
    'dividedDifferences',
    [
      ['values', 'float64'],
      ['h', 'number'],
      ['order', 'integer'],
    ],
    null,
    (w, _o, a) => w.dividedDifferences(a[0] as Float64Array, a[1] as number, a[2] as number),
    () => [new Float64Array(VALUES), 0.5, 1],
  ),
];

/** Values whose conversion would run caller code (`touch`) if the face converted them as JS does. */
function planted(touch: () => void): [string, unknown][] {
  return [
    [
      'valueOf',
      {
        valueOf: () => {
          touch();
          return 3;
        },
      },
    ],
    [
      'Symbol.toPrimitive',
      {
        [Symbol.toPrimitive]: () => {
          touch();
          return 3;
        },
      },
    ],
    [
      'a getter',
      Object.defineProperty({}, 'valueOf', {
        get: () => {
          touch();
          return () => 3;
        },
      }),
    ],
    [
      'a Proxy',
      new Proxy(
        {},
        {
          get: () => {
            touch();
            return () => 3;
          },
          getPrototypeOf: () => {
            touch();
            return null;
          },
        },
      ),
    ],
  ];
}

/** Makes the object, calls the export with `value` at the argument, returns the error and the object. */
type Made = ReturnType<NonNullable<Arg['make']>>;

function callWith(w: Wasm, arg: Arg, value: (obj: unknown) => unknown): { error: Error; obj: Made | undefined } {
  const obj = arg.make ? arg.make(w) : undefined;
  const a = arg.valid(w);
  a[arg.index] = value(obj);
  const error = refusal(() => arg.call(w, obj, a));
  return { error, obj };
}

describe('no caller code runs while an argument is read (a valueOf that frees the object)', () => {
  for (const arg of ARGS.filter((a) => a.kind !== 'float64' && a.kind !== 'strings')) {
    for (const [how] of planted(() => {})) {
      it(`${arg.label}: ${arg.name} given ${how}`, async () => {
        const { w } = await fresh();
        let touched = false;
        const { error, obj } = callWith(w, arg, (o) => {
          const freeing = planted(() => {
            touched = true;
            (o as { free(): void } | undefined)?.free();
          });
          return freeing.find(([h]) => h === how)![1];
        });
        expect(error.message).toMatch(new RegExp(`^${arg.name}\\b`));
        expect(touched).toBe(false);
        expectHealthy(w, obj);
      });
    }
  }

  it('the reported case: UserMask.scalingFunction({ valueOf() { u.free(); return 3 } }), then new Scheme', async () => {
    const { w } = await fresh();
    const u = new w.UserMask(2, FOUR_POINT);
    const error = refusal(() =>
      u.scalingFunction({
        valueOf() {
          u.free();
          return 3;
        },
      } as unknown as number),
    );
    expect(error.message).toMatch(/^levels must be an integer/);
    expect(u.scalingFunction(3).length).toBeGreaterThan(0);
    u.free();
    expectHealthy(w);
  });
});

/** Float64Arrays that misbehave: what the face must do with each. */
function hostileArrays(
  onTouch: () => void,
  values: number[] = SQUARE,
): { how: string; make: () => unknown; refused: RegExp | null }[] {
  class ThrowingLength extends Float64Array {
    get length(): number {
      onTouch();
      throw new Error('no length for you');
    }
  }
  class LyingLength extends Float64Array {
    get length(): number {
      onTouch();
      return 1000;
    }
  }
  return [
    {
      how: 'a detached buffer',
      make: () => {
        const a = new Float64Array(values);
        structuredClone(a.buffer, { transfer: [a.buffer] });
        return a;
      },
      refused: /detached/,
    },
    { how: 'a subclass whose length getter throws', make: () => new ThrowingLength(values), refused: null },
    { how: 'a subclass whose length getter says 1000', make: () => new LyingLength(values), refused: null },
    {
      how: 'a Proxy whose element getter throws',
      make: () =>
        new Proxy(new Float64Array(values), {
          get: () => {
            onTouch();
            throw new Error('trap');
          },
        }),
      refused: /must be a Float64Array/,
    },
    {
      how: 'a Proxy whose getPrototypeOf trap runs code',
      make: () =>
        new Proxy(new Float64Array(values), {
          getPrototypeOf: () => {
            onTouch();
            return Float64Array.prototype;
          },
        }),
      refused: /must be a Float64Array/,
    },
  ];
}

describe("typed arrays are read through the built-in getters, never the caller's", () => {
  for (const arg of ARGS.filter((a) => a.kind === 'float64')) {
    for (const { how } of hostileArrays(() => {})) {
      it(`${arg.label}: ${arg.name} given ${how}`, async () => {
        const { w } = await fresh();
        let touched = false;
        const obj = arg.make ? arg.make(w) : undefined;
        const touch = () => {
          touched = true;
          obj?.free();
        };
        const a = arg.valid(w);
        const hostile = hostileArrays(touch, Array.from(a[arg.index] as Float64Array));
        const { make, refused } = hostile.find((h) => h.how === how)!;
        const plain = arg.call(w, obj, a);
        a[arg.index] = make();
        if (refused) {
          const error = refusal(() => arg.call(w, obj, a));
          expect(error.message).toMatch(new RegExp(`^${arg.name}\\b`));
          expect(error.message).toMatch(refused);
        } else {
          // A genuine Float64Array: its real values, none invented, none lost.
          const same = (x: unknown) => (typeof x === 'number' ? x : Array.from(x as ArrayLike<number>));
          expect(same(arg.call(w, obj, a))).toEqual(same(plain));
        }
        expect(touched).toBe(false);
        expectHealthy(w, obj);
      });
    }
  }

  it('2,000 refused calls on one object leave it usable, its memory flat and free() working', async () => {
    const { w, memory } = await fresh();
    const s = new w.Scheme(3, 3);
    s.refine(new Float64Array(SQUARE), 2, 2, true);
    const before = memory.buffer.byteLength;
    for (let i = 0; i < 2000; i++) {
      const a = new Float64Array(SQUARE);
      structuredClone(a.buffer, { transfer: [a.buffer] });
      refusal(() => s.refine(a, 2, 2, true));
    }
    expect(memory.buffer.byteLength).toBeLessThanOrEqual(before);
    expect(s.refine(new Float64Array(SQUARE), 2, 2, true).length).toBe(72);
    s.free();
    expectHealthy(w);
  });
});

describe('the coefficient list may run caller code only while no object is borrowed', () => {
  const lists: [string, () => unknown][] = [
    [
      'a Proxy whose get trap throws',
      () =>
        new Proxy([...FOUR_POINT], {
          get: () => {
            throw new Error('trap');
          },
        }),
    ],
    [
      'a revoked Proxy',
      () => {
        const p = Proxy.revocable([...FOUR_POINT], {});
        p.revoke();
        return p.proxy;
      },
    ],
    [
      'an element getter that throws',
      () =>
        Object.defineProperty([...FOUR_POINT], 2, {
          get: () => {
            throw new Error('x');
          },
        }),
    ],
  ];
  for (const [how, make] of lists) {
    it(`new UserMask: coefficients given ${how}`, async () => {
      const { w } = await fresh();
      const error = refusal(() => new w.UserMask(2, make() as string[]));
      expect(error.message).toMatch(/^coefficients\b/);
      expectHealthy(w);
    });
    it(`checkMask: coefficients given ${how}`, async () => {
      const { w } = await fresh();
      const error = refusal(() => w.checkMask(2, make() as string[]));
      expect(error.message).toMatch(/^coefficients\b/);
      expectHealthy(w);
    });
  }
});

/** Values of REFUSED that these arguments accept: `first` may be negative or absent, a budget large;
 *  the constructor's `value` may be absent (it is then refused as missing, by the mask's message). */
const ACCEPTED: Record<string, unknown[]> = {
  first: [-1, null, undefined],
  budget: [2 ** 32 + 3],
  'new UserMask: value': [undefined],
};

/** What a number or flag argument must refuse (besides its own range limits). */
const REFUSED: Record<Exclude<Arg['kind'], 'float64'>, unknown[]> = {
  integer: [
    3.5,
    0.1,
    -1,
    NaN,
    Infinity,
    -Infinity,
    2 ** 32 + 3,
    2 ** 53,
    '3',
    '',
    true,
    null,
    undefined,
    10n,
    {},
    [3],
    Symbol('s'),
  ],
  boolean: [1, 0, 'x', '', 'true', null, undefined, NaN, {}, [true], 1n],
  number: ['0.5', '', true, null, undefined, {}, [0.5], 1n, Symbol('s')],
  string: [
    0.125,
    0,
    NaN,
    true,
    null,
    undefined,
    {},
    ['1/8'],
    new String('1/8'),
    1n,
    Symbol('s'),
    { toString: () => '1/8' },
  ],
  strings: [
    '-w,0,1/2+w',
    3,
    true,
    null,
    undefined,
    {},
    { length: 3, 0: '1', 1: '1', 2: '1' },
    [1, 2],
    ['1', 2],
    ['1', null],
    new Set(['1', '1']),
  ],
};

describe('values are converted exactly or refused with an Error naming the argument', () => {
  for (const arg of ARGS) {
    const kind = arg.kind;
    if (kind === 'float64') continue;
    it(`${arg.label}: ${arg.name}`, async () => {
      const { w } = await fresh();
      const accepted = [...(ACCEPTED[arg.name] ?? []), ...(ACCEPTED[`${arg.label}: ${arg.name}`] ?? [])];
      const refused = REFUSED[kind].filter((v) => !accepted.includes(v));
      for (const value of refused) {
        const { error, obj } = callWith(w, arg, () => value);
        const what = `${arg.label} with ${arg.name} = ${String(value)}`;
        expect(error.message, what).toMatch(new RegExp(`^${arg.name}\\b`));
        obj?.free();
      }
      expectHealthy(w);
    });
  }

  it('the reported coercions are refused', async () => {
    const { w } = await fresh();
    const sq = new Float64Array(SQUARE);
    expect(refusal(() => new w.Scheme(3, 2 ** 32 + 3)).message).toMatch(
      /^arity must be an integer from 2 to 1001, got 4294967299/,
    );
    expect(refusal(() => new w.Scheme(3.9, 3.2)).message).toMatch(/^points must be an integer/);
    const s = new w.Scheme(3, 3);
    expect(refusal(() => s.refine(sq, 2, 2 ** 32 + 1, true)).message).toMatch(/^levels/);
    expect(refusal(() => s.refine(sq, 2, NaN, true)).message).toMatch(/^levels .* got NaN/);
    const x = 'x' as unknown as boolean;
    expect(refusal(() => s.refine(sq, 2, 1, x)).message).toMatch(/^closed must be true or false/);
    expect(refusal(() => s.outputCount(-1, 2, true)).message).toMatch(/^n must be an integer from 0/);
    expect(refusal(() => s.setBudget(1000.5)).message).toMatch(/^budget/);
    const values = new Float64Array(VALUES);
    expect(refusal(() => w.dividedDifferences(values, 1e-320, 2)).message).toMatch(/h = 1e-320 is too small/);
    expect(refusal(() => new w.UserMask(2, FOUR_POINT, 0.5)).message).toMatch(/^first must be an integer/);
    // Accepted values stay accepted: -0 is the integer 0, null and undefined mean "centred".
    expect(s.outputCount(8, -0, true)).toBe(8);
    expect(new w.UserMask(2, FOUR_POINT, null).firstIndex()).toBe(new w.UserMask(2, FOUR_POINT).firstIndex());
    s.free();
    expectHealthy(w);
  });

  it('refusals name the range the argument really has, and write Infinity as JavaScript does', async () => {
    const { w } = await fresh();
    const sq = new Float64Array(SQUARE);
    const message = (call: () => unknown) => refusal(call).message;
    // Values no u32 or i32 holds used to be named against the type's range ("from 0 to 4294967295").
    expect(message(() => new w.Scheme(-3, 3))).toBe('points must be an integer from 2 to 12, got -3');
    expect(message(() => new w.Scheme(3, -3))).toBe('arity must be an integer from 2 to 1001, got -3');
    expect(message(() => new w.UserMask(-2, FOUR_POINT))).toBe('arity must be an integer from 2 to 1001, got -2');
    expect(message(() => new w.UserMask(2, FOUR_POINT, -3e9))).toBe(
      'first must be an integer from -40000 to 40000, got -3000000000',
    );
    expect(message(() => w.checkMask(2, FOUR_POINT, 2 ** 31))).toMatch(
      /^first must be an integer from -40000 to 40000/,
    );
    expect(message(() => w.bSplinePreset(2, -1))).toBe('degree must be an integer from 0 to 24, got -1');
    const s = new w.Scheme(3, 3);
    expect(message(() => s.refine(sq, -2, 1, true))).toBe('dim must be an integer from 1 to 4, got -2');
    expect(message(() => s.checkRefine(sq, Infinity, 1, true))).toBe(
      'dim must be an integer from 1 to 4, got Infinity',
    );
    expect(message(() => new w.Curve(sq, 0.5))).toBe('dim must be an integer from 1 to 4, got 0.5');
    const m = new w.UserMask(2, TENSION, undefined, '1/16');
    expect(message(() => m.sweepValues('0', '1', -1))).toBe('count must be an integer from 2 to 10000, got -1');
    expect(message(() => w.dividedDifferences(new Float64Array(VALUES), 1, -1))).toBe(
      'order must be an integer from 0 to 2, got -1',
    );
    // Values of the type outside the real range are refused by the core, in its words, as before.
    expect(message(() => new w.Scheme(13, 3))).toMatch(/^points must be an odd number from 3 to 11 or an even/);
    expect(message(() => s.refine(sq, 5, 1, true))).toBe('points must have 1 to 4 coordinates, got 5');
    expect(message(() => w.dividedDifferences(new Float64Array(VALUES), 1, 3))).toBe(
      'derivative order out of range: 0, 1 or 2 allowed, got 3',
    );
    // Infinity, not Rust's "inf"; and no values are refused (the first differences of none were [0]).
    expect(message(() => w.dividedDifferences(new Float64Array(VALUES), Infinity, 1))).toBe(
      'step out of range: must be a positive finite number, got Infinity',
    );
    expect(message(() => w.dividedDifferences(new Float64Array(0), 1, 1))).toBe(
      'values out of range: none were given: at least one is needed',
    );
    expect(Array.from(w.dividedDifferences(new Float64Array(VALUES), 1, 0))).toEqual(VALUES);
    const c = new w.Curve(sq, 2);
    expect(message(() => c.nearest2d(new Float64Array([1, 0, 0, 1, 0, 0]), 0, 0, Infinity))).toBe(
      'screen position out of range: (0, 0) within Infinity px: every number must be finite, the tolerance >= 0',
    );
    expect(message(() => c.reduce2d(new Float64Array([1, 0, 0, 1, 0, 0]), Infinity, 1, 0, 0.5, 1))).toMatch(
      /got Infinity x 1$/,
    );
    for (const o of [s, m, c]) o.free();
    expectHealthy(w);
  });
});

describe('curves are named by their id(), checked against the live ones', () => {
  it('a freed, unknown or repeated curve is refused by name, and the objects still work', async () => {
    const { w } = await fresh();
    const s = new w.Scheme(3, 3);
    const [a, b] = [curve(w), curve(w)];
    const gone = curve(w);
    const goneId = gone.id();
    gone.free();
    expect(refusal(() => s.refineCurve(goneId, 1, true, b.id())).message).toMatch(
      /^from is not the id of a live Curve/,
    );
    expect(refusal(() => s.refineCurve(a.id(), 1, true, 12345)).message).toMatch(/^into is not the id of a live Curve/);
    expect(refusal(() => s.refineCurve(a.id(), 1, true, a.id())).message).toMatch(/^from and into must be two curves/);
    // Over the budget: refused before anything is written, so `into` keeps its points.
    s.setBudget(100);
    expect(refusal(() => s.refineCurve(a.id(), 8, true, b.id())).message).toMatch(/the limit is 100/);
    expect(b.pointCount()).toBe(4);
    s.setBudget(1_000_000);
    s.refineCurve(a.id(), 2, true, b.id());
    expect(b.pointCount()).toBe(36);
    for (const o of [s, a, b]) o.free();
    expectHealthy(w);
  });
});

describe('every export and every argument has its cases here', () => {
  it('each parameter of each exported function, constructor and method appears in ARGS', async () => {
    const { w } = await fresh();
    const covered = new Set(ARGS.map((a) => `${a.label.replace(/ \(.*\)$/, '')}#${a.index}`));
    const missing: string[] = [];
    const expect_ = (label: string, count: number) => {
      for (let i = 0; i < count; i++) if (!covered.has(`${label}#${i}`)) missing.push(`${label} argument ${i}`);
    };
    const skip = new Set(['initSync', 'default']);
    for (const [name, value] of Object.entries(w)) {
      if (typeof value !== 'function' || skip.has(name)) continue;
      const proto = (value as { prototype?: object }).prototype;
      const methods = proto ? Object.getOwnPropertyNames(proto).filter((m) => m !== 'constructor') : [];
      if (methods.length > 0) {
        // A class: its constructor and its methods (free and the symbol-named dispose take none).
        expect_(`new ${name}`, (value as AnyFn).length);
        for (const m of methods) {
          const f = Object.getOwnPropertyDescriptor(proto, m)?.value;
          if (typeof f === 'function') expect_(`${name}.${m}`, (f as AnyFn).length);
        }
      } else {
        expect_(name, (value as AnyFn).length);
      }
    }
    expect(missing).toEqual([]);
    // The free functions without arguments answer in a fresh instance, and leave it healthy.
    expect(JSON.parse(w.presets()).length).toBeGreaterThan(5);
    expectHealthy(w);
  });
});
