/**
 * Share links: the editor's text, deflated and base64url-encoded in the URL hash (#src=…).
 * The hash is untrusted data: it is only ever decoded to text and put in the editor as text.
 * Limits keep a hostile link from making the page inflate megabytes.
 */
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';
import { PhrasedError } from '../i18n/phrase';

export const MAX_SHARE_CHARS = 12_000; //   the encoded hash, about what every browser keeps in a URL
export const MAX_SHARED_TEXT = 64 * 1024; // the decoded text

/** A link that cannot carry or give back a shader; its phrase says why (src/i18n/strings/lesson.ts). */
export class ShareError extends PhrasedError {
  override readonly name = 'ShareError';
}

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new ShareError({ key: 'editor.share.badCharacters' });
  let binary: string;
  try {
    binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  } catch {
    throw new ShareError({ key: 'editor.share.damaged' });
  }
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/** The hash fragment (without "#") that carries `text`. Throws ShareError when it would be too long. */
export function encodeShare(text: string): string {
  const encoded = `src=${toBase64Url(deflateSync(strToU8(text), { level: 9 }))}`;
  if (encoded.length > MAX_SHARE_CHARS) {
    throw new ShareError({ key: 'editor.share.tooLongToShare', vars: { length: encoded.length, limit: MAX_SHARE_CHARS } });
  }
  return encoded;
}

/** The text a hash carries; null when the hash carries none. Throws ShareError for anything broken. */
export function decodeShare(hash: string): string | null {
  const raw = hash.replace(/^#/, '');
  if (!raw) return null;
  if (raw.length > MAX_SHARE_CHARS) throw new ShareError({ key: 'editor.share.hashTooLong' });
  const src = new URLSearchParams(raw).get('src');
  if (src === null) return null;
  const bytes = fromBase64Url(src);
  let inflated: Uint8Array;
  try {
    // Inflate into a bounded buffer: a "zip bomb" link fails here instead of filling memory.
    inflated = inflateSync(bytes, { out: new Uint8Array(MAX_SHARED_TEXT + 1) });
  } catch {
    throw new ShareError({ key: 'editor.share.notUnpacked' });
  }
  if (inflated.length > MAX_SHARED_TEXT) throw new ShareError({ key: 'editor.share.textTooLong' });
  const text = strFromU8(inflated);
  if (text.includes('\u0000')) throw new ShareError({ key: 'editor.share.notText' });
  return text;
}
