import { deflateRawSync, inflateRawSync } from 'node:zlib';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bytesToBase64Url,
  decodeText,
  encodeText,
  MAX_INFLATED_BYTES,
  MAX_PAYLOAD_CHARS,
  scenePayloadOfHash,
} from '../../src/link/link';
import { sceneFromPayload, sceneToPayload } from '../../src/link/scene-link';
import type { Scene } from '../../src/model/types';
import { sceneToDocument } from '../../src/scene/document';
import { parseScene } from '../../src/scene/parse';
import { sceneArbitrary } from './arbitrary';

const nodePayload = (text: string) => deflateRawSync(Buffer.from(text, 'utf8')).toString('base64url');

/**
 * What a payload must decode to, found with Node's zlib and a strict UTF-8 decoder instead of
 * the app's streams: the scene, or a phrase of the message of the first stage that refuses it.
 */
function expectedOutcome(payload: string): { ok: true; scene: Scene } | { ok: false; message: string } {
  if (payload === '') return { ok: false, message: 'nothing follows "#scene="' };
  // The contract's alphabet, padding tolerated; one character past a multiple of four holds no byte.
  const unpadded = payload.replace(/={1,2}$/, '');
  if (!/^[A-Za-z0-9_-]*$/.test(unpadded) || unpadded.length % 4 === 1)
    return { ok: false, message: 'not valid base64url' };
  let inflated: Buffer;
  try {
    inflated = inflateRawSync(Buffer.from(unpadded, 'base64url'));
  } catch {
    return { ok: false, message: 'cannot be decompressed' };
  }
  let text: string;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(inflated);
  } catch {
    return { ok: false, message: 'not UTF-8' };
  }
  let document: unknown;
  try {
    document = JSON.parse(text);
  } catch {
    return { ok: false, message: 'not valid JSON' };
  }
  const parsed = parseScene(document as Parameters<typeof parseScene>[0]);
  return parsed.ok ? parsed : { ok: false, message: "The link's scene cannot be opened" };
}

