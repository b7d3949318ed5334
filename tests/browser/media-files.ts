// Readers for the video export's files, written for the tests and sharing no code with the app:
// an EBML walker for WebM (the track's codec and size, every block's time) and a ZIP reader
// (central directory, local headers, CRC-32 by Node's zlib).

import { crc32, inflateRawSync } from 'node:zlib';

const ID = {
  segment: 0x18538067,
  info: 0x1549a966,
  timestampScale: 0x2ad7b1,
  tracks: 0x1654ae6b,
  trackEntry: 0xae,
  codecId: 0x86,
  video: 0xe0,
  pixelWidth: 0xb0,
  pixelHeight: 0xba,
  cluster: 0x1f43b675,
  clusterTimestamp: 0xe7,
  simpleBlock: 0xa3,
  blockGroup: 0xa0,
  block: 0xa1,
} as const;

/** Elements whose children the walker reads; every other element is skipped over, or read as a value. */
const MASTERS = new Set<number>([ID.segment, ID.info, ID.tracks, ID.trackEntry, ID.video, ID.cluster, ID.blockGroup]);

interface Vint {
  value: number;
  length: number;
  /** All value bits set: the size is unknown (a live stream's Segment or Cluster). */
  unknown: boolean;
}

function readVint(bytes: Uint8Array, at: number, keepMarker: boolean): Vint {
  const first = bytes[at]!;
  let length = 1;
  while (length <= 8 && !(first & (0x80 >> (length - 1)))) length++;
  if (length > 8) throw new Error(`bad EBML number at ${at}`);
  let value = keepMarker ? first : first & (0xff >> length);
  let allOnes = (first & (0xff >> length)) === 0xff >> length;
  for (let i = 1; i < length; i++) {
    value = value * 256 + bytes[at + i]!;
    if (bytes[at + i] !== 0xff) allOnes = false;
  }
  return { value, length, unknown: allOnes };
}

const uint = (bytes: Uint8Array, from: number, to: number): number => {
  let value = 0;
  for (let i = from; i < to; i++) value = value * 256 + bytes[i]!;
  return value;
};

export interface WebmTrack {
  codec: string;
  width: number;
  height: number;
}

export interface WebmFile {
  tracks: WebmTrack[];
  /** Nanoseconds per timestamp unit (1 000 000 by default: milliseconds). */
  timestampScale: number;
  /** Every frame's (block's) time in seconds, in file order. */
  frameTimes: number[];
}

/** Walks the file's EBML tree: the tracks, and the blocks of every cluster with their times. */
export function parseWebm(bytes: Uint8Array): WebmFile {
  const file: WebmFile = { tracks: [], timestampScale: 1_000_000, frameTimes: [] };
  if (uint(bytes, 0, 4) !== 0x1a45dfa3) throw new Error('not an EBML file');
  let track: WebmTrack | undefined;
  let clusterTime = 0;
  const walk = (from: number, to: number, parent: number): void => {
    let at = from;
    while (at < to) {
      const id = readVint(bytes, at, true);
      const size = readVint(bytes, at + id.length, false);
      const start = at + id.length + size.length;
      // An unknown size runs to the end of its parent (mediabunny's live mode; not expected here).
      const end = size.unknown ? to : Math.min(start + size.value, to);
      if (id.value === ID.cluster && parent === ID.cluster) return; // the next cluster of an unknown-size one
      if (id.value === ID.trackEntry) {
        track = { codec: '', width: 0, height: 0 };
        file.tracks.push(track);
      }
      if (MASTERS.has(id.value)) walk(start, end, id.value);
      else if (id.value === ID.timestampScale) file.timestampScale = uint(bytes, start, end);
      else if (id.value === ID.codecId && track) track.codec = new TextDecoder().decode(bytes.subarray(start, end));
      else if (id.value === ID.pixelWidth && track) track.width = uint(bytes, start, end);
      else if (id.value === ID.pixelHeight && track) track.height = uint(bytes, start, end);
      else if (id.value === ID.clusterTimestamp) clusterTime = uint(bytes, start, end);
      else if (id.value === ID.simpleBlock || id.value === ID.block) {
        const trackNumber = readVint(bytes, start, false);
        const relative = new DataView(bytes.buffer, bytes.byteOffset + start + trackNumber.length, 2).getInt16(0);
        file.frameTimes.push(((clusterTime + relative) * file.timestampScale) / 1e9);
      }
      at = end;
    }
  };
  walk(0, bytes.length, 0);
  return file;
}

