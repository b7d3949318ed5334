// The catalogue's words in the current language: a node type's name and summary, and its
// parameters' names and meanings (see en/nodes.ts and en/node-params.ts for the keys).

import type { PlainKey } from './dom';
import { isMessageKey, t } from './i18n';

function lookUp(...keys: string[]): string | undefined {
  const key = keys.find(isMessageKey);
  // Every key of these families is a message without placeholders.
  return key === undefined ? undefined : t(key as PlainKey);
}

/** The type's name as the page shows it (in English, the type itself). */
export function nodeName(type: string): string {
  return lookUp(`name.${type}`) ?? type;
}

export function nodeSummary(type: string): string {
  return lookUp(`summary.${type}`) ?? '';
}

export function paramName(name: string): string {
  return lookUp(`param.${name}`) ?? name;
}

/** What the parameter means for this type: its own sentence, or the one every type shares. */
export function paramDoc(type: string, name: string): string {
  return lookUp(`doc.${type}.${name}`, `doc.${name}`) ?? '';
}

/** A catalogue group's title, as the node picker and docs/catalogue.md show it. */
export function groupTitle(group: string): string {
  return lookUp(`group.${group}`) ?? group;
}
