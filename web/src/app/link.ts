// Links that reproduce a state and survive real servers. The query is what servers see; many stop
// at 8 kB or less (a 2,000-point polygon takes 25-37 kB), so a link whose server part (path and
// query) would pass SERVER_LIMIT carries the whole query compressed in the fragment instead
// (`#z=`, deflate-raw then base64url), which no server sees, and keeps only the view and scheme in
// its query. Links in the plain query form keep working.

import type { AppState } from '../state/state';
import { formatCount } from '../ui/format';
import { encode, type Parsed, parse } from './url-state';

/** The longest server part (path, "?", query) a link of the app has. */
export const SERVER_LIMIT = 2000;
/** The fragment's key. */
const KEY = 'z=';
/** Most characters a fragment may expand to (the longest query a state makes is far shorter). */
const MAX_EXPANDED = 4_000_000;

/** The plain link ("?query") when its server part fits, else null (the link needs the fragment). */
export function plainLink(s: AppState, pathname: string): string | null {
  const query = `?${encode(s)}`;
  return pathname.length + query.length < SERVER_LIMIT ? query : null;
}

const toBase64Url = (bytes: Uint8Array): string => {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) bin += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
};

const fromBase64Url = (text: string): Uint8Array => {
  const bin = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
};

async function deflate(text: string): Promise<Uint8Array> {
  const stream = new Blob([text]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  return new Uint8Array(await new Response(stream).arrayBuffer());
}

/** Inflates at most MAX_EXPANDED characters; throws on anything that is not what deflate() made. */
async function inflate(bytes: Uint8Array): Promise<string> {
  const stream = new Blob([bytes as BlobPart]).stream().pipeThrough(new DecompressionStream('deflate-raw'));
  const reader = stream.getReader();
  const decoder = new TextDecoder('utf-8', { fatal: true });
  let out = '';
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    out += decoder.decode(value, { stream: true });
    if (out.length > MAX_EXPANDED) {
      await reader.cancel();
      throw new Error(`it expands to more than ${formatCount(MAX_EXPANDED)} characters`);
    }
  }
  return out + decoder.decode();
}

/** The link ("?query" or "?head#z=…") that reproduces `s` from a page at `pathname`. */
export async function linkOf(s: AppState, pathname: string): Promise<string> {
  const plain = plainLink(s, pathname);
  if (plain !== null) return plain;
  const head = new URLSearchParams({ view: s.view, pts: String(s.points), a: String(s.arity) });
  return `?${head}#${KEY}${toBase64Url(await deflate(encode(s)))}`;
}

/**
 * Reads a link's state from its query and fragment. A `#z=` fragment holds the whole query (it
 * wins over the query's head); one that cannot be read is reported and the query is used.
 */
export async function readLink(search: string, hash: string): Promise<Parsed> {
  if (!hash.startsWith(`#${KEY}`)) return parse(search);
  try {
    const text = await inflate(fromBase64Url(hash.slice(1 + KEY.length)));
    return parse(text);
  } catch (e) {
    const parsed = parse(search);
    const why = e instanceof Error && e.message.startsWith('it expands') ? e.message : 'it is not a link of this app';
    return {
      ...parsed,
      ignored: [`the link's #z= fragment could not be read (${why}); using its query`, ...parsed.ignored],
    };
  }
}
