// The catalogue: every node type a scene can hold, looked up by its name.

import type { NodeType } from '../model/types';
import { COMBINERS } from './combiners';
import { MODIFIERS } from './modifiers';
import { MORE_PRIMITIVES } from './more-primitives';
import { PRIMITIVES } from './primitives';
import type { CatalogueEntry, EntryGroup } from './types';

/** The groups as the node picker and docs/catalogue.md title them, in that order. */
export const GROUP_TITLES: Record<EntryGroup, string> = {
  primitive: 'Primitives',
  fractal: 'Fractals and terrain',
  transform: 'Transforms',
  modifier: 'Modifiers and deformations',
  repeat: 'Repetition',
  combine: 'Combinations',
};

const ENTRIES = [...PRIMITIVES, ...MORE_PRIMITIVES, ...MODIFIERS, ...COMBINERS];

// The node types are the catalogue's: NodeType is the union of the entries' `type`s.
declare module '../model/types' {
  interface NodeTypeRegistry extends Record<(typeof ENTRIES)[number]['type'], true> {}
}

/** An entry, with its type known to be a node type. */
export type NodeEntry = CatalogueEntry & { readonly type: NodeType };

export const CATALOGUE: readonly CatalogueEntry[] = ENTRIES;

const byType = new Map<string, NodeEntry>(ENTRIES.map((entry) => [entry.type, entry]));

export function catalogueEntry(type: string): NodeEntry | undefined {
  return byType.get(type);
}

/** Node types with more than one entry: none, or the later would be unreachable. */
export function duplicateTypes(): string[] {
  const types = CATALOGUE.map((entry) => entry.type);
  return types.filter((type, i) => types.indexOf(type) !== i);
}

/** Children an entry takes: primitives none, modifiers exactly one, combiners minChildren or more. */
export function childRange(entry: CatalogueEntry): { min: number; max: number } {
  if (entry.kind === 'primitive') return { min: 0, max: 0 };
  if (entry.kind === 'modifier') return { min: 1, max: 1 };
  return { min: entry.minChildren, max: Infinity };
}
