// Number fields: typed digits wait for a pause in the typing, steps of the spin buttons do not.

import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { TYPING_PAUSE_MS, whenTypingPauses } from '../../src/ui/number-field';

/** What a browser fires for typed text (Node has no InputEvent); a step fires a plain Event. */
class FakeInputEvent extends Event {
  constructor(
    type: string,
    readonly inputType = 'insertText',
  ) {
    super(type);
  }
}

/** An <input type="number"> as far as whenTypingPauses reads one: its value and its events. */
function field(value: string): HTMLInputElement {
  const target = new EventTarget() as EventTarget & { value: string };
  target.value = value;
  return target as unknown as HTMLInputElement;
}

describe('whenTypingPauses', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.stubGlobal('InputEvent', FakeInputEvent);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('applies a step of the spin buttons or arrow keys at once', () => {
    const input = field('3');
    const apply = vi.fn();
    whenTypingPauses(input, apply);
    input.dispatchEvent(new Event('input'));
    expect(apply).toHaveBeenCalledTimes(1);
  });

  it('applies at once an input event that is no typing (a replacement a browser may send for a step)', () => {
    const input = field('3');
    const apply = vi.fn();
    whenTypingPauses(input, apply);
    input.dispatchEvent(new FakeInputEvent('input', 'insertReplacementText'));
    input.dispatchEvent(new FakeInputEvent('input', ''));
    expect(apply).toHaveBeenCalledTimes(2);
    input.dispatchEvent(new FakeInputEvent('input', 'deleteContentBackward'));
    input.dispatchEvent(new FakeInputEvent('input', 'insertFromPaste'));
    expect(apply).toHaveBeenCalledTimes(2);
    vi.advanceTimersByTime(TYPING_PAUSE_MS);
    expect(apply).toHaveBeenCalledTimes(3);
  });

  it('applies typed digits once, a pause after the last keystroke', () => {
    const input = field('1');
    const seen: string[] = [];
    whenTypingPauses(input, () => seen.push(input.value));
    input.dispatchEvent(new FakeInputEvent('input'));
    vi.advanceTimersByTime(TYPING_PAUSE_MS - 100);
    input.value = '12';
    input.dispatchEvent(new FakeInputEvent('input'));
    vi.advanceTimersByTime(TYPING_PAUSE_MS - 1);
    expect(seen).toEqual([]);
    vi.advanceTimersByTime(1);
    expect(seen).toEqual(['12']);
  });

  it('drops a wait when the text reads as no number yet, and on cancel', () => {
    const input = field('1');
    const apply = vi.fn();
    const typed = whenTypingPauses(input, apply);
    input.dispatchEvent(new FakeInputEvent('input'));
    input.value = ''; // "1e": the browser reads no number
    input.dispatchEvent(new FakeInputEvent('input'));
    vi.advanceTimersByTime(10 * TYPING_PAUSE_MS);
    expect(apply).not.toHaveBeenCalled();
    input.value = '4';
    input.dispatchEvent(new FakeInputEvent('input'));
    typed.cancel(); // the field was left: its change handler applies it
    vi.advanceTimersByTime(10 * TYPING_PAUSE_MS);
    expect(apply).not.toHaveBeenCalled();
  });
});
