// The catalogue: every node type a scene can hold, looked up by its name.

import { NODE_TYPES } from '../model/types';
import { COMBINERS } from './combiners';
import { MODIFIERS } from './modifiers';
import { MORE_PRIMITIVES } from './more-primitives';
import { PRIMITIVES } from './primitives';
import type { CatalogueEntry } from './types';

export const CATALOGUE: readonly CatalogueEntry[] = [...PRIMITIVES, ...MORE_PRIMITIVES, ...MODIFIERS, ...COMBINERS];

const byType = new Map<string, CatalogueEntry>(CATALOGUE.map((entry) => [entry.type, entry]));

export function catalogueEntry(type: string): CatalogueEntry | undefined {
  return byType.get(type);
}

/** Node types without an entry, or with two: none, or the catalogue and NODE_TYPES disagree. */
export function catalogueMismatches(): string[] {
  const counts = new Map<string, number>(NODE_TYPES.map((type) => [type, 0]));
  for (const entry of CATALOGUE) counts.set(entry.type, (counts.get(entry.type) ?? 0) + 1);
  return [...counts].filter(([, count]) => count !== 1).map(([type, count]) => `${type}: ${count} entries`);
}

/** Children an entry takes: primitives none, modifiers exactly one, combiners minChildren or more. */
export function childRange(entry: CatalogueEntry): { min: number; max: number } {
  if (entry.kind === 'primitive') return { min: 0, max: 0 };
  if (entry.kind === 'modifier') return { min: 1, max: 1 };
  return { min: entry.minChildren, max: Infinity };
}
