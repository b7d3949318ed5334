// The march methods as the interface names them (src/scene/types.ts says what each does).
import type { MarchMethod } from '../model/types';

export const MARCH_METHOD_NAMES: Record<MarchMethod, string> = {
  sphere: 'Sphere tracing (the paper)',
  auto: 'Auto-relaxed steps',
  cone: 'Cone pre-pass',
  coneAuto: 'Cone pre-pass + auto-relaxed steps',
};
