// The views whose code comes later: the last view asked for is the one shown, whatever order the
// chunks arrive in, and a failed load is reported (never a rejection left unhandled).
import { describe, expect, it } from 'vitest';
import { LazyViews, type LoadProblem } from '../../src/app/lazy-views';

type Name = 'a' | 'b' | 'c';

/** A view that logs what it is told. */
class FakeView {
  readonly log: boolean[] = [];
  setActive(active: boolean): void {
    this.log.push(active);
  }
  get active(): boolean {
    return this.log.at(-1) ?? false;
  }
}

interface Pending {
  resolve(): void;
  reject(error: unknown): void;
}

/** LazyViews whose loads wait until the test settles them. */
function harness() {
  const views = new Map<Name, FakeView>();
  const pending = new Map<Name, Pending>();
  const loads: Name[] = [];
  const reports: LoadProblem<Name>[] = [];
  const lazy = new LazyViews<Name, FakeView>({
    load: (name) => {
      loads.push(name);
      return new Promise((resolve, reject) => {
        const build = () => {
          const v = new FakeView();
          views.set(name, v);
          return v;
        };
        pending.set(name, { resolve: () => resolve(build), reject });
      });
    },
    report: (p) => reports.push(p),
  });
  const settle = async (name: Name, error?: unknown): Promise<void> => {
    const p = pending.get(name);
    if (!p) throw new Error(`${name} is not loading`);
    pending.delete(name);
    if (error === undefined) p.resolve();
    else p.reject(error);
    // Let the continuations run.
    for (let i = 0; i < 5; i++) await Promise.resolve();
  };
  return { lazy, views, loads, reports, settle };
}

const problems = (reports: LoadProblem<Name>[]) => reports.filter((r) => r !== null);

describe('LazyViews', () => {
  it('shows B, and never builds A, when B is asked for while A is loading', async () => {
    const { lazy, views, settle } = harness();
    const showA = lazy.show('a');
    const showB = lazy.show('b');
    await settle('b');
    await showB;
    expect(views.get('b')?.log).toEqual([true]);
    await settle('a');
    await showA;
    expect(lazy.current).toBe('b');
    expect(lazy.isBuilt('a')).toBe(false);
    expect(views.get('b')?.active).toBe(true);
  });

  it('shows B when A arrives after B (A loading, B already built)', async () => {
    const { lazy, views, settle } = harness();
    const first = lazy.show('b');
    await settle('b');
    await first;
    const showA = lazy.show('a');
    expect(views.get('b')?.active).toBe(false);
    void lazy.show('b');
    await settle('a');
    await showA;
    expect(lazy.isBuilt('a')).toBe(false);
    expect(views.get('b')?.log).toEqual([true, false, true]);
  });

  it('builds a view once, and hides the one shown before', async () => {
    const { lazy, views, loads, settle } = harness();
    const showA = lazy.show('a');
    await settle('a');
    await showA;
    const showB = lazy.show('b');
    await settle('b');
    await showB;
    await lazy.show('a');
    expect(loads).toEqual(['a', 'b']);
    expect(views.get('a')?.log).toEqual([true, false, true]);
    expect(views.get('b')?.log).toEqual([true, false]);
  });

  it('loads a preloaded view once and builds it only when shown', async () => {
    const { lazy, views, loads, settle } = harness();
    const pre = lazy.preload('c');
    const showC = lazy.show('c');
    expect(loads).toEqual(['c']);
    await settle('c');
    await Promise.all([pre, showC]);
    expect(views.get('c')?.log).toEqual([true]);
    void lazy.preload('a');
    await settle('a');
    expect(lazy.isBuilt('a')).toBe(false);
  });

  it('reports a failed load of the shown view, and tries again when it is shown again', async () => {
    const { lazy, views, loads, reports, settle } = harness();
    const showA = lazy.show('a');
    const offline = new TypeError('Failed to fetch dynamically imported module');
    await settle('a', offline);
    await expect(showA).resolves.toBeUndefined();
    expect(problems(reports)).toEqual([{ name: 'a', error: offline }]);
    expect(lazy.isBuilt('a')).toBe(false);
    // Another view clears the report; showing A again loads it again.
    const showB = lazy.show('b');
    expect(reports.at(-1)).toBeNull();
    await settle('b');
    await showB;
    const again = lazy.show('a');
    expect(loads).toEqual(['a', 'b', 'a']);
    expect(views.get('b')?.active).toBe(false);
    await settle('a');
    await again;
    expect(views.get('a')?.active).toBe(true);
  });

  it('does not report a failed load of a view no longer shown', async () => {
    const { lazy, reports, settle } = harness();
    const showA = lazy.show('a');
    const showB = lazy.show('b');
    await settle('a', new Error('offline'));
    await settle('b');
    await Promise.all([showA, showB]);
    expect(problems(reports)).toEqual([]);
    expect(lazy.current).toBe('b');
  });

  it('reports a load that throws at once, and a build that throws', async () => {
    const reports: LoadProblem<Name>[] = [];
    const lazy = new LazyViews<Name, FakeView>({
      load: (name) => {
        if (name === 'a') throw new Error('no view a');
        return Promise.resolve(() => {
          throw new Error('broken b');
        });
      },
      report: (p) => reports.push(p),
    });
    await lazy.show('a');
    await lazy.show('b');
    expect(problems(reports).map((p) => p && [p.name, (p.error as Error).message])).toEqual([
      ['a', 'no view a'],
      ['b', 'broken b'],
    ]);
  });
});
