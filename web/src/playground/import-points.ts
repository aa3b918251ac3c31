// Importing points from pasted text: CSV or JSON. Pure; errors name the line that is wrong.
//
// CSV: one point a line, "x,y" (or separated by ";", tabs or spaces), "#" starts a comment, a blank
//      line starts a new shape, an optional header line "x,y" at the top.
// JSON: [[x,y],...] (one shape), [[[x,y],...],...] (several), [{"x":..,"y":..},...], or an object
//      {"shapes": [...]} / {"points": [...]} with an optional "closed": true|false.

import { MAX_CONTROL_POINTS, MAX_COORD, MAX_SHAPES, type Pt, type Shape } from '../state/state';
import { formatCount } from '../ui/format';

export type ImportResult =
  { ok: true; shapes: Shape[]; closed?: boolean; format: 'csv' | 'json' } | { ok: false; error: string; line?: number };

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?$/i;
const MAX_TEXT = 2_000_000;

function quote(s: string): string {
  return JSON.stringify(s.length > 40 ? `${s.slice(0, 40)}…` : s);
}

function fail(error: string, line?: number): ImportResult {
  return { ok: false, error: line === undefined ? error : `line ${line}: ${error}`, line };
}

function checkCoord(x: number): boolean {
  return Number.isFinite(x) && Math.abs(x) <= MAX_COORD;
}

export function importPoints(text: string): ImportResult {
  if (text.length > MAX_TEXT) return fail(`the text is longer than ${formatCount(MAX_TEXT)} characters`);
  const first = text.trimStart()[0];
  if (first === '[' || first === '{') return importJson(text);
  return importCsv(text);
}

// ---- CSV ------------------------------------------------------------------------------------------

export function importCsv(text: string): ImportResult {
  const lines = text.split(/\r\n|\r|\n/);
  const shapes: Pt[][] = [];
  let current: Pt[] = [];
  let total = 0;
  let seenData = false;
  for (let i = 0; i < lines.length; i++) {
    const lineNo = i + 1;
    const hash = lines[i].indexOf('#');
    const body = (hash >= 0 ? lines[i].slice(0, hash) : lines[i]).trim();
    if (body === '') {
      // A blank line (not a comment-only line) ends the current shape.
      if (lines[i].trim() === '' && current.length > 0) {
        shapes.push(current);
        current = [];
      }
      continue;
    }
    const fields = body.split(/\s*[,;\t]\s*|\s+/);
    if (!seenData && fields.length === 2 && fields.every((f) => /^[a-z_]+$/i.test(f))) {
      seenData = true; // a header such as "x,y"
      continue;
    }
    seenData = true;
    if (fields.length !== 2) {
      return fail(
        `${quote(body)} has ${fields.length} field${fields.length === 1 ? '' : 's'}; expected two numbers x,y`,
        lineNo,
      );
    }
    const xy: number[] = [];
    for (const f of fields) {
      if (!NUMBER.test(f)) return fail(`${quote(f)} is not a number`, lineNo);
      const v = Number(f);
      if (!checkCoord(v)) return fail(`${quote(f)} is beyond ±${MAX_COORD}`, lineNo);
      xy.push(v === 0 ? 0 : v);
    }
    if (++total > MAX_CONTROL_POINTS) return fail(`more than ${MAX_CONTROL_POINTS} points`, lineNo);
    current.push([xy[0], xy[1]]);
  }
  if (current.length > 0) shapes.push(current);
  if (shapes.length === 0) return fail('no points found: write one point a line, like 0.5,1');
  if (shapes.length > MAX_SHAPES) return fail(`more than ${MAX_SHAPES} shapes`);
  return { ok: true, shapes, format: 'csv' };
}

// ---- JSON: a small parser that remembers the line of every value -----------------------------------

type JNode =
  | { t: 'num'; v: number; line: number }
  | { t: 'str'; v: string; line: number }
  | { t: 'lit'; v: boolean | null; line: number }
  | { t: 'arr'; v: JNode[]; line: number }
  | { t: 'obj'; v: Map<string, JNode>; line: number };

class JsonError extends Error {
  constructor(
    message: string,
    readonly line: number,
  ) {
    super(message);
  }
}

/** A JSON reader that knows the line of every value, so that an error can name it. */
class JsonReader {
  private i = 0;
  private line = 1;
  private depth = 0;

  constructor(private readonly text: string) {}

  read(): JNode {
    const root = this.value();
    this.ws();
    if (this.i < this.text.length) this.err(`unexpected ${quote(this.text.slice(this.i, this.i + 12))} after the end`);
    return root;
  }

  private ws(): void {
    const text = this.text;
    while (this.i < text.length) {
      const c = text[this.i];
      if (c === '\n') this.line++;
      else if (c !== ' ' && c !== '\t' && c !== '\r') break;
      this.i++;
    }
  }

  private err(msg: string): never {
    throw new JsonError(msg, this.line);
  }

  /** After an item of a list or object: a comma (true), or the closing bracket (false). */
  private next(close: ']' | '}', what: string): boolean {
    this.ws();
    const c = this.text[this.i];
    if (c === ',') {
      this.i++;
      return true;
    }
    if (c === close) {
      this.i++;
      this.depth--;
      return false;
    }
    return this.err(
      c === undefined
        ? `the text ends inside ${what}: a "${close}" is missing`
        : `expected "," or "${close}" but found ${quote(c)}`,
    );
  }

