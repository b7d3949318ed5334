// Share links: `#scene=` + base64url (no padding) of deflate-raw of the UTF-8 JSON document.
// A payload comes from strangers, so each stage is bounded: the payload's length before
// decoding, and the inflated size while it streams, so a zip bomb stops early.

import { failure } from '../i18n/i18n';

export const MAX_PAYLOAD_CHARS = 64 * 1024;
export const MAX_INFLATED_BYTES = 1024 * 1024;

export type DecodeResult = { ok: true; text: string } | { ok: false; readonly message: string };

export function bytesToBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function base64UrlToBytes(padded: string): Uint8Array<ArrayBuffer> | undefined {
  // Links carry no padding, but a tool that adds it should not break one.
  const text = padded.replace(/={1,2}$/, '');
  if (!/^[A-Za-z0-9_-]*$/.test(text) || text.length % 4 === 1) return undefined;
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

async function collect(stream: ReadableStream<Uint8Array>, limit: number): Promise<Uint8Array | 'too large'> {
  const reader = stream.getReader();
  const parts: Uint8Array[] = [];
  let total = 0;
  for (;;) {
    const { done, value } = await reader.read();
    if (done) break;
    total += value.length;
    if (total > limit) {
      await reader.cancel();
      return 'too large';
    }
    parts.push(value);
  }
  const out = new Uint8Array(total);
  let offset = 0;
  for (const part of parts) {
    out.set(part, offset);
    offset += part.length;
  }
  return out;
}

/**
 * The bytes as a stream of small pieces, handed out only as the reader asks for them: a
 * decompressor fed this way makes at most about a piece's worth of output ahead of its
 * reader, so stopping the reader at a cap stops the work too.
 */
function streamOf(bytes: Uint8Array<ArrayBuffer>, pieceSize = 256): ReadableStream<BufferSource> {
  let offset = 0;
  return new ReadableStream(
    {
      pull(controller) {
        if (offset >= bytes.length) {
          controller.close();
          return;
        }
        controller.enqueue(bytes.subarray(offset, offset + pieceSize));
        offset += pieceSize;
      },
    },
    { highWaterMark: 0 },
  );
}

export async function encodeText(text: string): Promise<string> {
  const utf8 = new TextEncoder().encode(text);
  const compressed = await collect(
    streamOf(utf8, utf8.length || 1).pipeThrough(new CompressionStream('deflate-raw')),
    Number.POSITIVE_INFINITY,
  );
  return bytesToBase64Url(compressed as Uint8Array);
}

/** Payload -> JSON text, or a message in words saying what is wrong with the link. */
export async function decodeText(payload: string): Promise<DecodeResult> {
  if (payload.length === 0) return failure('link.empty');
  if (payload.length > MAX_PAYLOAD_CHARS)
    return failure('link.tooLong', { length: payload.length, max: MAX_PAYLOAD_CHARS });
  const bytes = base64UrlToBytes(payload);
  if (!bytes) return failure('link.notBase64');
  let inflated: Uint8Array | 'too large';
  try {
    inflated = await collect(streamOf(bytes).pipeThrough(new DecompressionStream('deflate-raw')), MAX_INFLATED_BYTES);
  } catch {
    return failure('link.notDeflate');
  }
  if (inflated === 'too large') return failure('link.tooBig', { megabytes: MAX_INFLATED_BYTES / 1024 / 1024 });
  try {
    return { ok: true, text: new TextDecoder('utf-8', { fatal: true }).decode(inflated) };
  } catch {
    return failure('link.notUtf8');
  }
}

/** The payload of a location hash such as `#scene=...`, if it has one. */
export function scenePayloadOfHash(hash: string): string | undefined {
  if (!hash.startsWith('#')) return undefined;
  for (const part of hash.slice(1).split('&')) {
    if (part.startsWith('scene=')) return part.slice('scene='.length);
  }
  return undefined;
}
