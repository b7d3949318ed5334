import { afterEach, expect, it } from 'vitest';
import { parseFormula } from '../../src/formula/parse';
import { formulaErrorText } from '../../src/i18n/formula-errors';
import { setLocale } from '../../src/i18n/i18n';
import { parseScene } from '../../src/scene/parse';
import { formatSceneError } from '../../src/scene/scene-errors';

afterEach(() => setLocale('en'));

const errorOf = (text: string) => {
  const parsed = parseFormula(text, 'distance');
  if (parsed.ok) throw new Error(`${text} parsed`);
  return parsed.error;
};

it('says a formula error in the page’s language, the column first', () => {
  const error = errorOf('lenght(p) - 1.0');
  expect(formulaErrorText(error)).toBe('column 1: unknown function `lenght` (did you mean `length`?)');
  setLocale('ru');
  expect(formulaErrorText(error)).toBe('столбец 1: неизвестная функция `lenght` (может быть, `length`?)');
  setLocale('pseudo');
  expect(formulaErrorText(error)).toMatch(/^⟦column 1: .*⟧$/);
});

it('puts a formula error of a document in the page’s language after the field’s path', () => {
  setLocale('ru');
  const parsed = parseScene({ version: 1, root: { type: 'formula', expression: 'p.w' } });
  expect(parsed.ok).toBe(false);
  if (!parsed.ok) expect(formatSceneError(parsed.errors[0]!)).toMatch(/^root\.expression: .*столбец \d+: /);
});
