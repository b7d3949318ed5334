// A ZIP of stored (uncompressed) files, for the video export's fallback: PNG frames where the
// browser cannot encode video. Written here rather than taken from a library (fflate, JSZip):
// PNGs are already deflated, so a ZIP that only stores them is as small as a compressed one,
// and storing needs nothing but the headers and a CRC-32 (about 60 lines, unit-tested).
// Archives stay under 4 GiB and 65 535 files (no ZIP64): the panel's largest video is far below.

const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

/** CRC-32 (ISO 3309, the one ZIP and PNG use). */
export function crc32(bytes: Uint8Array): number {
  let crc = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) crc = CRC_TABLE[(crc ^ bytes[i]!) & 0xff]! ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}

export interface ZipEntry {
  /** ASCII names only: the archive does not set the UTF-8 flag. */
  name: string;
  bytes: Uint8Array;
}

/** 1980-01-01 00:00 in MS-DOS form: the entries' date, so the same frames give the same archive. */
const DOS_TIME = 0;
const DOS_DATE = (0 << 9) | (1 << 5) | 1;

/** What a ZIP without ZIP64 holds at most: its sizes and offsets are 32-bit, its count of files 16-bit. */
export const ZIP_LIMIT_BYTES = 0xffffffff;
export const ZIP_LIMIT_FILES = 0xffff;

/** The archive: each entry's local header and bytes, then the central directory and its end record. */
export function storedZip(entries: readonly ZipEntry[]): Uint8Array<ArrayBuffer> {
  if (entries.length > ZIP_LIMIT_FILES) throw new RangeError('too many files for a ZIP without ZIP64');
  const names = entries.map((entry) => new TextEncoder().encode(entry.name));
  const local = entries.reduce((sum, entry, i) => sum + 30 + names[i]!.length + entry.bytes.length, 0);
  const central = names.reduce((sum, name) => sum + 46 + name.length, 0);
  if (local + central + 22 > ZIP_LIMIT_BYTES) throw new RangeError('archive too large for a ZIP without ZIP64');
  const out = new Uint8Array(local + central + 22);
  const view = new DataView(out.buffer);
  let at = 0;
  const u16 = (value: number): void => {
    view.setUint16(at, value, true);
    at += 2;
  };
  const u32 = (value: number): void => {
    view.setUint32(at, value, true);
    at += 4;
  };
  const offsets: number[] = [];
  const crcs = entries.map((entry) => crc32(entry.bytes));
  entries.forEach((entry, i) => {
    offsets.push(at);
    u32(0x04034b50);
    [20, 0, 0, DOS_TIME, DOS_DATE].forEach(u16); // version needed, flags, method: stored, time, date
    [crcs[i]!, entry.bytes.length, entry.bytes.length].forEach(u32);
    [names[i]!.length, 0].forEach(u16);
    out.set(names[i]!, at);
    at += names[i]!.length;
    out.set(entry.bytes, at);
    at += entry.bytes.length;
  });
  const directory = at;
  entries.forEach((entry, i) => {
    u32(0x02014b50);
    [20, 20, 0, 0, DOS_TIME, DOS_DATE].forEach(u16); // made by, needed, flags, method, time, date
    [crcs[i]!, entry.bytes.length, entry.bytes.length].forEach(u32);
    [names[i]!.length, 0, 0, 0, 0].forEach(u16); // name, extra, comment, disk, internal attributes
    [0, offsets[i]!].forEach(u32); // external attributes, local header
    out.set(names[i]!, at);
    at += names[i]!.length;
  });
  u32(0x06054b50);
  [0, 0, entries.length, entries.length].forEach(u16);
  [at - directory, directory].forEach(u32);
  u16(0);
  return out;
}
