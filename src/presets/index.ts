// The gallery: scene documents stored as files beside this one. A file's name says its group
// (fig…: the paper's figures, ops…: one per operator family, lesson…: the classroom's lessons,
// lesson6-derive…: a distance worked out from the paper and typed as a formula).

const files = import.meta.glob('./*.json', { eager: true, import: 'default' }) as Record<string, { title?: string }>;

export interface Preset {
  id: string;
  title: string;
  group: string;
  document: unknown;
}

const GROUPS: [prefix: string, name: string][] = [
  ['fig', 'The paper’s figures'],
  ['ops', 'Operators'],
  // Before `lesson`, since the first prefix that matches names the group.
  ['lesson6-derive', 'Lessons: write the distance yourself'],
  ['lesson', 'Lessons: when marching fails'],
];

export const PRESETS: readonly Preset[] = Object.entries(files)
  .map(([file, document]) => {
    const id = file.replace('./', '').replace(/\.json$/, '');
    const group = GROUPS.find(([prefix]) => id.startsWith(prefix))?.[1] ?? 'More';
    return { id, title: document.title ?? id, group, document };
  })
  .sort((a, b) => a.id.localeCompare(b.id, 'en', { numeric: true }));

export function presetById(id: string): Preset | undefined {
  return PRESETS.find((preset) => preset.id === id);
}
