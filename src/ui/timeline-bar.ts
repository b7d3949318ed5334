// The timeline over the bottom of the picture, shown while the scene has an animation: play and
// pause, a scrubber, the time, the animation's length and whether it loops. It reads the clock
// and the animation on every `update` and owns no state of its own.

import { t } from '../i18n/i18n';
import { parseInRange } from '../model/range';
import { type Animation, DURATION_RANGE } from '../model/types';
import { h } from './dom';
import { formatNumber } from './slider';

export interface TimelineBarHost {
  animation(): Animation | undefined;
  time(): number;
  playing(): boolean;
  toggle(): void;
  seek(time: number): void;
  setDuration(seconds: number): void;
  setLoop(loop: boolean): void;
}

/** Seconds as the timeline shows them: two decimals, a point in every language. */
export const secondsText = (seconds: number): string => seconds.toFixed(2);

export class TimelineBar {
  private readonly play = h('button', { type: 'button', class: 'timeline-play' });
  private readonly scrubber = h('input', { type: 'range', min: '0', step: '0.01', class: 'timeline-scrub' });
  private readonly clock = h('output', { class: 'timeline-time', translate: 'no' });
  private readonly duration = h('input', { type: 'text', inputmode: 'decimal', class: 'number timeline-duration' });
  private readonly loop = h('input', { type: 'checkbox' });
  private readonly loopLabel = h('span');

  constructor(
    private readonly container: HTMLElement,
    private readonly host: TimelineBarHost,
  ) {
    this.play.addEventListener('click', () => host.toggle());
    this.scrubber.addEventListener('input', () => host.seek(Number(this.scrubber.value)));
    this.duration.addEventListener('change', () => {
      const seconds = parseInRange(this.duration.value, DURATION_RANGE);
      this.duration.toggleAttribute('aria-invalid', seconds === undefined);
      if (seconds !== undefined) host.setDuration(seconds);
    });
    this.loop.addEventListener('change', () => host.setLoop(this.loop.checked));
    container.replaceChildren(
      this.play,
      this.scrubber,
      this.clock,
      h('label', { class: 'timeline-length' }, this.duration, h('span', { 'aria-hidden': 'true' }, 's')),
      h('label', { class: 'timeline-loop' }, this.loop, this.loopLabel),
    );
    this.update();
  }

  /** Shows the clock as it is now (every animation frame while playing), in the current language. */
  update(): void {
    const animation = this.host.animation();
    this.container.hidden = !animation;
    if (!animation) return;
    const time = secondsText(this.host.time());
    const duration = secondsText(animation.duration);
    const playing = this.host.playing();
    this.container.setAttribute('aria-label', t('timeline.label'));
    this.play.textContent = playing ? '❚❚' : '▶';
    this.play.setAttribute('aria-label', t(playing ? 'timeline.pause' : 'timeline.play'));
    this.scrubber.max = String(animation.duration);
    this.scrubber.value = String(this.host.time());
    this.scrubber.setAttribute('aria-label', t('timeline.time'));
    this.scrubber.setAttribute('aria-valuetext', t('timeline.at', { time, duration }));
    this.clock.textContent = `${time} / ${duration}`;
    if (document.activeElement !== this.duration) this.duration.value = formatNumber(animation.duration);
    this.duration.setAttribute('aria-label', t('timeline.duration'));
    this.loop.checked = animation.loop;
    this.loopLabel.textContent = t('timeline.loop');
  }
}
