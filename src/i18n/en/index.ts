// The English catalogue, the source of every message: its keys are the catalogue's keys, and
// its texts are what the pseudo-locale wraps. Each area of the page has a file of its own.
import { classroom } from './classroom';
import { editor } from './editor';
import { lessons } from './lessons';
import { nodeParams } from './node-params';
import { nodes } from './nodes';
import { page } from './page';
import { parser } from './parser';
import { status } from './status';

/** The areas, for the test that no two of them share a key (a later one would hide it). */
export const EN_AREAS = { page, editor, classroom, status, parser, lessons, nodes, nodeParams } as const;

export const en = {
  ...page,
  ...editor,
  ...classroom,
  ...status,
  ...parser,
  ...lessons,
  ...nodes,
  ...nodeParams,
} as const;
