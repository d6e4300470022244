/**
 * Share links: the editor's text, deflated and base64url-encoded in the URL hash (#src=…).
 * The hash is untrusted data: it is only ever decoded to text and put in the editor as text.
 * Limits keep a hostile link from making the page inflate megabytes.
 */
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';

export const MAX_SHARE_CHARS = 12_000; //   the encoded hash, about what every browser keeps in a URL
export const MAX_SHARED_TEXT = 64 * 1024; // the decoded text

export class ShareError extends Error {
  override readonly name = 'ShareError';
}

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new ShareError('The shared shader in this link is damaged (unexpected characters).');
  let binary: string;
  try {
    binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  } catch {
    throw new ShareError('The shared shader in this link is damaged.');
  }
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/** The hash fragment (without "#") that carries `text`. Throws ShareError when it would be too long. */
export function encodeShare(text: string): string {
  const encoded = `src=${toBase64Url(deflateSync(strToU8(text), { level: 9 }))}`;
  if (encoded.length > MAX_SHARE_CHARS) {
    throw new ShareError(`This shader is too long to share in a link (${encoded.length} characters; the limit is ${MAX_SHARE_CHARS}). Download it instead.`);
  }
  return encoded;
}

/** The text a hash carries; null when the hash carries none. Throws ShareError for anything broken. */
export function decodeShare(hash: string): string | null {
  const raw = hash.replace(/^#/, '');
  if (!raw) return null;
  if (raw.length > MAX_SHARE_CHARS) throw new ShareError('The shared shader in this link is too long to be real; the step’s own shader is shown.');
  const src = new URLSearchParams(raw).get('src');
  if (src === null) return null;
  const bytes = fromBase64Url(src);
  let inflated: Uint8Array;
  try {
    // Inflate into a bounded buffer: a "zip bomb" link fails here instead of filling memory.
    inflated = inflateSync(bytes, { out: new Uint8Array(MAX_SHARED_TEXT + 1) });
  } catch {
    throw new ShareError('The shared shader in this link is damaged and could not be unpacked.');
  }
  if (inflated.length > MAX_SHARED_TEXT) throw new ShareError('The shared shader in this link is too long; the step’s own shader is shown.');
  const text = strFromU8(inflated);
  if (text.includes('\u0000')) throw new ShareError('The shared shader in this link is not text.');
  return text;
}
