// The lesson presets, each with the catalogue key of its sentence (what goes wrong, and why):
// `lesson.<preset id>` in src/i18n.
import { en } from '../i18n/catalogues';
import type { MessageKey } from '../i18n/i18n';

const PREFIX = 'lesson.';

export const LESSONS: Readonly<Record<string, MessageKey>> = Object.fromEntries(
  (Object.keys(en) as MessageKey[])
    .filter((key) => key.startsWith(PREFIX))
    .map((key) => [key.slice(PREFIX.length), key]),
);
