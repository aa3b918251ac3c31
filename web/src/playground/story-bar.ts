// The story's controls, for a projector: start and stop, back, play or pause, forward, the speed and
// the vertex, and a line that says what the step shows. The arrow keys step back and forth
// anywhere in the bar. They work embedded and locked: a story changes how the picture is shown,
// not the picture.

import type { Actions, Refusal } from '../state/actions';
import { type AppState, STORY_SPEEDS, type Story } from '../state/state';
import { h, NoticeSlot, setAttr, setProp, setText } from '../ui/dom';
import { isLastStep, nextStep, previousStep, startStory } from './story';

export class StoryBar {
  readonly el: HTMLElement;
  private readonly toggle = h('button', { type: 'button', 'data-testid': 'story-toggle', 'aria-pressed': 'false' });
  private readonly back = h('button', { type: 'button', 'data-testid': 'story-back', 'aria-label': 'Previous step' });
  private readonly play = h('button', { type: 'button', 'data-testid': 'story-play', 'aria-pressed': 'false' });
  private readonly forward = h('button', { type: 'button', 'data-testid': 'story-forward', 'aria-label': 'Next step' });
  private readonly speed = h('select', { 'data-testid': 'story-speed', 'aria-label': 'Seconds per step' });
  private readonly vertex = h('input', {
    type: 'number',
    min: 0,
    step: 1,
    'data-testid': 'story-vertex',
    'aria-label': 'Vertex of the story',
  });
  private readonly status = h('span', { class: 'story-status', 'data-testid': 'story-status', 'aria-live': 'polite' });
  private timer = 0;
  /** Why a typed vertex was not taken. */
  private readonly notice: NoticeSlot;

  constructor(
    private readonly get: () => AppState,
    private readonly actions: Actions,
  ) {
    this.back.textContent = '‹ Back';
    this.forward.textContent = 'Next ›';
    for (const v of STORY_SPEEDS) this.speed.append(h('option', { value: v, text: `${v} s a step` }));
    const controls = h('span', { class: 'story-controls' }, this.back, this.play, this.forward, this.speed);
    controls.append(h('label', {}, h('span', { text: ' vertex ' }), this.vertex));
    this.el = h('div', {
      class: 'story-bar',
      role: 'group',
      'aria-label': 'The levels as a story',
      'data-testid': 'story',
    });
    this.el.append(this.toggle, controls, this.status);
    this.notice = new NoticeSlot(this.el);
    this.toggle.addEventListener('click', () => this.set(this.get().story ? null : startStory(this.get())));
    this.back.addEventListener('click', () => this.step(-1));
    this.forward.addEventListener('click', () => this.step(1));
    this.play.addEventListener('click', () => (this.timer ? this.pause() : this.start()));
    this.speed.addEventListener('change', () => this.edit({ speed: Number(this.speed.value) }));
    this.vertex.addEventListener('change', () => this.onVertex());
    this.el.addEventListener('keydown', (e) => {
      if (e.target === this.vertex || e.target === this.speed) return;
      if (e.key === 'ArrowRight' || e.key === 'ArrowLeft') {
        e.preventDefault();
        this.step(e.key === 'ArrowRight' ? 1 : -1);
      }
    });
  }

  private set(story: Story | null): void {
    if (story === null) this.pause();
    this.actions.setStory(story);
  }

  /** A typed vertex: taken when the story's shape has it, else refused (setStory says why), the story kept. */
  private onVertex(): void {
    const t = this.get().story;
    if (!t) return;
    const text = this.vertex.value.trim();
    const why = this.edit({ vertex: text === '' ? Number.NaN : Number(text) });
    this.notice.set(why && `${why} The story stays at vertex ${t.vertex}.`);
    if (why) this.vertex.value = String(t.vertex);
  }

  private edit(patch: Partial<Story>): Refusal {
    const t = this.get().story;
    return t ? this.actions.setStory({ ...t, ...patch }) : null;
  }

  private step(by: 1 | -1): void {
    const s = this.get();
    const t = s.story ?? startStory(s);
    if (!t) return;
    this.set(s.story === null ? t : by > 0 ? nextStep(t, s.levels) : previousStep(t));
  }

  private start(): void {
    const s = this.get();
    let t = s.story ?? startStory(s);
    if (!t) return;
    if (isLastStep(t, s.levels)) t = { ...t, level: 1, part: 'stencil' }; // play again from the start
    this.actions.setStory(t);
    const tick = (): void => {
      const cur = this.get();
      if (!cur.story || isLastStep(cur.story, cur.levels)) {
        this.pause();
        return;
      }
      this.actions.setStory(nextStep(cur.story, cur.levels));
      this.timer = window.setTimeout(tick, cur.story.speed * 1000);
    };
    this.timer = window.setTimeout(tick, t.speed * 1000);
    this.update(this.get());
  }

  private pause(): void {
    if (this.timer) clearTimeout(this.timer);
    this.timer = 0;
    this.update(this.get());
  }

  /** Shows the state; written only where it changes (this runs on every frame of a drag). */
  update(s: AppState): void {
    const t = s.story;
    this.el.classList.toggle('active', t !== null);
    setText(this.toggle, t ? 'End the story' : 'Play the levels as a story');
    setAttr(this.toggle, 'aria-pressed', String(t !== null));
    const playing = this.timer !== 0;
    setText(this.play, playing ? '❚❚ Pause' : '▶ Play');
    setAttr(this.play, 'aria-label', playing ? 'Pause' : 'Play');
    setAttr(this.play, 'aria-pressed', String(playing));
    setProp(this.play, 'disabled', s.levels < 1 || s.shapes.length === 0);
    setProp(this.back, 'disabled', t === null || (t.level === 1 && t.part === 'stencil'));
    setProp(this.forward, 'disabled', t !== null && isLastStep(t, s.levels));
    setProp(this.speed, 'disabled', t === null);
    setProp(this.vertex, 'disabled', t === null);
    if (t === null) this.notice.set(null);
    const shape = t ? s.shapes[t.shape] : undefined;
    setAttr(this.vertex, 'max', shape ? String(shape.length - 1) : '');
    if (t) {
      this.speed.value = String(t.speed);
      if (document.activeElement !== this.vertex) this.vertex.value = String(t.vertex);
    }
    setAttr(this.status, 'data-level', t ? String(t.level) : '');
    setAttr(this.status, 'data-part', t ? t.part : '');
    setText(
      this.status,
      t
        ? t.part === 'stencil'
          ? `Level ${t.level} of ${s.levels}: the new points next to vertex ${t.vertex}, each from its stencil`
          : `Level ${t.level} of ${s.levels}: all its points`
        : '',
    );
  }
}
