// What a number field holds when it holds no number. An <input type="number"> reads '' both when it
// is empty and when its text is no number the browser can read ('abc', '1e309', which overflows a
// double), and Number('') is 0: a field read without this check asked for 0 (the cascade level, the
// Fig. 3 vertex) or was answered about a 0 the student never typed.

/** Why the field's text is no number, naming the field and the value kept; null when it is a number. */
export function noNumber(input: HTMLInputElement, label: string, kept: number | string): string | null {
  if (holdsNumber(input)) return null;
  const what = input.validity?.badInput || input.value.trim() !== '' ? 'is not a number' : 'is empty';
  return `${label} ${what}; kept ${kept}.`;
}

/** Whether the field's text reads as a finite number. */
export function holdsNumber(input: HTMLInputElement): boolean {
  const text = input.value.trim();
  return text !== '' && Number.isFinite(Number(text));
}

/**
 * `noNumber`, and when the field has been left (`left`) holding no number, the value kept written
 * back into it, so that it shows what the state holds; while typing, the text stays as it is.
 */
export function keptUnlessNumber(
  input: HTMLInputElement,
  label: string,
  kept: number | string,
  left: boolean,
): string | null {
  const why = noNumber(input, label, kept);
  if (why && left) input.value = String(kept);
  return why;
}

/**
 * Whether the student may still be typing a number: the field reads no number, empty or not. Text
 * on its way to a number ('-', '1e', '2.') reads as none too, so a field is judged when it is left
 * (its change event), not at each keystroke, which said "is not a number" before the number was in.
 */
export function stillTyping(input: HTMLInputElement): boolean {
  return input.value === '';
}

/**
 * Whether an input event is text typed, pasted or deleted (an `InputEvent` whose `inputType` says
 * so); a step of the spin buttons or arrow keys is a plain `Event` in Chromium, and anything else a
 * browser may send is applied at once as a step is (at worst as before the wait).
 */
function typedText(e: Event): boolean {
  if (typeof InputEvent === 'undefined' || !(e instanceof InputEvent)) return false;
  return /^(insert|delete)/.test(e.inputType) && e.inputType !== 'insertReplacementText';
}

/** How long typed digits wait for the next keystroke before they are applied (keystrokes come 100-300 ms apart). */
export const TYPING_PAUSE_MS = 350;

/**
 * Calls `apply` for the field's input events: at once for a step (its spin buttons and arrow keys,
 * which fire a plain `Event`), after a pause in the typing for typed text (an `InputEvent`), so that
 * typing 12 does not ask for level 1 on the way, nor 99999 for 9, 99 and 999; nothing while the text
 * reads as no number yet ({@link stillTyping}). Its `cancel` drops a wait: a change event (the field
 * left, or Enter) applies the field itself.
 */
export function whenTypingPauses(
  input: HTMLInputElement,
  apply: () => void,
  pauseMs = TYPING_PAUSE_MS,
): { cancel(): void } {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const cancel = (): void => {
    clearTimeout(timer);
    timer = undefined;
  };
  input.addEventListener('input', (e) => {
    cancel();
    if (stillTyping(input)) return;
    if (typedText(e)) timer = setTimeout(apply, pauseMs);
    else apply();
  });
  return { cancel };
}
