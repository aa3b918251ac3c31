import { describe, expect, it } from 'vitest';
import { historyKeyOf, type KeyPress, typingIn } from '../../src/app/history-keys';

const body = { tagName: 'BODY' } as unknown as EventTarget;
const field = (tagName: string, type?: string): EventTarget => ({ tagName, type }) as unknown as EventTarget;
const press = (key: string, mods: Partial<KeyPress> = {}): KeyPress => ({
  key,
  ctrlKey: true,
  metaKey: false,
  shiftKey: false,
  target: body,
  ...mods,
});

describe('history keys', () => {
  it('Ctrl+Z undoes; Ctrl+Shift+Z and Ctrl+Y redo; Cmd works as Ctrl', () => {
    expect(historyKeyOf(press('z'))).toBe('undo');
    expect(historyKeyOf(press('Z', { shiftKey: true }))).toBe('redo');
    expect(historyKeyOf(press('y'))).toBe('redo');
    expect(historyKeyOf(press('z', { ctrlKey: false, metaKey: true }))).toBe('undo');
  });

  it('no modifier, or another key, is no history step', () => {
    expect(historyKeyOf(press('z', { ctrlKey: false }))).toBeNull();
    expect(historyKeyOf(press('x'))).toBeNull();
    expect(historyKeyOf(press('Delete'))).toBeNull();
  });

  it('in a text field the keys are the field’s own; number fields, buttons and the page are not typing', () => {
    for (const t of [field('TEXTAREA'), field('INPUT', 'text'), field('INPUT', 'search')]) {
      expect(typingIn(t)).toBe(true);
      expect(historyKeyOf(press('z', { target: t }))).toBeNull();
    }
    const editable = { tagName: 'DIV', isContentEditable: true } as unknown as EventTarget;
    expect(historyKeyOf(press('y', { target: editable }))).toBeNull();
    for (const t of [field('INPUT', 'number'), field('INPUT', 'checkbox'), field('BUTTON'), body, null]) {
      expect(typingIn(t)).toBe(false);
      expect(historyKeyOf(press('z', { target: t }))).toBe('undo');
    }
  });
});
