// The page's language: English or Russian (the paper's), and a pseudo-locale for tests that
// wraps every message in ⟦ ⟧, so that text which bypasses the catalogue stands out. `t()` looks a
// message up in the current language; a change of language tells every listener at once, and
// the page's static text is kept translated through data-i18n attributes (see ./dom.ts).

import { en, ru } from './catalogues';
import type { Message, PlaceholdersOf, PluralMessage } from './types';

export const LANGUAGES = ['en', 'ru'] as const;
export type Language = (typeof LANGUAGES)[number];
/** What `t()` reads: a language, or the test locale. */
export type Locale = Language | 'pseudo';

export type MessageKey = keyof typeof en;
type ParamsOf<K extends MessageKey> = PlaceholdersOf<(typeof en)[K]>;
/** A placeholder's value; a function is called when the message is read (text in the language of that moment). */
export type ParamValue = string | number | (() => string);
/** A message's placeholders as a record, or no argument at all for a message without any. */
export type MessageArgs<K extends MessageKey> = [ParamsOf<K>] extends [never]
  ? []
  : [params: Record<ParamsOf<K>, ParamValue>];

const CATALOGUES: Record<Language, Readonly<Record<MessageKey, Message>>> = { en, ru };
export const PSEUDO_OPEN = '⟦';
export const PSEUDO_CLOSE = '⟧';
export const LANGUAGE_STORAGE_KEY = 'marchlab.language';

let current: Locale = 'en';
const listeners = new Set<() => void>();
const pluralRules = new Map<Locale, Intl.PluralRules>();

export function locale(): Locale {
  return current;
}

export function isMessageKey(key: string): key is MessageKey {
  return Object.hasOwn(en, key);
}

function choosePlural(message: PluralMessage, count: number): string {
  const language = current === 'pseudo' ? 'en' : current;
  let rules = pluralRules.get(language);
  if (!rules) {
    rules = new Intl.PluralRules(language);
    pluralRules.set(language, rules);
  }
  const category = rules.select(count) as keyof PluralMessage;
  return message[category] ?? message.other;
}

function fill(message: Message, params: Record<string, ParamValue>): string {
  const value = (name: string): string => {
    const param = params[name];
    return typeof param === 'function' ? param() : String(param);
  };
  const text = typeof message === 'string' ? message : choosePlural(message, Number(value('count')));
  return text.replace(/\{(\w+)\}/g, (whole, name: string) => (Object.hasOwn(params, name) ? value(name) : whole));
}

/** The message `key` in the current language, its placeholders filled in. */
export function t<K extends MessageKey>(key: K, ...args: MessageArgs<K>): string {
  const params: Record<string, ParamValue> = args[0] ?? {};
  if (current === 'pseudo') return `${PSEUDO_OPEN}${fill(en[key], params)}${PSEUDO_CLOSE}`;
  return fill(CATALOGUES[current][key], params);
}

/** Calls `listener` after every change of language, until the returned function is called. */
export function onLanguageChange(listener: () => void): () => void {
  listeners.add(listener);
  return () => listeners.delete(listener);
}

export function setLocale(next: Locale): void {
  if (next === current) return;
  current = next;
  for (const listener of listeners) listener();
}

const asLanguage = (code: string | null | undefined): Language | undefined => {
  const primary = code?.toLowerCase().split('-')[0];
  return LANGUAGES.find((language) => language === primary);
};

/**
 * The language a page opens in: `?lang=` forces it (`pseudo` too, for tests), then the
 * remembered choice, then the first of the browser's languages that marchlab speaks.
 */
export function initialLocale(search: string, stored: string | null, browser: readonly string[]): Locale {
  const asked = new URLSearchParams(search).get('lang');
  if (asked === 'pseudo') return 'pseudo';
  const chosen = asLanguage(asked) ?? asLanguage(stored);
  if (chosen) return chosen;
  for (const code of browser) {
    const language = asLanguage(code);
    if (language) return language;
  }
  return 'en';
}

/** A failed result whose message is read in the language current at the time, not at the failure's. */
export function failure<K extends MessageKey>(
  key: K,
  ...args: MessageArgs<K>
): { ok: false; readonly message: string } {
  return {
    ok: false,
    get message() {
      return t(key, ...args);
    },
  };
}
