import { describe, expect, it } from 'vitest';
import { spaceHandles, type Handle } from '../../src/ui/handles';

/** A stand-in with what spaceHandles reads and writes (a real Handle needs a view and WebGL). */
function fake(x: number, y: number, layer = 1) {
  const h = { placedLeft: x, placedTop: y, layer, dragging: false, yielded: false, radius: 24, pointer: true, applyYield() { this.pointer = !this.yielded; }, setHitRadius(r: number) { this.radius = r; } };
  return h;
}

describe('spaceHandles: hit areas that do not overlap (WCAG 2.5.8)', () => {
  it('far apart: the full radius; closer than 48 px: half the larger of |dx| and |dy|, in half pixels', () => {
    const a = fake(0, 0), b = fake(100, 0), c = fake(130, 10), d = fake(300, 300);
    spaceHandles([a, b, c, d] as unknown as Handle[]);
    expect([a.radius, b.radius, c.radius, d.radius]).toEqual([24, 15, 15, 24]);
    // The boxes (2r wide) of b and c touch but do not overlap.
    expect(b.radius + c.radius).toBeLessThanOrEqual(30);
    expect([a.pointer, b.pointer, c.pointer, d.pointer]).toEqual([true, true, true, true]);
  });
  it('closer than 25 px: the one underneath (lower layer, else first) leaves the pointer; no box below 25 px', () => {
    const a = fake(0, 0), b = fake(10, 5), c = fake(200, 0, 3), e = fake(205, 3, 1);
    spaceHandles([a, b, c, e] as unknown as Handle[]);
    expect([a.pointer, b.pointer, c.pointer, e.pointer]).toEqual([false, true, true, false]);
    expect([a.radius, b.radius, c.radius, e.radius]).toEqual([12.5, 12.5, 12.5, 12.5]);
    // Moved apart: both take the pointer again.
    b.placedLeft = 60;
    spaceHandles([a, b] as unknown as Handle[]);
    expect([a.pointer, b.pointer, a.radius, b.radius]).toEqual([true, true, 24, 24]);
  });
  it('a dragged handle keeps the pointer over any other; a hidden one (NaN) is ignored', () => {
    const a = fake(0, 0), b = fake(5, 0), hidden = fake(NaN, 0);
    a.dragging = true;
    spaceHandles([a, b, hidden] as unknown as Handle[]);
    expect([a.pointer, b.pointer]).toEqual([true, false]);
    expect(hidden.radius).toBe(24);
  });
});
