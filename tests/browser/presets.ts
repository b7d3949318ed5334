// The gallery's preset files, read from disk for the browser tests and the screenshot script
// (src/presets/index.ts reads the same files through Vite).
import { readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const PRESET_DIR = join(dirname(fileURLToPath(import.meta.url)), '../../src/presets');

export const PRESET_FILES: { id: string; document: { title: string } & Record<string, unknown> }[] = readdirSync(
  PRESET_DIR,
)
  .filter((file) => file.endsWith('.json'))
  .map((file) => ({
    id: file.replace(/\.json$/, ''),
    document: JSON.parse(readFileSync(join(PRESET_DIR, file), 'utf8')),
  }))
  .sort((a, b) => a.id.localeCompare(b.id, 'en', { numeric: true }));
