// The `lock` list of a classroom link: a bad entry drops only itself, never the other locks.
import { describe, expect, it } from 'vitest';
import { encode, parse } from '../../src/app/url-state';
import { readLock } from '../../src/classroom/classroom-url';

const lockNotices = (q: string): string[] => parse(q).ignored.filter((l) => l.startsWith('lock:'));

describe('lock=', () => {
  it('keeps the valid names around a typo, in LOCKABLE order, and names the typo once', () => {
    const r = parse('lock=mask,arity,foo');
    expect(r.state.lock).toEqual(['arity', 'mask']);
    expect(lockNotices('lock=mask,arity,foo')).toEqual([
      'lock: "foo" is not one of points, arity, levels, closed, edit, layers, compare, view, preset, mask; ' +
        'ignored, locking arity, mask',
    ]);
  });

  it('takes a trailing, leading or doubled comma as no entry, without a notice', () => {
    for (const q of ['lock=mask,', 'lock=,mask', 'lock=mask,,', 'lock=,,mask,,']) {
      expect(parse(q).state.lock, q).toEqual(['mask']);
      expect(parse(q).ignored, q).toEqual([]);
    }
    expect(parse('lock=,').state.lock).toEqual([]);
    expect(parse('lock=,').ignored).toEqual([]);
  });

  it('names every bad entry in one notice, each once, and says when nothing is left locked', () => {
    expect(lockNotices('lock=foo,bar,foo')).toEqual([
      'lock: "foo", "bar" are not one of points, arity, levels, closed, edit, layers, compare, view, preset, mask; ' +
        'ignored, nothing is locked',
    ]);
    expect(parse('lock=foo,bar').state.lock).toEqual([]);
  });

  it('names at most five of many bad entries, and is case-sensitive as the names are', () => {
    const r = readLock('a,b,c,d,e,f,g,Mask,mask');
    expect(r).toEqual({ lock: ['mask'], unknown: ['a', 'b', 'c', 'd', 'e', 'f', 'g', 'Mask'] });
    expect(lockNotices('lock=a,b,c,d,e,f,g,Mask,mask')[0]).toMatch(/^lock: "a", "b", "c", "d", "e", 3 more are not/);
  });

  it('quotes a hostile entry as text, and the link it writes reloads with no notice', () => {
    const r = parse(`lock=mask,${encodeURIComponent('<img src=x>\u0007')}`);
    expect(r.state.lock).toEqual(['mask']);
    expect(r.ignored[0]).toContain('"<img src=x>\uFFFD"');
    expect(parse(encode(r.state)).ignored).toEqual([]);
    expect(parse(encode(r.state)).state.lock).toEqual(['mask']);
  });
});
