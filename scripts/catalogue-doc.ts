// docs/catalogue.md, written from the catalogue itself (tests/unit/docs.test.ts keeps it current).
import { CATALOGUE, childRange, GROUP_TITLES } from '../src/catalogue/entries';
import type { CatalogueEntry, ParamSpec } from '../src/catalogue/types';

function describeParam(spec: ParamSpec): string {
  const fmt = (v: unknown) => JSON.stringify(v).replace(/,/g, ', ');
  switch (spec.kind) {
    case 'float':
      return `\`${spec.name}\` number, ${spec.min}…${spec.max}, default ${spec.default}${spec.log ? ' (log slider)' : ''}`;
    case 'int':
      return `\`${spec.name}\` integer, ${spec.min}…${spec.max}, default ${spec.default}`;
    case 'vec3':
      return `\`${spec.name}\` [x, y, z], each ${spec.integer ? 'a whole number ' : ''}${spec.min}…${spec.max}${spec.direction ? ', not zero' : ''}, default ${fmt(spec.default)}`;
    case 'color':
      return `\`${spec.name}\` linear RGB, each 0…1, default ${fmt(spec.default)}`;
    case 'enum':
      return `\`${spec.name}\` one of ${spec.options.map((o) => `"${o}"`).join(', ')}, default "${spec.default}"`;
  }
}

function children(entry: CatalogueEntry): string {
  const range = childRange(entry);
  if (range.max === 0) return 'none';
  if (range.max === range.min) return `exactly ${range.min}`;
  return `${range.min} or more`;
}

export function catalogueDoc(): string {
  const lines = [
    '# The catalogue',
    '',
    'Every primitive and operator a scene may use, with its parameters: name, range and default.',
    'This page is written from `src/catalogue/` by `UPDATE_DOCS=1 npx vitest run tests/unit/docs.test.ts`;',
    'the tests fail when it falls behind.',
    '',
    '"Exact" distances are true Euclidean distances; a "bound" never overestimates but may',
    'underestimate, so marching it takes more steps (a relaxation below 1 can help deformations).',
    '',
  ];
  for (const group of Object.keys(GROUP_TITLES) as CatalogueEntry['group'][]) {
    const entries = CATALOGUE.filter((e) => e.group === group);
    if (!entries.length) continue;
    lines.push(`## ${GROUP_TITLES[group]} (${entries.length})`, '');
    lines.push('| type | what | distance | children | parameters |', '| --- | --- | --- | --- | --- |');
    for (const entry of entries) {
      const exactness = entry.kind === 'combine' ? '—' : entry.exact ? 'exact' : 'bound';
      const params = entry.params.map(describeParam).join('<br>') || '—';
      lines.push(`| \`${entry.type}\` | ${entry.summary} | ${exactness} | ${children(entry)} | ${params} |`);
    }
    lines.push('');
  }
  return lines.join('\n');
}
