// The march methods as the interface names them (src/scene/types.ts says what each does).
import { t } from '../i18n/i18n';
import type { MarchMethod } from '../model/types';

const METHOD_KEYS = {
  sphere: 'method.sphere',
  auto: 'method.auto',
  cone: 'method.cone',
  coneAuto: 'method.coneAuto',
} as const satisfies Record<MarchMethod, string>;

export function marchMethodName(method: MarchMethod): string {
  return t(METHOD_KEYS[method]);
}
