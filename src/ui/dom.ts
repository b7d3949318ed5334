import { localized, type PlainKey } from '../i18n/dom';

/** Creates an element with attributes and children; text always goes in as text, never HTML. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attributes: Record<string, string | boolean | undefined> = {},
  ...children: (Node | string)[]
): HTMLElementTagNameMap[K] {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === true) element.setAttribute(name, '');
    else if (typeof value === 'string') element.setAttribute(name, value);
  }
  element.append(...children);
  return element;
}

let nextId = 0;
export function uniqueId(prefix: string): string {
  return `${prefix}-${++nextId}`;
}

/** An element whose whole text is the catalogue's `key`, kept in the page's language. */
export const textOf = <K extends 'span' | 'legend' | 'option' | 'button'>(
  tag: K,
  key: PlainKey,
  attributes: Record<string, string | boolean> = {},
): HTMLElementTagNameMap[K] => localized(h(tag, attributes), { text: key });
