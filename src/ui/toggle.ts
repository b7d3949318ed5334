// A button that stays pressed or not (aria-pressed), for the page's on/off switches.

export function bindToggle(button: HTMLButtonElement, apply: (on: boolean) => void): void {
  button.addEventListener('click', () => {
    const on = button.getAttribute('aria-pressed') !== 'true';
    button.setAttribute('aria-pressed', String(on));
    apply(on);
  });
}
