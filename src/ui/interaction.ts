/**
 * Whether the user is in the middle of a gesture (a handle being dragged). Work that should wait for the
 * gesture's end — writing the address bar, which costs milliseconds in Chromium — asks here.
 */
let active = 0;
const waiting = new Set<() => void>();

/** On the root during a gesture: labels get their own compositor layers then (src/app/style.css). */
export const GESTURE_CLASS = 'ib-in-gesture';

export function gestureStarted(): void {
  active++;
  if (active === 1 && typeof document !== 'undefined') document.documentElement.classList.add(GESTURE_CLASS);
}

export function gestureEnded(): void {
  active = Math.max(0, active - 1);
  if (active > 0) return;
  if (typeof document !== 'undefined') document.documentElement.classList.remove(GESTURE_CLASS);
  const fns = [...waiting];
  waiting.clear();
  for (const fn of fns) fn();
}

export function inGesture(): boolean {
  return active > 0;
}

/** Run `fn` once the current gesture ends (now, if there is none). */
export function afterGesture(fn: () => void): void {
  if (active === 0) fn();
  else waiting.add(fn);
}