describe('share links', () => {
  it('use the contract’s format: base64url without padding of deflate-raw of the UTF-8 JSON', async () => {
    const text = JSON.stringify({ version: 1, title: 'Grüße ✓', root: { type: 'sphere' } });
    const payload = await encodeText(text);
    expect(payload).toMatch(/^[A-Za-z0-9_-]+$/);
    expect(inflateRawSync(Buffer.from(payload, 'base64url')).toString('utf8')).toBe(text);
    expect(await decodeText(nodePayload(text))).toEqual({ ok: true, text });
  });

  it('round-trip 1,000 random valid scenes to equal documents', async () => {
    await fc.assert(
      fc.asyncProperty(sceneArbitrary, async (document) => {
        const parsed = parseScene(document);
        if (!parsed.ok) throw new Error(`the generator made an invalid scene: ${JSON.stringify(parsed.errors)}`);
        const back = await sceneFromPayload(await sceneToPayload(parsed.scene));
        if (!back.ok) throw new Error(back.message);
        expect(sceneToDocument(back.scene)).toEqual(sceneToDocument(parsed.scene));
      }),
      { numRuns: 1000 },
    );
  }, 120_000);

  it('decode 10,000 random payloads to what Node’s own decoders make of them, never a throw, each within 50 ms', async () => {
    const payloads = fc.oneof(
      sceneArbitrary.map((document) => nodePayload(JSON.stringify(document))),
      fc.string({ maxLength: 200 }),
      fc.string({
        unit: fc.constantFrom(...'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_'),
        maxLength: 300,
      }),
      fc.uint8Array({ maxLength: 300 }).map((bytes) => bytesToBase64Url(bytes)),
      fc.uint8Array({ maxLength: 300 }).map((bytes) => deflateRawSync(bytes).toString('base64url')),
      fc.string({ maxLength: 300 }).map(nodePayload),
      fc.json({ maxDepth: 4 }).map(nodePayload),
    );
    // The processor time this process spent on the call: what the decoder costs, whatever
    // else the machine is busy with.
    const timed = async (payload: string) => {
      const started = process.cpuUsage();
      const result = await sceneFromPayload(payload);
      const spent = process.cpuUsage(started);
      return { result, ms: (spent.user + spent.system) / 1000 };
    };
    let slowest = 0;
    await fc.assert(
      fc.asyncProperty(payloads, async (payload) => {
        let { result, ms } = await timed(payload);
        // A garbage collection can land in any one call: a payload counts as slow only if it
        // is slow a second time too.
        if (ms >= 50) ms = (await timed(payload)).ms;
        slowest = Math.max(slowest, ms);
        const expected = expectedOutcome(payload);
        if (expected.ok) {
          expect(result.ok, result.ok ? '' : result.message).toBe(true);
          if (result.ok) expect(sceneToDocument(result.scene)).toEqual(sceneToDocument(expected.scene));
        } else {
          expect(result).toEqual({ ok: false, message: expect.stringContaining(expected.message) });
        }
      }),
      { numRuns: 10_000 },
    );
    expect(slowest).toBeLessThan(50);
  }, 120_000);

  it.each([
    ['empty', '', 'nothing follows "#scene="'],
    ['bad base64', 'abc$%^', 'not valid base64url'],
    ['impossible base64 length', 'abcde', 'not valid base64url'],
    ['bad deflate', bytesToBase64Url(new Uint8Array([0xff, 0xff, 0xff, 0xff])), 'cannot be decompressed'],
    [
      'truncated',
      nodePayload(JSON.stringify({ version: 1, root: { type: 'sphere', radius: 1 } })).slice(0, 12),
      'cannot be decompressed',
    ],
    ['not UTF-8', deflateRawSync(Buffer.from([0x7b, 0xff, 0xfe, 0x7d])).toString('base64url'), 'not UTF-8'],
    ['not JSON', nodePayload('{"version": 1, root'), 'not valid JSON'],
    [
      'invalid scene',
      nodePayload('{"version": 1, "root": {"type": "sphere", "radius": "big"}}'),
      'root.radius: expected a number in 0…1000, got "big"',
    ],
  ])('refuse a payload that is %s, in words', async (_kind, payload, message) => {
    const result = await sceneFromPayload(payload);
    expect(result.ok).toBe(false);
    if (!result.ok) expect(result.message).toContain(message);
  });

  it('refuse an oversized payload before decoding it', async () => {
    const result = await decodeText('A'.repeat(MAX_PAYLOAD_CHARS + 1));
    expect(result).toEqual({ ok: false, message: expect.stringContaining('too long') });
  });

  it('stop inflating a zip bomb past the cap, quickly', async () => {
    const bomb = deflateRawSync(Buffer.alloc(40 * 1024 * 1024, 0x20), { level: 9 }).toString('base64url');
    expect(bomb.length).toBeLessThan(MAX_PAYLOAD_CHARS);
    const started = performance.now();
    const result = await decodeText(bomb);
    expect(performance.now() - started).toBeLessThan(1000);
    expect(result).toEqual({
      ok: false,
      message: expect.stringContaining(`more than ${MAX_INFLATED_BYTES / 1024 / 1024} MB`),
    });
  });

  it('find the payload in a hash, among other parameters', () => {
    expect(scenePayloadOfHash('#scene=abc')).toBe('abc');
    expect(scenePayloadOfHash('#x=1&scene=abc')).toBe('abc');
    expect(scenePayloadOfHash('#other')).toBeUndefined();
    expect(scenePayloadOfHash('')).toBeUndefined();
  });

  it('leave defaults out, so links stay short', async () => {
    const parsed = parseScene({ version: 1, root: { type: 'sphere' } });
    if (!parsed.ok) throw new Error('rejected');
    const payload = await sceneToPayload(parsed.scene);
    expect(inflateRawSync(Buffer.from(payload, 'base64url')).toString()).toBe('{"version":1,"root":{"type":"sphere"}}');
  });
});
