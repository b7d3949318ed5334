// The Russian catalogue, in the paper's terms (../shared/glossary-ru.md): each area is typed
// against its English one, so that a missing or an extra key does not compile.
import { classroom } from './classroom';
import { editor } from './editor';
import { lessons } from './lessons';
import { nodeParams } from './node-params';
import { nodes } from './nodes';
import { page } from './page';
import { parser } from './parser';
import { status } from './status';

export const ru = {
  ...page,
  ...editor,
  ...classroom,
  ...status,
  ...parser,
  ...lessons,
  ...nodes,
  ...nodeParams,
} as const;