export interface ZipFileEntry {
  name: string;
  bytes: Buffer;
}

/** Reads a ZIP through its central directory; each entry stored or deflated, its CRC-32 checked. */
export function readZip(bytes: Buffer): ZipFileEntry[] {
  let end = bytes.length - 22;
  while (end >= 0 && bytes.readUInt32LE(end) !== 0x06054b50) end--;
  if (end < 0) throw new Error('no end of central directory');
  const count = bytes.readUInt16LE(end + 10);
  let at = bytes.readUInt32LE(end + 16);
  const entries: ZipFileEntry[] = [];
  for (let i = 0; i < count; i++) {
    if (bytes.readUInt32LE(at) !== 0x02014b50) throw new Error(`bad central directory entry ${i}`);
    const method = bytes.readUInt16LE(at + 10);
    const crc = bytes.readUInt32LE(at + 16);
    const compressed = bytes.readUInt32LE(at + 20);
    const size = bytes.readUInt32LE(at + 24);
    const nameLength = bytes.readUInt16LE(at + 28);
    const skip = bytes.readUInt16LE(at + 30) + bytes.readUInt16LE(at + 32);
    const local = bytes.readUInt32LE(at + 42);
    const name = bytes.subarray(at + 46, at + 46 + nameLength).toString('utf8');
    at += 46 + nameLength + skip;
    if (bytes.readUInt32LE(local) !== 0x04034b50) throw new Error(`bad local header of ${name}`);
    const dataStart = local + 30 + bytes.readUInt16LE(local + 26) + bytes.readUInt16LE(local + 28);
    const raw = bytes.subarray(dataStart, dataStart + compressed);
    const data = method === 0 ? Buffer.from(raw) : method === 8 ? inflateRawSync(raw) : undefined;
    if (!data) throw new Error(`${name}: compression method ${method}`);
    if (data.length !== size) throw new Error(`${name}: ${data.length} bytes, the directory says ${size}`);
    if (crc32(data) !== crc) throw new Error(`${name}: CRC-32 does not match`);
    entries.push({ name, bytes: data });
  }
  return entries;
}

export interface Mp4Track {
  /** The sample entry's type: `avc1` for H.264. */
  codec: string;
  width: number;
  height: number;
  timescale: number;
  /** Every sample's duration in the track's timescale, from the time-to-sample table. */
  durations: number[];
}

const MP4_CONTAINERS = new Set(['moov', 'trak', 'mdia', 'minf', 'stbl']);

/** Walks an MP4's boxes: each track's sample entry, size, timescale and sample durations. */
export function parseMp4(bytes: Buffer): Mp4Track[] {
  const tracks: Mp4Track[] = [];
  let track: Mp4Track | undefined;
  const walk = (from: number, to: number): void => {
    let at = from;
    while (at + 8 <= to) {
      let size = bytes.readUInt32BE(at);
      const type = bytes.toString('latin1', at + 4, at + 8);
      let header = 8;
      if (size === 1) {
        size = Number(bytes.readBigUInt64BE(at + 8));
        header = 16;
      } else if (size === 0) size = to - at;
      const body = at + header;
      if (type === 'trak') {
        track = { codec: '', width: 0, height: 0, timescale: 0, durations: [] };
        tracks.push(track);
      }
      if (MP4_CONTAINERS.has(type)) walk(body, at + size);
      else if (type === 'mdhd' && track) track.timescale = bytes.readUInt32BE(body + (bytes[body] === 1 ? 20 : 12));
      else if (type === 'stsd' && track) {
        const entry = body + 8;
        track.codec = bytes.toString('latin1', entry + 4, entry + 8);
        track.width = bytes.readUInt16BE(entry + 32);
        track.height = bytes.readUInt16BE(entry + 34);
      } else if (type === 'stts' && track) {
        const count = bytes.readUInt32BE(body + 4);
        for (let i = 0; i < count; i++) {
          const run = bytes.readUInt32BE(body + 8 + 8 * i);
          const delta = bytes.readUInt32BE(body + 12 + 8 * i);
          for (let k = 0; k < run; k++) track.durations.push(delta);
        }
      }
      at += size;
    }
  };
  walk(0, bytes.length);
  return tracks;
}
