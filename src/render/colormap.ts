import { Color } from 'three';

/**
 * A diverging colour scale for signed values (torsion): −max → the first colour, 0 → the middle one,
 * +max → the last, linearly between them in three's linear working space (the colours are CSS sRGB,
 * converted once), clamped beyond ±max. Writes RGB floats into vertex-colour buffers; allocates nothing.
 */
export class DivergingScale {
  private readonly rgb = new Float64Array(9);

  constructor(colors: readonly [string, string, string]) {
    const c = new Color();
    colors.forEach((css, i) => {
      c.set(css);
      this.rgb[3 * i] = c.r;
      this.rgb[3 * i + 1] = c.g;
      this.rgb[3 * i + 2] = c.b;
    });
  }

  /** The colour of `value` on a scale of ±max into out[at…at + 2]; NaN gets the middle colour. */
  writeInto(out: Float32Array | number[], at: number, value: number, max: number): void {
    let f = max > 0 && value === value ? value / max : 0;
    f = f < -1 ? -1 : f > 1 ? 1 : f;
    const rgb = this.rgb;
    // f < 0 blends colour 0 into 1, f ≥ 0 colour 1 into 2.
    const a = f < 0 ? 0 : 3, w = f < 0 ? 1 + f : f;
    out[at] = rgb[a] + (rgb[a + 3] - rgb[a]) * w;
    out[at + 1] = rgb[a + 1] + (rgb[a + 4] - rgb[a + 1]) * w;
    out[at + 2] = rgb[a + 2] + (rgb[a + 5] - rgb[a + 2]) * w;
  }

  /**
   * Colours for `count` samples with `perSample` vertices each (a ribbon 2, a tube k): vertex j of sample i
   * gets the colour of values[i].
   */
  fillSamples(out: Float32Array, values: ArrayLike<number>, count: number, perSample: number, max: number): void {
    for (let i = 0; i < count; i++) {
      const base = 3 * perSample * i;
      this.writeInto(out, base, values[i], max);
      for (let j = 1; j < perSample; j++) {
        const o = base + 3 * j;
        out[o] = out[base];
        out[o + 1] = out[base + 1];
        out[o + 2] = out[base + 2];
      }
    }
  }
}

/**
 * A round upper end for a colour or plot scale: the smallest of 1, 2, 2.5, 5 × 10ᵏ at or above x, so a
 * scale keeps its labels while a drag changes the data a little. At least `floor` (a flat signal).
 */
export function niceCeiling(x: number, floor = 1e-3): number {
  const v = Math.max(Math.abs(x), floor);
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 2.5, 5, 10]) if (m * p >= v * (1 - 1e-12)) return m * p;
  return 10 * p;
}
