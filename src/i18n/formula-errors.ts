// A formula's error in the page's language: the formula language (src/formula/) keeps its
// errors as codes and facts, and each language has a table of words for them.

import { ENGLISH, type FormulaError, formatFormulaError } from '../formula/messages';
import { locale, PSEUDO_CLOSE, PSEUDO_OPEN } from './i18n';
import { RUSSIAN_FORMULA } from './ru/formula';

export function formulaErrorText(error: FormulaError): string {
  const current = locale();
  if (current === 'pseudo') return `${PSEUDO_OPEN}${formatFormulaError(error, ENGLISH)}${PSEUDO_CLOSE}`;
  return formatFormulaError(error, current === 'ru' ? RUSSIAN_FORMULA : ENGLISH);
}
