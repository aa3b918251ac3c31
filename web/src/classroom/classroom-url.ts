// The classroom's part of the URL:
//
//   embed   1 for the minimal-chrome embed
//   lock    comma list of locked controls (any of LOCKABLE, written in its order)

import { type ClassroomSlice, LOCKABLE, type Lockable } from '../state/classroom';
import { bool, type Draft, show, take, type UrlCodec } from '../state/url-values';

/** Most refused lock entries a notice names one by one. */
const NAMED_ENTRIES = 5;

/**
 * The locks of a `lock` list, in LOCKABLE's order, and its entries that name no control. A bad
 * entry drops only itself: a classroom link with a typo keeps its other locks rather than opening
 * every control. An empty entry (a trailing or doubled comma) is no entry at all.
 */
export function readLock(s: string): { readonly lock: Lockable[]; readonly unknown: string[] } {
  const set = new Set<Lockable>();
  const unknown: string[] = [];
  for (const t of s.split(',')) {
    if (t === '') continue;
    if ((LOCKABLE as readonly string[]).includes(t)) set.add(t as Lockable);
    else if (!unknown.includes(t)) unknown.push(t);
  }
  return { lock: LOCKABLE.filter((l) => set.has(l)), unknown };
}

/** The one notice for a list's unknown entries: which, what is allowed, and what stays locked. */
function lockNotice(unknown: readonly string[], lock: readonly Lockable[]): string {
  const named = unknown.slice(0, NAMED_ENTRIES).map((t) => show(t));
  if (unknown.length > NAMED_ENTRIES) named.push(`${unknown.length - NAMED_ENTRIES} more`);
  const verb = unknown.length === 1 ? 'is' : 'are';
  const kept = lock.length > 0 ? `locking ${lock.join(', ')}` : 'nothing is locked';
  return `lock: ${named.join(', ')} ${verb} not one of ${LOCKABLE.join(', ')}; ignored, ${kept}`;
}

export const classroomCodec: UrlCodec<ClassroomSlice> = {
  params: ['embed', 'lock'],
  read(raw, s: Draft<ClassroomSlice>, ignored) {
    take(raw, ignored, 'embed', bool, (v) => (s.embed = v));
    const lock = raw.get('lock');
    if (lock !== undefined) {
      const r = readLock(lock);
      s.lock = r.lock;
      if (r.unknown.length > 0) ignored.push(lockNotice(r.unknown, r.lock));
    }
  },
  write(s) {
    const out: [string, string][] = [];
    if (s.embed) out.push(['embed', '1']);
    if (s.lock.length > 0) out.push(['lock', s.lock.join(',')]);
    return out;
  },
};
