// Scene documents the tests build: one small scene for each catalogue entry.

import { CATALOGUE } from '../../src/catalogue/entries';
import type { CatalogueEntry } from '../../src/catalogue/types';

const camera = { position: [0, 1.5, -4], target: [0, 0, 0], up: [0, 1, 0], focal: 1 };

function childrenFor(entry: CatalogueEntry): unknown[] {
  if (entry.kind === 'primitive') return [];
  const sphere = { type: 'sphere', radius: 0.7, color: [0.9, 0.4, 0.2] };
  if (entry.kind === 'modifier') return [{ type: 'box', halfSize: [0.5, 0.4, 0.3], color: [0.2, 0.6, 0.9] }];
  return [
    sphere,
    {
      type: 'translate',
      offset: [0.5, 0.3, -0.3],
      children: [{ type: 'box', halfSize: [0.4, 0.4, 0.4], color: [0.2, 0.8, 0.4] }],
    },
  ];
}

/** A document showing the entry with its default parameters (fractals framed to be seen). */
export function sceneForEntry(entry: CatalogueEntry, mode = 'phong'): Record<string, unknown> {
  const root: Record<string, unknown> = { type: entry.type };
  if (entry.kind !== 'primitive') root.children = childrenFor(entry);
  return {
    version: 1,
    title: `catalogue: ${entry.type}`,
    camera: entry.type === 'terrain' ? { position: [0, 2.5, -4], target: [0, 0, 2], up: [0, 1, 0], focal: 1 } : camera,
    march: { iterations: 128, threshold: 0.001, zfar: 40, relaxation: 1 },
    render: { mode, background: [0.1, 0.1, 0.2], light: [0.6, 0.8, -0.4] },
    root,
  };
}

export const ENTRY_SCENES = CATALOGUE.map((entry) => ({ type: entry.type, document: sceneForEntry(entry) }));
