// Which view is shown, when a view's code comes in a chunk of its own (loaded the first time the
// view is wanted): showing A and then B before A's code has arrived ends with B shown and A not even
// built, and a load that fails is reported for the view that is shown, never left as a rejection.
// No DOM here: the switcher (view-switcher.ts) gives the loads and shows the reports.

/** What a built view is told: it is shown (true) or hidden (false). */
export interface Activatable {
  setActive(active: boolean): void;
}

/** A failed load of the view that is shown, or null when there is nothing to report. */
export type LoadProblem<N> = { readonly name: N; readonly error: unknown } | null;

export interface LazyViewsHooks<N, V extends Activatable> {
  /** Loads a view's code; resolves to what builds the view (called once, when it is first shown). */
  load(name: N): Promise<() => V>;
  /** Tells the page the shown view could not be loaded or built (null: the shown view is fine). */
  report(problem: LoadProblem<N>): void;
}

export class LazyViews<N, V extends Activatable> {
  private readonly builders = new Map<N, () => V>();
  private readonly loading = new Map<N, Promise<void>>();
  private readonly built = new Map<N, V>();
  private shown: N | null = null;
  private active: N | null = null;

  constructor(private readonly hooks: LazyViewsHooks<N, V>) {}

  /**
   * Shows `name`: the other views are hidden at once; `name` is built and shown now if its code is
   * here, else when it arrives, if it is still the one to show. Resolves once that is settled.
   */
  show(name: N): Promise<void> {
    this.shown = name;
    if (this.active !== null && this.active !== name) {
      this.built.get(this.active)?.setActive(false);
      this.active = null;
    }
    this.hooks.report(null);
    if (this.builders.has(name)) {
      this.activate(name);
      return Promise.resolve();
    }
    return this.fetch(name).then(() => this.activate(name));
  }

  /** Starts loading `name`'s code without showing it (a link's view, while the page starts). */
  preload(name: N): Promise<void> {
    return this.fetch(name);
  }

  /** The view the page shows (built or not yet). */
  get current(): N | null {
    return this.shown;
  }

  /** Whether `name` is built. */
  isBuilt(name: N): boolean {
    return this.built.has(name);
  }

  private activate(name: N): void {
    if (this.shown !== name || this.active === name) return;
    let view = this.built.get(name);
    if (!view) {
      const build = this.builders.get(name);
      if (!build) return; // its load failed: reported by fetch
      try {
        view = build();
      } catch (error) {
        this.hooks.report({ name, error });
        return;
      }
      this.built.set(name, view);
    }
    this.active = name;
    view.setActive(true);
  }

  /** Loads `name`'s code once; a failed load is forgotten, so that showing the view again tries again. */
  private fetch(name: N): Promise<void> {
    if (this.builders.has(name)) return Promise.resolve();
    const pending = this.loading.get(name);
    if (pending) return pending;
    // A load that throws at once is a failed load too.
    const load = new Promise<() => V>((resolve) => resolve(this.hooks.load(name)))
      .then(
        (build) => {
          this.builders.set(name, build);
        },
        (error: unknown) => {
          if (this.shown === name) this.hooks.report({ name, error });
        },
      )
      .finally(() => this.loading.delete(name));
    this.loading.set(name, load);
    return load;
  }
}
