/**
 * The pure parts of pointer gestures (no DOM): which of several overlapping targets a pointer grabs, the
 * pan and zoom of a two-finger pinch in a 2D view, and what counts as a tap and a double tap.
 */

/** A pointer target as hit-testing sees it: its centre in some px frame, its stacking layer, whether it takes pointers. */
export interface HitTarget {
  readonly hitX: number;
  readonly hitY: number;
  /** Higher wins a tie in distance (a handle's `layer`). */
  readonly hitLayer: number;
  readonly hitEnabled: boolean;
}

/** Distances closer than this (px) are a tie, decided by the layer. */
export const HIT_TIE_PX = 0.5;

/**
 * The index of the target nearest (x, y) within `radius` px, or −1: where the circles of two targets
 * overlap the nearer centre wins (not the one on top); a tie (within HIT_TIE_PX) goes to the higher layer,
 * then to the later target. Disabled targets and targets without a position (NaN) are skipped.
 */
export function nearestTarget(targets: ArrayLike<HitTarget>, x: number, y: number, radius: number): number {
  let best = -1;
  let bestD = Infinity;
  let bestLayer = -Infinity;
  for (let i = 0; i < targets.length; i++) {
    const t = targets[i];
    if (!t.hitEnabled) continue;
    const dx = t.hitX - x;
    const dy = t.hitY - y;
    const d = Math.sqrt(dx * dx + dy * dy);
    if (!(d <= radius)) continue; // NaN positions fail too
    if (d < bestD - HIT_TIE_PX || (d <= bestD + HIT_TIE_PX && t.hitLayer >= bestLayer)) {
      best = i;
      bestD = Math.min(d, bestD);
      bestLayer = t.hitLayer;
    }
  }
  return best;
}

/** A 2D view's pan and zoom: the world point at the view's centre and world units per CSS px. */
export interface PanZoom {
  cx: number;
  cy: number;
  upp: number;
}

/** Two pointers' positions in the view's local px (y down). */
export interface PointerPair {
  ax: number;
  ay: number;
  bx: number;
  by: number;
}

/**
 * The pan and zoom after a two-finger move from `before` to `after` in a `width` × `height` px view: the
 * zoom scales by the ratio of the fingers' distances (spread = zoom in), and the world point under their
 * midpoint before stays under their midpoint after (so the midpoint's move pans). `upp` is clamped to
 * [minUpp, maxUpp] (the world point under the new midpoint is still the old one). Fingers on one spot
 * (distance 0) only pan. Writes `out` (may be `view`) and returns it.
 */
export function pinchInto(out: PanZoom, view: Readonly<PanZoom>, width: number, height: number, before: Readonly<PointerPair>, after: Readonly<PointerPair>, minUpp = 1e-4, maxUpp = 1e3): PanZoom {
  const d0 = Math.hypot(before.bx - before.ax, before.by - before.ay);
  const d1 = Math.hypot(after.bx - after.ax, after.by - after.ay);
  const m0x = (before.ax + before.bx) / 2 - width / 2;
  const m0y = (before.ay + before.by) / 2 - height / 2;
  const m1x = (after.ax + after.bx) / 2 - width / 2;
  const m1y = (after.ay + after.by) / 2 - height / 2;
  const u = view.upp;
  const scaled = d0 > 0 && d1 > 0 ? (u * d0) / d1 : u;
  const u1 = Math.min(Math.max(scaled, minUpp), maxUpp);
  // world(m) = c + (mx·u, −my·u); world(m0; c, u) = world(m1; c′, u′).
  const cx = view.cx + m0x * u - m1x * u1;
  const cy = view.cy - m0y * u + m1y * u1;
  out.cx = cx;
  out.cy = cy;
  out.upp = u1;
  return out;
}

/** How far (CSS px) a pointer may travel between down and up and still be a tap, not a drag. */
export function tapSlop(pointerType: string): number {
  return pointerType === 'mouse' ? 4 : 10;
}

/** Two taps at most this far apart in time (ms) and space (px) are a double tap. */
export const DOUBLE_TAP_MS = 350;
export const DOUBLE_TAP_PX = 30;

/** Whether a tap at (x, y, time) is the second of a double tap after one at (x0, y0, time0). */
export function isDoubleTap(x0: number, y0: number, time0: number, x: number, y: number, time: number): boolean {
  const dt = time - time0;
  return dt >= 0 && dt <= DOUBLE_TAP_MS && Math.hypot(x - x0, y - y0) <= DOUBLE_TAP_PX;
}
