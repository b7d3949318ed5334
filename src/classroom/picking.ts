// Picking the inspector's pixel: a click or a tap on the picture, or the arrow keys with the
// picture focused (Enter picks the centre). A drag is an orbit, never a pick: the camera
// controls stop the click that ends one.

export interface PickTarget {
  /** Whether the classroom is open: its arrow keys move the pick. */
  open(): boolean;
  /** Whether the compare view is on, where a click picks nothing. */
  comparing(): boolean;
  picked(): [number, number] | null;
  pick(fragCoord: [number, number]): void;
}

const ARROW_MOVES: Record<string, [number, number]> = {
  ArrowLeft: [-1, 0],
  ArrowRight: [1, 0],
  ArrowUp: [0, 1],
  ArrowDown: [0, -1],
};

export function listenForPicks(canvas: HTMLCanvasElement, target: PickTarget): void {
  canvas.tabIndex = 0;
  canvas.addEventListener('click', (event) => {
    if (!target.open() || target.comparing()) return;
    const rect = canvas.getBoundingClientRect();
    const x = Math.floor(((event.clientX - rect.left) / rect.width) * canvas.width);
    const y = Math.floor(((event.clientY - rect.top) / rect.height) * canvas.height);
    target.pick([x + 0.5, canvas.height - y - 0.5]);
  });
  canvas.addEventListener('keydown', (event) => {
    if (!target.open()) return;
    const move = ARROW_MOVES[event.key];
    if (!move && event.key !== 'Enter') return;
    event.preventDefault();
    const centre: [number, number] = [Math.floor(canvas.width / 2) + 0.5, Math.floor(canvas.height / 2) + 0.5];
    const [x, y] = target.picked() ?? centre;
    const step = event.shiftKey ? 10 : 1;
    const [dx, dy] = move ?? [0, 0];
    target.pick([
      Math.min(canvas.width - 0.5, Math.max(0.5, x + dx * step)),
      Math.min(canvas.height - 0.5, Math.max(0.5, y + dy * step)),
    ]);
  });
}
