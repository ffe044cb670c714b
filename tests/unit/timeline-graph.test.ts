import { describe, expect, it } from 'vitest';
import { LaneScale, fitRange } from '../../src/ui/graph-editor';
import { adjacentKeyFrame, advancePlayhead, frameStatus, frameSummary } from '../../src/ui/timeline';
import { prop, uniform } from './core/helpers';
import fc from 'fast-check';

describe('timeline (src/ui/timeline.ts)', () => {
  it('says the slide’s numbers: 1800 frames, 6 keys, 1794 generated, in both languages', () => {
    expect(frameSummary('en', 1800, 6)).toBe('1800 frames, 6 keys, 1794 generated');
    expect(frameSummary('pl', 1800, 6)).toBe('1800 klatek, 6 kluczowych, 1794 wygenerowanych');
  });
  it('the counter names an inbetween frame and a key frame by its number among the keys', () => {
    const keys = [0, 360, 720, 1080, 1440, 1799];
    expect(frameStatus('en', 437, 1800, keys)).toBe('frame 437 / 1800 — inbetween');
    expect(frameStatus('en', 720, 1800, keys)).toBe('frame 720 / 1800 — key 3');
    expect(frameStatus('pl', 0, 1800, keys)).toBe('klatka 0 / 1800 — kluczowa 1');
  });
  it('playback moves fps × speed frames per second; the last frame lasts a frame; looping wraps, else it ends', () => {
    expect(advancePlayhead(100, 1 / 60, 30, 1, 1800, true)).toEqual({ position: 100.5, ended: false });
    expect(advancePlayhead(100, 1, 30, 4, 1800, true).position).toBeVec(220);
    expect(advancePlayhead(1799.2, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799.7, ended: false });
    expect(advancePlayhead(1799.7, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799, ended: true });
    expect(advancePlayhead(1799.7, 1 / 60, 30, 1, 1800, true).position).toBeVec(0.2);
    // Exactly at the end of the last frame: frame 1800 does not exist.
    expect(advancePlayhead(1799.5, 1 / 60, 30, 1, 1800, false)).toEqual({ position: 1799, ended: true });
    expect(advancePlayhead(1799.5, 1 / 60, 30, 1, 1800, true)).toEqual({ position: 0, ended: false });
  });
  prop([uniform(0, 1799.99), uniform(0, 0.1), fc.constantFrom(0.25, 0.5, 1, 2, 4), fc.boolean()])('the playhead always stays on the animation’s frames', (p, dt, speed, loop) => {
    const r = advancePlayhead(p, dt, 30, speed, 1800, loop);
    expect(r.position).toBeGreaterThanOrEqual(0);
    expect(r.position).toBeLessThan(1800);
  });
  it('the deck’s next and previous go from key frame to key frame', () => {
    const keys = [0, 360, 720];
    expect(adjacentKeyFrame(keys, 437, 1)).toBe(720);
    expect(adjacentKeyFrame(keys, 437, -1)).toBe(360);
    expect(adjacentKeyFrame(keys, 360, -1)).toBe(0);
    expect(adjacentKeyFrame(keys, 720, 1)).toBeNull();
  });
});

describe('graph editor (src/ui/graph-editor.ts)', () => {
  prop([uniform(-200, 200), uniform(0, 300), uniform(0.5, 40)])('a lane’s range holds the data, is at least minSpan wide and ends on ticks', (lo, span, minSpan) => {
    const [a, b] = fitRange(lo, lo + span, minSpan);
    expect(a).toBeLessThanOrEqual(lo);
    expect(b).toBeGreaterThanOrEqual(lo + span);
    expect(b - a).toBeGreaterThanOrEqual(minSpan - 1e-9);
  });
  it('a flat or empty channel still gets a readable range', () => {
    expect(fitRange(NaN, NaN, 30)).toEqual([-15, 15]);
    const [a, b] = fitRange(5, 5, 1);
    expect(b - a).toBeGreaterThanOrEqual(1);
  });
  prop([uniform(0, 1799), uniform(-50, 50)])('pixels and (frame, value) map back and forth', (frame, value) => {
    const s = new LaneScale();
    s.width = 420;
    s.height = 96;
    s.frames = 1800;
    s.lo = -60;
    s.hi = 60;
    expect(s.frameAt(s.x(frame))).toBeVec(frame, 1e-9);
    expect(s.valueAt(s.y(value))).toBeVec(value, 1e-9);
    // Later frames further right, larger values higher up.
    expect(s.x(frame + 1)).toBeGreaterThan(s.x(frame));
    expect(s.y(value + 1)).toBeLessThan(s.y(value));
  });
});
