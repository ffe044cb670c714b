import { afterGesture, inGesture } from './interaction';

/**
 * Secondary views (SVG plots, formula cells: style, layout and paint on the main thread) may lag a drag a
 * little while the 3D view follows every move: `request()` runs `fn` at once outside a gesture, and on
 * every `every`-th request during one — plus once when the gesture ends, so the last move is always shown.
 * `every = AT_GESTURE_END` runs it on a gesture's first request and then only at its end.
 */
/** A GestureThrottle's `every` for work that waits for the end of a gesture (after its first request). */
export const AT_GESTURE_END = Infinity;

export class GestureThrottle {
  private skipped = 0;
  private pending = false;
  private waiting = false;

  constructor(
    private readonly fn: () => void,
    private readonly every = 3,
  ) {}

  request(): void {
    if (!inGesture()) {
      this.skipped = 0;
      this.run();
      return;
    }
    if (this.skipped === 0) this.run();
    else this.pending = true;
    this.skipped = (this.skipped + 1) % this.every;
    if (!this.waiting) {
      this.waiting = true;
      afterGesture(() => {
        this.waiting = false;
        this.skipped = 0; // the next gesture starts with a run
        if (this.pending) this.run();
      });
    }
  }

  private run(): void {
    this.pending = false;
    this.fn();
  }
}
