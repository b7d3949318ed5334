// Text that stays in the current language: an element made with `localized` (or given
// data-i18n attributes in index.html) has its text and attributes looked up again at every
// change of language, so panels built once need not be rebuilt.

import { isMessageKey, type MessageArgs, type MessageKey, t } from './i18n';

const ATTRIBUTES = ['aria-label', 'title', 'placeholder', 'label', 'content', 'alt'] as const;
type LocalizedAttribute = (typeof ATTRIBUTES)[number];

/** The messages without placeholders: those a fixed piece of the page can show. */
export type PlainKey = { [K in MessageKey]: MessageArgs<K> extends [] ? K : never }[MessageKey];

export interface LocalizedText {
  /** The element's whole text. */
  text?: PlainKey;
  attributes?: Partial<Record<LocalizedAttribute, PlainKey>>;
}

const datasetName = (attribute: LocalizedAttribute) =>
  `i18n${attribute.replace(/(^|-)(\w)/g, (_, _d, c: string) => c.toUpperCase())}`;

function apply(element: HTMLElement | SVGElement): void {
  const text = element.dataset.i18n;
  if (text !== undefined) {
    if (!isMessageKey(text)) throw new Error(`the page names a message "${text}" that the catalogue lacks`);
    element.textContent = t(text as PlainKey);
  }
  for (const attribute of ATTRIBUTES) {
    const key = element.dataset[datasetName(attribute)];
    if (key === undefined) continue;
    if (!isMessageKey(key)) throw new Error(`the page names a message "${key}" that the catalogue lacks`);
    element.setAttribute(attribute, t(key as PlainKey));
  }
}

/** Gives `element` its text and attributes from the catalogue, now and after each change of language. */
export function localized<E extends HTMLElement | SVGElement>(element: E, text: LocalizedText): E {
  if (text.text) element.dataset.i18n = text.text;
  for (const [attribute, key] of Object.entries(text.attributes ?? {}) as [LocalizedAttribute, PlainKey][])
    element.dataset[datasetName(attribute)] = key;
  apply(element);
  return element;
}

/** Looks every localized element under `root` up again (after a change of language). */
export function localizeAll(root: ParentNode): void {
  const selector = ['[data-i18n]', ...ATTRIBUTES.map((a) => `[data-i18n-${a}]`)].join(',');
  for (const element of root.querySelectorAll<HTMLElement | SVGElement>(selector)) apply(element);
}

/** Words made at run time (a message with its numbers): a function, so they can be said again in another language. */
export type LiveText = () => string;
const liveTexts = new Map<Element, LiveText>();

/**
 * Shows `text` in `element` and says it again after each change of language, until the
 * element is given other text this way. For the page's few long-lived messages: the alert,
 * the title, the status line.
 */
export function showLiveText(element: Element, text: LiveText): void {
  liveTexts.set(element, text);
  element.textContent = text();
}

/** Says every live text again (after a change of language). */
export function retellLiveTexts(): void {
  for (const [element, text] of liveTexts) element.textContent = text();
}
