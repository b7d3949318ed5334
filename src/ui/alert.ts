// The page's alert: one message in words at a time, hidden when there is none. The message is
// a function, so that it is said again in the new language when the language changes.

import { type LiveText, showLiveText } from '../i18n/dom';

export class Alert {
  constructor(private readonly element: HTMLElement) {}

  show(message: LiveText): void {
    showLiveText(this.element, message);
    this.element.hidden = false;
  }

  clear(): void {
    showLiveText(this.element, () => '');
    this.element.hidden = true;
  }
}
