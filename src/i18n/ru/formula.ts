// Ошибки формулы по-русски: те же коды и факты, что у английской таблицы (src/formula/messages.ts).

import type { FormulaMessages } from '../../formula/messages';

const OPERATOR_VERBS: Record<string, string> = { '+': 'сложить', '-': 'вычесть', '*': 'умножить', '/': 'разделить' };
const didYouMean = (suggestion: string | undefined): string => (suggestion ? ` (может быть, \`${suggestion}\`?)` : '');

export const RUSSIAN_FORMULA: FormulaMessages = {
  at: (column, text) => `столбец ${column}: ${text}`,
  empty: () => 'формула пуста',
  tooLong: ({ length, max }) => `в формуле не больше ${max} символов, в этой ${length}`,
  tooManyNodes: ({ max }) => `в формуле не больше ${max} частей (чисел, имён, операций и вызовов)`,
  tooDeep: ({ max }) => `формула вкладывается не глубже ${max} уровней (скобки, вызовы, минусы)`,
  character: ({ character }) => `\`${character}\` не входит в язык формул`,
  nonAscii: ({ character, codePoint }) =>
    `\`${character}\` (${codePoint}) — не латинская буква, цифра или знак операции: наберите его в латинской раскладке`,
  comment: () => 'комментариев в формуле не бывает',
  badNumber: ({ text }) => `\`${text}\` — не число: пишите цифры, точку и, если нужно, порядок, например 0.5 или 2e-3`,
  numberTooLarge: ({ text, max }) => `\`${text}\` слишком велико: числа в формуле не больше ${max}`,
  expectedValue: ({ found }) => `ожидалось число, имя или \`(\`, получено ${found}`,
  expectedClose: ({ open, found }) => `ожидалась \`)\`, закрывающая \`(\` из столбца ${open}, получено ${found}`,
  expectedComma: ({ callee, found }) => `ожидалась \`,\` или \`)\` в аргументах \`${callee}\`, получено ${found}`,
  trailing: ({ found }) => `формула здесь закончена, но дальше идёт ${found}`,
  statement: ({ word }) => `\`${word}\`: формула — одно выражение; операторы, объявления и циклы в неё не входят`,
  unknownName: ({ name, suggestion }) =>
    `неизвестное имя \`${name}\`${didYouMean(suggestion)}; формула знает p, a, b, c и d`,
  unknownFunction: ({ name, suggestion }) => `неизвестная функция \`${name}\`${didYouMean(suggestion)}`,
  notCallable: ({ name }) => `\`${name}\` — значение, а не функция`,
  notAValue: ({ name }) => `\`${name}\` — функция: вызовите её, например ${name}(...)`,
  noTime: () => '`time` пока недоступно: в marchlab нет анимации',
  noVec4: ({ name }) => `\`${name}\`: в формуле есть только float, vec2 и vec3`,
  swizzleLetters: ({ text }) => `\`${text}\`: компоненты называются x, y и z`,
  swizzleTooLong: ({ text }) => `\`${text}\`: в формуле векторы не длиннее 3 компонент`,
  noComponent: ({ text, owner, type, component }) =>
    owner
      ? `\`${text}\`: у ${owner} нет компоненты ${component}`
      : `\`${text}\`: у ${type} нет компоненты ${component}`,
  floatHasNoComponents: ({ text, owner }) =>
    `\`${text}\`: ${owner || 'это значение'} — число float, у него нет компонент`,
  operands: ({ operator, left, right }) =>
    `\`${operator}\` не может ${OPERATOR_VERBS[operator]} ${left} и ${right}: обе стороны должны быть одного типа, или одна — float`,
  arguments: ({ name, given, usage }) => `\`${name}\` не принимает (${given}): она принимает ${usage}`,
  result: ({ wanted, got, role }) =>
    role === 'distance'
      ? `формула даёт ${got}, а расстояние — это ${wanted}`
      : `формула даёт ${got}, а точка — это ${wanted}`,
};
