// What this browser or GPU lacks that marchlab needs, by name: the GL layer knows no words,
// and the page says each reason in its language (src/i18n/errors.ts).

export type GpuLackReason = 'noWebgl2' | 'noFloatProbe' | 'floatRefused' | 'samplesFailed' | 'contextLostInPass';

export class GpuLack extends Error {
  constructor(
    readonly reason: GpuLackReason,
    /** The compiler's stage and log, for a pass that did not compile. */
    readonly detail: { stage: string; log: string } = { stage: '', log: '' },
  ) {
    super(`${reason}${detail.log ? ` (${detail.stage}): ${detail.log}` : ''}`);
  }
}
