// An error in words for the page: what the GPU lacks in the page's language, any other error
// as it says itself.

import { GpuLack } from '../gl/gpu-lack';
import { t } from './i18n';

export function errorText(error: unknown): string {
  if (error instanceof GpuLack) {
    switch (error.reason) {
      case 'noWebgl2':
        return t('gpu.noWebgl2');
      case 'noFloatProbe':
        return t('gpu.noFloatProbe');
      case 'floatRefused':
        return t('gpu.floatRefused');
      case 'contextLostInPass':
        return t('gpu.contextLostInPass');
      case 'samplesFailed':
        return t('gpu.samplesFailed', error.detail);
    }
  }
  return error instanceof Error ? error.message : String(error);
}