  /** Opens a list or object; true when it is empty (and already closed). */
  private open(close: ']' | '}'): boolean {
    if (++this.depth > 20) this.err('nested too deeply');
    this.i++;
    this.ws();
    if (this.text[this.i] !== close) return false;
    this.i++;
    this.depth--;
    return true;
  }

  private array(start: number): JNode {
    const items: JNode[] = [];
    if (!this.open(']')) {
      do items.push(this.value());
      while (this.next(']', 'a list'));
    }
    return { t: 'arr', v: items, line: start };
  }

  private object(start: number): JNode {
    const map = new Map<string, JNode>();
    if (!this.open('}')) {
      do {
        this.ws();
        if (this.text[this.i] !== '"') this.err('expected a "quoted" key');
        const key = this.str();
        this.ws();
        if (this.text[this.i] !== ':') this.err(`expected ":" after the key ${quote(key)}`);
        this.i++;
        map.set(key, this.value());
      } while (this.next('}', 'an object'));
    }
    return { t: 'obj', v: map, line: start };
  }

  private value(): JNode {
    this.ws();
    const start = this.line;
    const text = this.text;
    const c = text[this.i];
    if (c === '[') return this.array(start);
    if (c === '{') return this.object(start);
    if (c === '"') return { t: 'str', v: this.str(), line: start };
    const m = /^-?(?:0|[1-9]\d*)(?:\.\d+)?(?:[eE][+-]?\d+)?/.exec(text.slice(this.i, this.i + 400));
    if (m) {
      this.i += m[0].length;
      return { t: 'num', v: Number(m[0]), line: start };
    }
    for (const [word, v] of [
      ['true', true],
      ['false', false],
      ['null', null],
    ] as const) {
      if (text.startsWith(word, this.i)) {
        this.i += word.length;
        return { t: 'lit', v, line: start };
      }
    }
    return this.err(
      c === undefined
        ? 'the text ends where a value was expected'
        : `unexpected ${quote(text.slice(this.i, this.i + 12))}`,
    );
  }

  private str(): string {
    const m = /^"(?:[^"\\\n]|\\.)*"/.exec(this.text.slice(this.i, this.i + 10_000));
    if (!m) return this.err('a string is not closed on its line');
    this.i += m[0].length;
    try {
      return JSON.parse(m[0]) as string;
    } catch {
      return this.err('a string has a bad escape');
    }
  }
}

function parseJson(text: string): JNode {
  return new JsonReader(text).read();
}

function toPoint(n: JNode, what: string): Pt {
  let x: JNode | undefined;
  let y: JNode | undefined;
  if (n.t === 'arr') {
    if (n.v.length !== 2) throw new JsonError(`${what} has ${n.v.length} numbers; expected [x, y]`, n.line);
    [x, y] = n.v;
  } else if (n.t === 'obj') {
    x = n.v.get('x');
    y = n.v.get('y');
    if (!x || !y) throw new JsonError(`${what} needs "x" and "y"`, n.line);
  } else throw new JsonError(`${what} is not [x, y] or {"x": .., "y": ..}`, n.line);
  const coord = (c: JNode, name: string): number => {
    if (c.t !== 'num') throw new JsonError(`${name} of ${what} is not a number`, c.line);
    if (!checkCoord(c.v)) throw new JsonError(`${name} of ${what} is beyond ±${MAX_COORD}`, c.line);
    return c.v === 0 ? 0 : c.v;
  };
  return [coord(x, 'x'), coord(y, 'y')];
}

function isPointNode(n: JNode): boolean {
  return n.t === 'obj' || (n.t === 'arr' && (n.v.length === 0 || n.v[0].t === 'num'));
}

export function importJson(text: string): ImportResult {
  try {
    const root = parseJson(text);
    let list: JNode = root;
    let closed: boolean | undefined;
    if (root.t === 'obj') {
      const c = root.v.get('closed');
      if (c) {
        if (c.t !== 'lit' || typeof c.v !== 'boolean') throw new JsonError('"closed" must be true or false', c.line);
        closed = c.v;
      }
      const inner = root.v.get('shapes') ?? root.v.get('points');
      if (!inner) throw new JsonError('expected a "points" or "shapes" list', root.line);
      list = inner;
    }
    if (list.t !== 'arr') throw new JsonError('expected a list of points', list.line);
    if (list.v.length === 0) throw new JsonError('the list of points is empty', list.line);
    // One shape (a list of points) or several (a list of lists of points)?
    const several = list.v[0].t === 'arr' && !isPointNode(list.v[0]);
    const groups = several ? list.v : [list];
    if (groups.length > MAX_SHAPES) throw new JsonError(`more than ${MAX_SHAPES} shapes`, list.line);
    const shapes: Pt[][] = [];
    let total = 0;
    groups.forEach((g, gi) => {
      if (g.t !== 'arr') throw new JsonError(`shape ${gi + 1} is not a list of points`, g.line);
      if (g.v.length === 0) throw new JsonError(`shape ${gi + 1} is empty`, g.line);
      const shape: Pt[] = [];
      g.v.forEach((p, pi) => {
        if (++total > MAX_CONTROL_POINTS) throw new JsonError(`more than ${MAX_CONTROL_POINTS} points`, p.line);
        shape.push(toPoint(p, several ? `point ${pi + 1} of shape ${gi + 1}` : `point ${pi + 1}`));
      });
      shapes.push(shape);
    });
    return closed === undefined ? { ok: true, shapes, format: 'json' } : { ok: true, shapes, closed, format: 'json' };
  } catch (e) {
    if (e instanceof JsonError) return fail(e.message, e.line);
    return fail(`the JSON could not be read: ${String(e)}`);
  }
}
